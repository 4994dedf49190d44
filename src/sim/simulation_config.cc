#include "sim/simulation_config.h"

#include <cmath>

namespace afcis {

long SimulationConfig::SampleCount() const {
  return std::lround(simulation.duration * controller.rate);
}

}  // namespace afcis
