// shaper.design = "closed_loop": the primary mode's design frequency and damping
// become those of the dominant body mode of the linearised sampled-data closed
// loop (linearised_loop.h). The shaper does not move the loop's modes - it only
// shapes the reference - so the mode is that of the loop without the shaper. With
// the default controller this is the body mode AFC actually leaves (the actuator's
// lag included), not the ideal ms s^2 + kd s + kp = 0.
#pragma once

#include <optional>

#include "sim/simulation_config.h"
#include "analysis/linearised_loop.h"

namespace afcis {

// The dominant body mode of config's loop. Throws std::invalid_argument when the
// loop has none (unstable, or no oscillatory mode in which the body moves most) or
// its damping is not in [0, 1), naming the modes found.
LoopMode ClosedLoopDesignMode(const SimulationConfig& config);

// With config.shaper.design == kClosedLoop: sets the primary mode's frequency and
// damping to ClosedLoopDesignMode and returns it (also for shaper type "none", so
// that a sweep or tuning that only switches the type on finds the mode set); a
// loop without such a mode throws, unless the type is "none", which needs no
// design (then nothing changes). kFixed: changes nothing, returns nullopt.
std::optional<LoopMode> ApplyShaperDesign(SimulationConfig& config);

}  // namespace afcis
