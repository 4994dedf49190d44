#include "sim/batch_simulator.h"

namespace afcis {

std::optional<std::string> BatchUnsupported(const SimulationConfig& config) {
  if (config.simulation.integrator != Integrator::kRk4)
    return "simulation.integrator = \"cvode\": batches run RK4 only";
  const SensorParams& s = config.controller.sensor;
  if (s.acc_noise_std != 0.0 || s.force_noise_std != 0.0 || s.filter_time_constant != 0.0)
    return "controller.sensor: batches run ideal sensors only";
  return std::nullopt;
}

std::optional<std::string> BatchIncompatibility(const SimulationConfig& first,
                                                const SimulationConfig& lane) {
  if (auto why = BatchUnsupported(first)) return why;
  if (auto why = BatchUnsupported(lane)) return why;
  if (lane.controller.rate != first.controller.rate)
    return "controller.rate differs from the batch's " + std::to_string(first.controller.rate) +
           " Hz";
  if (lane.SampleCount() != first.SampleCount())
    return "simulation.duration gives " + std::to_string(lane.SampleCount()) +
           " samples, the batch has " + std::to_string(first.SampleCount());
  if (lane.simulation.substeps != first.simulation.substeps)
    return "simulation.substeps differs from the batch's " +
           std::to_string(first.simulation.substeps);
  if ((lane.controller.type == ControllerType::kPassive) !=
      (first.controller.type == ControllerType::kPassive))
    return "controller.type: passive and active lanes cannot share a batch";
  return std::nullopt;
}

namespace batch_internal {

void CheckBatch(std::span<const SimulationConfig> lanes, std::span<const ImpulseSequence> shapers,
                int capacity) {
  if (lanes.empty() || static_cast<int>(lanes.size()) > capacity)
    throw std::invalid_argument("batch of " + std::to_string(lanes.size()) + " lanes: must be 1.." +
                                std::to_string(capacity));
  if (shapers.size() != lanes.size())
    throw std::invalid_argument("batch: " + std::to_string(shapers.size()) +
                                " impulse sequences for " + std::to_string(lanes.size()) +
                                " lanes");
  for (std::size_t l = 0; l < lanes.size(); ++l)
    if (auto why = BatchIncompatibility(lanes[0], lanes[l]))
      throw std::invalid_argument("batch lane " + std::to_string(l) + ": " + *why);
}

}  // namespace batch_internal

}  // namespace afcis
