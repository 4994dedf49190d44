// Steady-state response of the linearised sampled-data loop (linearised_loop.h)
// to the road zr = e^{j omega t}, at the controller's samples: with the shaper's
// transfer S(omega) = sum_j A_j e^{-j omega t_j} on the road reference
// (r_k = S zr_k, dr_k = j omega S zr_k; both 0 for reference "zero"), x_k = X e^{j omega k T}
// solves
//   (e^{j omega T} I - F) X = Gamma_r(omega) + E (K_r + j omega K_dr) S(omega),
// and each output is Y = C X + D. H_y(f) = Y: the complex ratio of the output's
// first harmonic to the road's, for body displacement zs, body acceleration as,
// suspension deflection zs - zu and tyre deflection zu - zr.
#pragma once

#include <array>
#include <complex>
#include <span>
#include <string_view>
#include <vector>

#include "control/controller_params.h"
#include "control/input_shaper.h"
#include "analysis/linearised_loop.h"

namespace afcis {

enum class ResponseOutput { kBodyDisp, kBodyAcc, kSuspDefl, kTyreDefl };
inline constexpr std::array<ResponseOutput, kResponseOutputs> kResponseOutputList{
    ResponseOutput::kBodyDisp, ResponseOutput::kBodyAcc, ResponseOutput::kSuspDefl,
    ResponseOutput::kTyreDefl};

// "body_disp", "body_acc", "susp_defl", "tyre_defl".
std::string_view ResponseOutputName(ResponseOutput output);
// The gain's unit: "m/m", "(m/s^2)/m".
std::string_view ResponseOutputUnit(ResponseOutput output);

using ResponseVector = std::array<std::complex<double>, kResponseOutputs>;

struct FrequencyPoint {
  double frequency_hz = 0.0;
  ResponseVector h{};                 // by ResponseOutput
  std::complex<double> reference{};  // R / Zr: S(omega) (road reference) or 0 (zero)
};

// S(omega) = sum_j A_j e^{-j omega t_j}.
std::complex<double> ShaperTransfer(const ImpulseSequence& shaper, double omega);

// Throws std::invalid_argument for a frequency that is not finite and > 0.
std::vector<FrequencyPoint> LinearFrequencyResponse(const LinearisedLoop& loop,
                                                    const ImpulseSequence& shaper,
                                                    ReferenceType reference,
                                                    std::span<const double> frequencies_hz);
// The loop, shaper and reference of `config`.
std::vector<FrequencyPoint> LinearFrequencyResponse(const SimulationConfig& config,
                                                    std::span<const double> frequencies_hz);

// `count` >= 2 frequencies from low to high, equally spaced in log f (the ends exact).
std::vector<double> LogSpacedFrequencies(double low, double high, int count);

// Phases in degrees, unwrapped along the sequence: the first in (-180, 180], each
// next within 180 of the one before (by whole turns).
std::vector<double> UnwrappedPhaseDeg(std::span<const std::complex<double>> values);

}  // namespace afcis
