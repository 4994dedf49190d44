#include "analysis/closed_loop_shaper.h"

#include <stdexcept>
#include <string>

#include "base/number_text.h"

namespace afcis {

LoopMode ClosedLoopDesignMode(const SimulationConfig& config) {
  const std::vector<LoopMode> modes = ClosedLoopModes(LineariseLoop(config));
  const std::optional<LoopMode> body = DominantBodyMode(modes);
  if (body && body->damping >= 0.0 && body->damping < 1.0) return *body;
  std::string found;
  for (const LoopMode& m : modes)
    found += (found.empty() ? "" : ", ") + SignificantText(m.frequency_hz, 4) + " Hz / " +
             SignificantText(m.damping, 3) + (m.stable ? "" : " (unstable)");
  throw std::invalid_argument(
      "the linearised closed loop has no stable, underdamped mode in which the body moves more "
      "than the wheel (modes: " + found + ")");
}

std::optional<LoopMode> ApplyShaperDesign(SimulationConfig& config) {
  ShaperMode& primary = config.shaper.primary;
  if (config.shaper.design != ShaperDesign::kClosedLoop) return std::nullopt;
  LoopMode mode;
  try {
    mode = ClosedLoopDesignMode(config);
  } catch (const std::invalid_argument&) {
    if (primary.type == ShaperType::kNone) return std::nullopt;
    throw;
  }
  primary.frequency = mode.frequency_hz;
  primary.damping = mode.damping;
  return mode;
}

}  // namespace afcis
