// Input shapers (MODEL.md section 3). With K = exp(-zeta pi / sqrt(1 - zeta^2)) and
// the damped period Td = 1 / (f sqrt(1 - zeta^2)):
//   zv   [1, K] / (1 + K)                       at [0, Td/2]
//   zvd  [1, 2K, K^2] / (1 + K)^2               at [0, Td/2, Td]
//   zvdd [1, 3K, 3K^2, K^3] / (1 + K)^3         at [0, Td/2, Td, 3Td/2]
//   zvdn C(n, j) K^j / (1 + K)^n                at j Td/2, j = 0..n
//   ei   [(1+V)/4, (1-V)/2, (1+V)/4]            at [0, Td/2, Td]
// Several modes: one sequence per mode, convolved (times add, amplitudes multiply).
// Residual vibration of a sequence on a mode (omega, zeta):
//   V = exp(-zeta omega t_N) sqrt(C^2 + S^2),
//   C = sum A_j exp(zeta omega t_j) cos(omega_d t_j), S = ... sin(omega_d t_j).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace afcis {

enum class ShaperType { kNone, kZv, kZvd, kZvdd, kZvdn, kEi };

std::optional<ShaperType> ShaperTypeFromName(std::string_view name);
const char* ShaperTypeName(ShaperType type);

struct ShaperMode {
  ShaperType type = ShaperType::kNone;
  double frequency = 1.32;  // Hz, > 0: design frequency (assumption: closed-loop body mode)
  double damping = 0.21;    // -, [0, 1): design damping ratio (assumption)
  int order = 2;            // zvdn order n, 1..10
  double tolerance = 0.05;  // ei vibration tolerance V, (0, 1)
};

// The primary mode, convolved with every extra mode.
struct ShaperParams {
  ShaperMode primary;
  std::vector<ShaperMode> extra_modes;
};

struct Impulse {
  double time;       // s
  double amplitude;  // -
};
using ImpulseSequence = std::vector<Impulse>;

ImpulseSequence DesignShaper(const ShaperMode& mode);
ImpulseSequence Convolve(const ImpulseSequence& a, const ImpulseSequence& b);
ImpulseSequence DesignShaper(const ShaperParams& params);
// Residual vibration V of `sequence` on a mode of natural frequency omega (rad/s)
// and damping ratio zeta, relative to a single unit impulse.
double ResidualVibration(const ImpulseSequence& sequence, double omega, double zeta);

}  // namespace afcis
