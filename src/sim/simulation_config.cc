#include "sim/simulation_config.h"

#include <cmath>

namespace afcis {

long SimulationConfig::SampleCount() const {
  return std::lround(simulation.duration * controller.rate);
}

void MatchControllerModel(SimulationConfig& config) {
  config.controller.model_spring_stiffness = config.vehicle.spring_stiffness;
  config.controller.model_damping = config.vehicle.damping;
}

StageGrid StageGridOf(const SimulationConfig& config) {
  return {config.controller.rate, config.simulation.substeps, config.SampleCount()};
}

Road MakeSimulationRoad(const SimulationConfig& config) {
  if (config.simulation.integrator != Integrator::kRk4) return MakeRoad(config.road);
  return MakeRoad(config.road, StageGridOf(config));
}

}  // namespace afcis

namespace afcis {

bool KeyChangesSimulationRoad(std::string_view key_path) {
  return key_path.starts_with("road.") || key_path.starts_with("simulation.") ||
         key_path == "controller.rate";
}

}  // namespace afcis
