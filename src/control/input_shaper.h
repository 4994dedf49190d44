// Input shapers (docs/model.md section 3). With K = exp(-zeta pi / sqrt(1 - zeta^2)) and
// the damped period Td = 1 / (f sqrt(1 - zeta^2)):
//   zv   [1, K] / (1 + K)                       at [0, Td/2]
//   zvd  [1, 2K, K^2] / (1 + K)^2               at [0, Td/2, Td]
//   zvdd [1, 3K, 3K^2, K^3] / (1 + K)^3         at [0, Td/2, Td, 3Td/2]
//   zvdn C(n, j) K^j / (1 + K)^n                at j Td/2, j = 0..n
//   ei   Singhose's damped curve fit (V the tolerance, z = zeta), at [0, t2, Td]:
//        A1 = 0.249684 + 0.249623 V + 0.800081 z + 1.23328 V z + 0.495987 z^2 + 3.17316 V z^2
//        A3 = 0.251489 + 0.21474 V - 0.832493 z + 1.41498 V z + 0.851806 z^2 - 4.90094 V z^2
//        A2 = 1 - A1 - A3
//        t2 = Td (0.499899 + 0.461586 V z + 4.26169 V z^2 + 1.75601 V z^3
//                 + 8.57843 V^2 z - 108.644 V^2 z^2 + 336.989 V^2 z^3)
//        (at zeta = 0 within 1.3e-3 of [(1+V)/4, (1-V)/2, (1+V)/4] at [0, Td/2, Td])
// Several modes: one sequence per mode, convolved (times add, amplitudes multiply).
// Residual vibration and insensitivity bands: shaper_sensitivity.h.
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

// Where the primary mode's design frequency and damping come from: "fixed", the
// values given; "closed_loop", the dominant body mode of the linearised closed
// loop, set by the study reader (src/analysis/closed_loop_shaper.h). The kernel reads
// only the resulting frequency and damping.
enum class ShaperDesign { kFixed, kClosedLoop };

// The primary mode, convolved with every extra mode.
struct ShaperParams {
  ShaperMode primary;
  std::vector<ShaperMode> extra_modes;
  ShaperDesign design = ShaperDesign::kFixed;
};

struct Impulse {
  double time;       // s
  double amplitude;  // -
};
using ImpulseSequence = std::vector<Impulse>;

// Throws std::invalid_argument for a mode outside the ranges of ShaperMode
// (frequency, damping, order, tolerance), naming the value and the range.
ImpulseSequence DesignShaper(const ShaperMode& mode);
ImpulseSequence Convolve(const ImpulseSequence& a, const ImpulseSequence& b);
ImpulseSequence DesignShaper(const ShaperParams& params);

}  // namespace afcis
