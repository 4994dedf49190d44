// `kind = "fit"`: the hydraulic parameters alpha, beta, gamma, tau and kv
// (docs/model.md section 1) fitted to measured reference traces with Ceres
// (tuners/hydraulic_fit.h has the model, the residuals and the statistics).
//
// The [fit] keys and the trace format: engine/fit_spec.h.
//
// Writes into ctx.run_dir: summary.json (kind "fit": fitted values, 1-sigma,
// correlation, RMS residuals on fit and holdout traces, Ceres summary,
// iterations, time, warnings, version), fit.gp + fit.png (measured against
// fitted signals and their difference; data in fit_trace_<n>.csv and
// holdout_trace_<n>.csv), fitted_actuator.toml (an [actuator] section that
// LoadStudy reads) and report.md.
#pragma once

#include "app/run_context.h"
#include "base/json.h"
#include "study/study_file.h"

namespace afcis {

// Throws StudyError for bad input (the [fit] section, a trace file) and
// std::runtime_error when the fit fails. Returns the summary JSON.
nlohmann::json RunFit(const Study& study, const RunContext& ctx);

}  // namespace afcis
