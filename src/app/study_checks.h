// Every check `afcis run` makes before it writes anything, in one place so that
// `afcis validate` refuses exactly what `run` refuses, with the same message
// (exit 2): no section another kind reads (it would be ignored), the kind's own
// sections (tune/sweep variables, scenarios, variants, [compare] baseline,
// [frequency], [pareto]), a fit's trace files, and the run's size against the
// memory limit.
//
// Size of a run, estimated before it starts (an upper bound, not a forecast):
//   trace bytes   = samples x 14 columns x 8 B
//   memory        = traces held at once x trace bytes + sweep points x (64 B + 8 B x
//                   (variables + metrics + 2))   (design coordinates and result rows)
//   integrator steps = simulations x controller periods x substeps (RK4; CVODE adapts)
// Traces held at once: compare keeps every variant's; tune, sweep and pareto one
// per worker thread and scenario; frequency none (its simulations stream).
#pragma once

#include <cstdint>
#include <string>

#include "study/study_file.h"

namespace afcis {

struct RunEstimate {
  double simulations = 0;  // at most (a tune may converge early)
  double steps = 0;        // integrator steps in all
  double bytes = 0;        // peak memory of the run's own data
  long max_samples = 0;    // the longest simulation's samples (scenarios and variants have their own)
};

RunEstimate EstimateRun(const Study& study, int jobs);

// Half the machine's physical memory: the default --max-memory.
std::uint64_t DefaultMemoryLimit();

// Throws StudyError for anything `afcis run` would reject as bad input.
void CheckStudyBeforeRun(const Study& study, int jobs, std::uint64_t memory_limit);

// "# estimate: 1 simulation of 5001 samples, 20004 integrator steps, 1.1 MiB (limit 12 GiB)"
std::string EstimateText(const Study& study, const RunEstimate& estimate, std::uint64_t memory_limit);

}  // namespace afcis
