#include "analysis/iso_road_rms.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/grouped_simulation.h"

namespace afcis {

OutputRms PredictedIsoRms(const SimulationConfig& config, const Iso8608Params& road, int points) {
  if (points < 3 || points % 2 == 0)
    throw std::invalid_argument("ISO 8608 RMS: points = " + std::to_string(points) +
                                ": must be odd and >= 3");
  constexpr double kN0 = 0.1;  // cycle/m, the reference spatial frequency
  const double v = road.speed;
  const std::vector<double> f = LogSpacedFrequencies(v * road.band_low, v * road.band_high, points);
  const std::vector<FrequencyPoint> h = LinearFrequencyResponse(config, f);
  const double du = std::log(f.back() / f.front()) / (points - 1);
  const double gd0 = Iso8608ReferenceDensity(road.road_class);
  OutputRms variance{};
  for (int i = 0; i < points; ++i) {
    const double n = f[i] / v;
    const double g = gd0 * (kN0 / n) * (kN0 / n) / v;  // m^2/Hz
    const double weight = (i == 0 || i == points - 1) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    // df = f du.
    for (int o = 0; o < kResponseOutputs; ++o)
      variance[o] += weight * std::norm(h[i].h[o]) * g * f[i] * du / 3.0;
  }
  OutputRms rms;
  for (int o = 0; o < kResponseOutputs; ++o) rms[o] = std::sqrt(variance[o]);
  return rms;
}

std::vector<SimulatedRms> SimulatedIsoRms(std::span<const SimulationConfig> configs,
                                          const Iso8608Params& road, double settle,
                                          double duration) {
  std::vector<SimulationConfig> runs(configs.begin(), configs.end());
  std::vector<ImpulseSequence> shapers;
  std::vector<long> first_sample;
  for (SimulationConfig& c : runs) {
    const double rate = c.controller.rate;
    c.road.type = RoadType::kIso8608;
    c.road.iso8608 = road;
    const long skip = static_cast<long>(std::ceil(settle * rate - 1e-9));
    const long total = skip + std::max(1L, std::lround(duration * rate));
    c.simulation.duration = static_cast<double>(total) / rate;
    shapers.push_back(DesignShaper(c.shaper));
    first_sample.push_back(skip);
  }
  std::vector<OutputRms> sum_sq(runs.size(), OutputRms{});
  std::vector<long> row(runs.size(), 0), taken(runs.size(), 0);
  const std::vector<SimulationOutcome> outcomes =
      SimulateGrouped(runs, shapers, [&](int i, const TraceRow<double>& r) {
        if (row[i]++ < first_sample[i]) return;
        const double y[kResponseOutputs] = {r.body_disp_m, r.body_acc_mps2, r.susp_defl_m,
                                            r.tyre_defl_m};
        for (int o = 0; o < kResponseOutputs; ++o) sum_sq[i][o] += y[o] * y[o];
        ++taken[i];
      });
  std::vector<SimulatedRms> out(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    out[i].outcome = outcomes[i];
    for (int o = 0; o < kResponseOutputs; ++o)
      out[i].rms[o] = outcomes[i].diverged || taken[i] == 0
                          ? std::numeric_limits<double>::quiet_NaN()
                          : std::sqrt(sum_sq[i][o] / static_cast<double>(taken[i]));
  }
  return out;
}

}  // namespace afcis
