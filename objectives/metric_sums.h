// The running sums and maxima behind the metrics of docs/model.md section 7 that
// need one pass over the rows (everything but the settling time and the mode
// level), and their final formulas, shared by the trace form (trace_metrics.h)
// and the streaming form (streaming_metrics.h) so that both compute them alike:
//   rms = sqrt(sum x^2 / n),  vdv = (sum aw^4 dt)^(1/4),
//   defl_violation = sum max(0, |d| - limit) / n,  fractions = count / n,
//   max_tyre_load_ratio = kt max |zu - zr| / ((ms + mu) g),
//   final_mass_estimate = M' of the last row.
// Add is inline: it runs once per row inside the simulation loop.
#pragma once

#include <algorithm>
#include <cmath>

#include "objectives/metrics.h"
#include "sim/trace.h"

namespace afcis {

struct MetricSums {
  double sum_acc2 = 0, sum_aw2 = 0, sum_aw4 = 0, sum_excess = 0, sum_tyre2 = 0, sum_i2 = 0;
  double peak_acc = 0, max_defl = 0, max_tyre = 0, max_error = 0, peak_force = 0;
  long violations = 0, contact_lost = 0;
  double last_mass_estimate = 0;

  // aw: the row's Wk-filtered body acceleration.
  void Add(const TraceRow<double>& row, double aw, const MetricContext& ctx) {
    const double defl = std::abs(row.susp_defl_m);
    sum_acc2 += row.body_acc_mps2 * row.body_acc_mps2;
    peak_acc = std::max(peak_acc, std::abs(row.body_acc_mps2));
    sum_aw2 += aw * aw;
    sum_aw4 += aw * aw * aw * aw;
    max_defl = std::max(max_defl, defl);
    sum_excess += std::max(0.0, defl - ctx.deflection_limit);
    if (defl > ctx.deflection_limit) ++violations;
    sum_tyre2 += row.tyre_defl_m * row.tyre_defl_m;
    max_tyre = std::max(max_tyre, std::abs(row.tyre_defl_m));
    if (ctx.unilateral && ctx.tyre_stiffness * -row.tyre_defl_m <= -ctx.static_load)
      ++contact_lost;
    max_error = std::max(max_error, std::abs(row.body_disp_m - ctx.final_reference));
    sum_i2 += row.current_a * row.current_a;
    peak_force = std::max(peak_force, std::abs(row.force_n));
    last_mass_estimate = row.mass_estimate_kg;
  }

  // The one-pass metrics over `rows` rows (> 0); settling_time and mode_psd_db untouched.
  void FinishInto(Metrics& m, long rows, const MetricContext& ctx) const {
    const double n = static_cast<double>(rows);
    m.rms_body_acc = std::sqrt(sum_acc2 / n);
    m.peak_body_acc = peak_acc;
    m.iso2631_wk_rms = std::sqrt(sum_aw2 / n);
    m.vdv = std::pow(sum_aw4 * (1.0 / ctx.rate), 0.25);
    m.max_susp_defl = max_defl;
    m.defl_violation = sum_excess / n;
    m.defl_violation_time = violations / n;
    m.rms_tyre_defl = std::sqrt(sum_tyre2 / n);
    m.max_tyre_load_ratio = ctx.tyre_stiffness * max_tyre / ctx.static_load;
    m.contact_loss_time = contact_lost / n;
    m.rms_current = std::sqrt(sum_i2 / n);
    m.peak_force = peak_force;
    m.final_mass_estimate = last_mass_estimate;
  }
};

}  // namespace afcis
