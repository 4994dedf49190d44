// Simulation straight to metrics: the streaming path tuners and sweeps call
// millions of times (no stored trace), and the context any metric needs.
#pragma once

#include <span>
#include <vector>

#include "objectives/metrics.h"
#include "sim/simulator.h"

namespace afcis {

MetricContext MakeMetricContext(const SimulationConfig& config, const PsdOptions& psd,
                                double final_reference);

struct MetricRun {
  Metrics metrics;
  SimulationOutcome outcome;
};

// Road and shaper built by the caller, so repeated runs on one road reuse them.
MetricRun SimulateMetrics(const SimulationConfig& config, const PsdOptions& psd,
                          const Road& road, const ImpulseSequence& shaper);
MetricRun SimulateMetrics(const SimulationConfig& config, const PsdOptions& psd);

// Runs of many configurations on one road, each bit for bit
// SimulateMetrics(configs[i], psd, road, shapers[i]): consecutive configurations
// that can share a batch (sim/batch_simulator.h) advance together, up to
// kBatchLanes8 at a time; the others (CVODE, sensor models) run alone.
std::vector<MetricRun> SimulateMetricsBatched(std::span<const SimulationConfig> configs,
                                              const PsdOptions& psd, const Road& road,
                                              std::span<const ImpulseSequence> shapers);

}  // namespace afcis
