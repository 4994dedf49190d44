#include "model/presets.h"

namespace afcis {

std::optional<Preset> PresetFromName(std::string_view name) {
  if (name == "zain2008") return Preset::kZain2008;
  if (name == "lin1997") return Preset::kLin1997;
  return std::nullopt;
}

const char* PresetName(Preset preset) {
  return preset == Preset::kZain2008 ? "zain2008" : "lin1997";
}

VehicleParams VehiclePreset(Preset) { return VehicleParams{}; }

ActuatorParams<double> ActuatorPreset(Preset preset) {
  ActuatorParams<double> p;
  if (preset == Preset::kLin1997) {
    p.alpha = 4.515e13;
    p.valve_gain = 1.0;
    p.valve_time_constant = 1.0 / 30.0;
  }
  return p;
}

}  // namespace afcis
