// The metrics of docs/model.md section 7 computed directly from a stored trace: plain
// formulas over the full columns (n = N + 1 rows, means are sample means), the
// Wk-weighted acceleration aw from a WkFilter started at zero state at row 0, and
// the mode level from the full Welch PSD (signal/welch_psd.h). This is the
// reference form; StreamingMetrics must reproduce it without storing the trace.
//   vdv = (sum aw^4 dt)^(1/4), dt = 1 / rate
//   contact_loss_time = fraction of rows with kt (zr - zu) <= -static_load
//                       (the unilateral bound; 0 for a bilateral tyre)
//   settling_time = time of the last row with |zs - r_end| > 0.02 max |zs - r_end|,
//                   0 when no row exceeds (for example a trace at rest); NaN (not
//                   reported) when !ctx.settling_defined: a sine or ISO road never ends
// An empty trace gives all zeros.
#pragma once

#include "objectives/metrics.h"
#include "sim/trace.h"

namespace afcis {

inline constexpr double kSettlingFraction = 0.02;

// Throws std::out_of_range when ctx.psd.column is not a trace column.
Metrics ComputeMetrics(const Trace<double>& trace, const MetricContext& ctx);

}  // namespace afcis
