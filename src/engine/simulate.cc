#include "engine/simulate.h"

#include <chrono>

#include "objectives/simulate_metrics.h"
#include "objectives/trace_metrics.h"

namespace afcis {

Metrics TraceMetricsOf(const Study& study, const Trace<double>& trace) {
  // r_end is the reference at the last planned sample, also for a run that stopped early.
  const Road road = MakeSimulationRoad(study.config);
  const double r_end = FinalReference(study.config, road, DesignShaper(study.config.shaper));
  return ComputeMetrics(trace, MakeMetricContext(study.config, study.psd, r_end));
}

SimulationRun SimulateStudy(const Study& study) {
  SimulationRun r;
  const auto start = std::chrono::steady_clock::now();
  r.run = SimulateTrace(study.config);
  r.metrics = TraceMetricsOf(study, r.run.trace);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace afcis
