#include "objectives/trace_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "objectives/metric_sums.h"
#include "signal/iso2631_wk.h"
#include "signal/welch_psd.h"

namespace afcis {

Metrics ComputeMetrics(const Trace<double>& trace, const MetricContext& ctx) {
  if (Index(ctx.psd.column) < 0 || Index(ctx.psd.column) >= kTraceColumns)
    throw std::out_of_range("psd.column = " + std::to_string(Index(ctx.psd.column)) +
                            ": must be in [0, " + std::to_string(kTraceColumns - 1) + "]");
  Metrics m;
  if (trace.empty()) return m;
  WkFilter wk(ctx.rate);
  MetricSums sums;
  std::vector<double> psd_input(trace.size());
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const TraceRow<double>& row = trace[k];
    sums.Add(row, wk.Step(row.body_acc_mps2), ctx);
    psd_input[k] = Value(row, ctx.psd.column);
  }
  sums.FinishInto(m, static_cast<long>(trace.size()), ctx);

  // Second pass: the threshold depends on the maximum over the whole trace.
  const double threshold = kSettlingFraction * sums.max_error;
  if (!ctx.settling_defined) m.settling_time = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = ctx.settling_defined ? trace.size() : 0; k-- > 0;) {
    if (std::abs(trace[k].body_disp_m - ctx.final_reference) > threshold) {
      m.settling_time = trace[k].time_s;
      break;
    }
  }
  m.mode_psd_db = BandPeakDb(ComputeWelchPsd(psd_input, ctx.rate, ctx.psd.max_segment),
                             ctx.psd.band_low, ctx.psd.band_high);
  return m;
}

}  // namespace afcis
