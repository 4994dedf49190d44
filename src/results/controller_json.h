// The controller as a user takes it to a car (summary.json "controller" and a
// tune run's tuned/controller.json): the PD + AFC gains, and the input shaper
// as its impulse sequence (times in s, amplitudes; every mode convolved), with
// for every design mode (f, zeta) the residual vibration of the whole sequence
//   V = exp(-zeta w t_N) sqrt(C^2 + S^2)          (control/shaper_sensitivity.h)
// and its 5 % insensitivity band: the frequencies around f, on modes of the
// design damping, where V <= 0.05 (null when V > 0.05 already at f).
#pragma once

#include "base/json.h"
#include "sim/simulation_config.h"

namespace afcis {

inline constexpr double kInsensitivityTolerance = 0.05;

nlohmann::json ControllerJson(const SimulationConfig& config);

}  // namespace afcis
