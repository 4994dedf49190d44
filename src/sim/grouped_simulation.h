// Many configurations through the batched kernel where they can share a batch
// (sim/batch_simulator.h): each configuration joins the first group whose first
// member it is batch-compatible with (up to kBatchLanes8 lanes); a configuration
// the batch cannot run (CVODE, sensor models), or one left alone, runs in the
// scalar kernel. Every group runs on the road of its first member: the caller
// gives configurations that may share a batch the same road.
#pragma once

#include <span>
#include <vector>

#include "sim/batch_simulator.h"
#include "sim/simulator.h"

namespace afcis {

namespace grouped_internal {

template <int B, typename Observer>
void RunGroup(const std::vector<int>& group, std::span<const SimulationConfig> configs,
              std::span<const ImpulseSequence> shapers, Observer& observe,
              std::vector<SimulationOutcome>& outcomes) {
  std::vector<SimulationConfig> lanes;
  std::vector<ImpulseSequence> lane_shapers;
  for (int c : group) {
    lanes.push_back(configs[c]);
    lane_shapers.push_back(shapers[c]);
  }
  const Road road = MakeSimulationRoad(lanes.front());
  const auto out = SimulateBatch<B>(
      lanes, road, lane_shapers,
      [&](int lane, const TraceRow<double>& row) { observe(group[lane], row); });
  for (std::size_t l = 0; l < group.size(); ++l) outcomes[group[l]] = out[l];
}

}  // namespace grouped_internal

// observe(i, const TraceRow<double>&) for every logged row of configs[i]; returns
// each configuration's outcome. shapers[i] is configs[i]'s impulse sequence.
template <typename Observer>
std::vector<SimulationOutcome> SimulateGrouped(std::span<const SimulationConfig> configs,
                                               std::span<const ImpulseSequence> shapers,
                                               Observer&& observe) {
  const int n = static_cast<int>(configs.size());
  std::vector<SimulationOutcome> outcomes(n);
  std::vector<bool> taken(n, false);
  for (int first = 0; first < n; ++first) {
    if (taken[first]) continue;
    std::vector<int> group{first};
    if (!BatchUnsupported(configs[first]))
      for (int c = first + 1; c < n && static_cast<int>(group.size()) < kBatchLanes8; ++c)
        if (!taken[c] && !BatchIncompatibility(configs[first], configs[c])) group.push_back(c);
    for (int c : group) taken[c] = true;
    if (group.size() == 1) {
      const Road road = MakeSimulationRoad(configs[first]);
      outcomes[first] = Simulate(configs[first], road, shapers[first],
                                 [&](const TraceRow<double>& row) { observe(first, row); });
    } else if (static_cast<int>(group.size()) <= kBatchLanes4) {
      grouped_internal::RunGroup<kBatchLanes4>(group, configs, shapers, observe, outcomes);
    } else {
      grouped_internal::RunGroup<kBatchLanes8>(group, configs, shapers, observe, outcomes);
    }
  }
  return outcomes;
}

}  // namespace afcis
