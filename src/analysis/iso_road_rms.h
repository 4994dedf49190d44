// RMS of the four response outputs on an ISO 8608 road (road/iso8608_road.h), the
// check of how linear the loop is:
//   predicted  sigma_y^2 = int_{v n_low}^{v n_high} |H_y(f)|^2 G(f) df,
//              G(f) = Gd(f / v) / v  the temporal PSD of zr at speed v (Gd the spatial
//              one, n = f / v), H_y from the linearised loop (frequency_response.h);
//              Simpson's rule in ln f on `points` frequencies;
//   simulated  the nonlinear model on the road's seeded realisation: the RMS,
//              sqrt(mean(y^2)), over `duration` seconds after `settle` seconds.
// The two differ by the loop's nonlinearity, the realisation's finite record and
// the sum-of-sinusoids discretisation of the road.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "road/iso8608_road.h"
#include "sim/sampled_loop.h"
#include "sim/simulation_config.h"
#include "analysis/frequency_response.h"

namespace afcis {

using OutputRms = std::array<double, kResponseOutputs>;  // by ResponseOutput

// `points` odd, >= 3. Throws std::invalid_argument otherwise.
OutputRms PredictedIsoRms(const SimulationConfig& config, const Iso8608Params& road,
                          int points = 801);

struct SimulatedRms {
  OutputRms rms{};  // NaN when the run diverged
  SimulationOutcome outcome;
};

// Every configuration on the same road (batched where they can share a batch).
std::vector<SimulatedRms> SimulatedIsoRms(std::span<const SimulationConfig> configs,
                                          const Iso8608Params& road, double settle,
                                          double duration);

}  // namespace afcis
