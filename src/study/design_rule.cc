#include "study/design_rule.h"

#include <cmath>
#include <numbers>

#include "base/number_text.h"
#include "analysis/closed_loop_shaper.h"

namespace afcis {

DerivedKeys DerivedKeys::Without(std::string_view path) const {
  DerivedKeys d = *this;
  if (path == "controller.mass_estimate") d.mass_estimate = false;
  if (path == "shaper.frequency") d.shaper_frequency = false;
  if (path == "shaper.damping") d.shaper_damping = false;
  return d;
}

void ApplyDesignRule(SimulationConfig& c, const DerivedKeys& derived) {
  if (derived.mass_estimate) c.controller.mass_estimate = c.vehicle.sprung_mass;
  const double kp = c.controller.kp, kd = c.controller.kd, ms = c.vehicle.sprung_mass;
  ShaperMode& mode = c.shaper.primary;
  // A closed-loop design sets the mode itself (below); an unshaped study needs no mode.
  const bool shaped = mode.type != ShaperType::kNone && c.shaper.design != ShaperDesign::kClosedLoop;
  if (derived.shaper_frequency) {
    const double f = std::sqrt(kp / ms) / (2 * std::numbers::pi);
    if (shaped && !(f > 0))
      throw DesignError("shaper.frequency, derived as sqrt(kp / ms) / (2 pi) = " + FormatNumber(f) +
                        " Hz from controller.kp = " + FormatNumber(kp) +
                        " N/m, must be > 0: set shaper.frequency");
    if (f > 0) mode.frequency = f;
  }
  if (derived.shaper_damping) {
    const double zeta = kp > 0 ? kd / (2 * std::sqrt(kp * ms)) : 0.0;
    if (shaped && !(zeta >= 0 && zeta < 1))
      throw DesignError("shaper.damping, derived as kd / (2 sqrt(kp ms)) = " + FormatNumber(zeta) +
                        " from controller.kp = " + FormatNumber(kp) + " N/m and controller.kd = " +
                        FormatNumber(kd) + " N s/m, must be < 1: set shaper.damping");
    if (zeta >= 0 && zeta < 1) mode.damping = zeta;
  }
  try {
    ApplyShaperDesign(c);
  } catch (const std::invalid_argument& e) {
    throw DesignError(std::string("shaper.design = \"closed_loop\": ") + e.what());
  }
}

std::map<std::string, std::string> DerivationNotes(const SimulationConfig& c,
                                                   const DerivedKeys& derived, bool at_point) {
  // At a point the values it was derived from are quoted: in a scenario's study
  // they are the design's (the base car's), not the [vehicle] the file simulates.
  auto from = [&](std::string_view key, double value, std::string_view unit) {
    return std::string(key) + (at_point ? " = " + FormatNumber(value) + " " + std::string(unit) : "");
  };
  const std::string tail = at_point ? " at this point" : "";
  const std::string ms = from("vehicle.sprung_mass", c.vehicle.sprung_mass, "kg");
  const std::string kp = from("controller.kp", c.controller.kp, "N/m");
  const std::string kd = from("controller.kd", c.controller.kd, "N s/m");
  std::map<std::string, std::string> notes;
  if (derived.mass_estimate) notes["controller.mass_estimate"] = "derived from " + ms + tail;
  if (c.shaper.design == ShaperDesign::kClosedLoop) {
    const std::string how =
        "derived from the linearised closed loop (shaper.design = \"closed_loop\")" + tail;
    notes["shaper.frequency"] = how;
    notes["shaper.damping"] = how;
    return notes;
  }
  if (derived.shaper_frequency)
    notes["shaper.frequency"] = "derived from " + kp + ", " + ms + tail + ": sqrt(kp / ms) / (2 pi)";
  if (derived.shaper_damping)
    notes["shaper.damping"] =
        "derived from " + kp + ", " + kd + ", " + ms + tail + ": kd / (2 sqrt(kp ms))";
  return notes;
}

}  // namespace afcis
