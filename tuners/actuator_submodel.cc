#include "tuners/actuator_submodel.h"

#include <stdexcept>
#include <string>

#include "analysis/cubic_spline.h"

namespace afcis {

ActuatorInputs MakeActuatorInputs(const std::vector<double>& time,
                                  const std::vector<double>& current,
                                  const std::vector<double>& piston_velocity, int substeps,
                                  double initial_pressure, double initial_spool) {
  const std::size_t n = time.size();
  if (current.size() != n || piston_velocity.size() != n)
    throw std::invalid_argument("MakeActuatorInputs: " + std::to_string(n) + " times, " +
                                std::to_string(current.size()) + " currents, " +
                                std::to_string(piston_velocity.size()) + " velocities");
  if (substeps < 1) throw std::invalid_argument("MakeActuatorInputs: substeps must be >= 1");
  const CubicSpline velocity(time, piston_velocity);
  ActuatorInputs in;
  in.dt = (time.back() - time.front()) / static_cast<double>(n - 1);
  in.substeps = substeps;
  in.current = current;
  in.initial_pressure = initial_pressure;
  in.initial_spool = initial_spool;
  const int stride = 2 * substeps;
  in.stage_velocity.resize((n - 1) * stride + 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    in.stage_velocity[k * stride] = piston_velocity[k];
    for (int m = 1; m < stride; ++m)
      in.stage_velocity[k * stride + m] = velocity(time[k] + in.dt * m / stride);
  }
  in.stage_velocity.back() = piston_velocity.back();
  return in;
}

}  // namespace afcis
