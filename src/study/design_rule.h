// The design rule (docs/model.md "Derived values"): the values a study derives
// from other keys when it leaves them out, evaluated from the configuration as
// it stands at one point of a run:
//   controller.mass_estimate = vehicle.sprung_mass
//   the controller's model of spring and damper (ControllerParams::model_*, not keys,
//   always derived) = vehicle.spring_stiffness, vehicle.damping
//   shaper.frequency = sqrt(kp / ms) / (2 pi),  shaper.damping = kd / (2 sqrt(kp ms))
//   shaper.design = "closed_loop": frequency and damping of the dominant body mode of
//   the linearised sampled-data loop (src/analysis/closed_loop_shaper.h), last, once the
//   mass estimate is set.
// It is applied once per evaluated point, after every key that defines the point
// (--set, a variant, a tuning, sweep or Pareto variable, Python overrides): the
// engine's ConfigAtPoint (engine/study_point.h) is the only caller besides the reader.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/simulation_config.h"

namespace afcis {

// Which keys a study leaves to the rule (not given in the file, an override or the point).
struct DerivedKeys {
  bool mass_estimate = false;
  bool shaper_frequency = false;
  bool shaper_damping = false;

  // The same with `path` given explicitly (a point's own value).
  DerivedKeys Without(std::string_view path) const;
};

// A derived value that is not valid at this point ("shaper.damping, derived as
// kd / (2 sqrt(kp ms)) = 1.2 ...: must be < 1"): the point has no design.
class DesignError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Sets every derived key of `config` (and, with shaper.design = "closed_loop", the
// primary mode) from the keys they derive from. Throws DesignError.
void ApplyDesignRule(SimulationConfig& config, const DerivedKeys& derived);

// How each derived key of `config` was derived, for the comments of a resolved
// study: "controller.mass_estimate" -> "derived from vehicle.sprung_mass". With
// `at_point`, the wording of a written study ("derived from ... at this point"),
// whose values are then explicit.
std::map<std::string, std::string> DerivationNotes(const SimulationConfig& config,
                                                   const DerivedKeys& derived, bool at_point);

}  // namespace afcis
