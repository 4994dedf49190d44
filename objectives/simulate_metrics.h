// Simulation straight to metrics: the streaming path tuners and sweeps call
// millions of times (no stored trace), and the context any metric needs.
#pragma once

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

}  // namespace afcis
