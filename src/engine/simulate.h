// One simulation of a study and its docs/model.md section-7 metrics, writing
// nothing: the engine call under `afcis simulate`, Python's afcis.simulate and
// the C++ afcis::Simulate.
#pragma once

#include "objectives/metrics.h"
#include "sim/simulator.h"
#include "study/study_file.h"

namespace afcis {

struct SimulationRun {
  TraceResult run;  // the trace, one row per control sample, and the outcome
  Metrics metrics;
  double wall_time_s = 0;
};

SimulationRun SimulateStudy(const Study& study);

// Metrics of a stored trace of this study (the trace form of section 7).
Metrics TraceMetricsOf(const Study& study, const Trace<double>& trace);

}  // namespace afcis
