// The metrics of docs/model.md section 7 accumulated row by row, for runs that never
// store a trace (sweeps of millions of simulations). Same definitions and same
// results as ComputeMetrics (objectives/trace_metrics.h) on the full trace, to
// rounding: running sums and maxima, a WkFilter, and two exact replacements for
// the passes over the stored trace:
// - settling time: a stack of suffix maxima (t_k, e_k = |zs - r_end|), strictly
//   decreasing in e. The last row with e > 0.02 max e is never popped (no later row
//   is as large) and never skipped (a row with e <= 0.02 running max cannot exceed
//   0.02 of the final max), so Finish finds it by scanning from the top.
// - mode level: the Welch segment layout follows from the announced row count, so
//   each open segment runs Goertzel's recurrence for the band's bins only, on
//   y_n = w[n] x_n, in Reinsch's form (stable for omega = 2 pi k / L near 0,
//   where the plain form loses digits as 1 / sin omega):
//     cos omega >= 0:  u_n = u_{n-1} - kappa s_{n-1} + y_n,  s_n = s_{n-1} + u_n,  kappa = 4 sin^2(omega/2)
//     cos omega <  0:  u_n = kappa s_{n-1} - u_{n-1} + y_n,  s_n = u_n - s_{n-1},  kappa = 4 cos^2(omega/2)
//   and after the segment's last sample |X_k|^2 = Re^2 + Im^2 with
//     Re = kappa s / 2 +- cos omega u,  Im = sin omega (s - u)
//   (Y = s_n - e^{-i omega} s_{n-1} is X_k times a unit phase). Three flops per bin
//   and sample, no table lookups; agrees with the FFT form (trace_metrics) within
//   the 1e-9 relative that tests/metrics_test.cc asks.
//   With step L/2 at most 3 segments are open at once (2 for even L).
// All allocation happens in the constructor; Add neither allocates nor touches a
// string, so it can run inside the simulation loop.
//
// A run stopped early (diverged) may call Finish after fewer rows than announced:
// the moments are then over the rows added, and the mode level averages the
// segments completed so far (still laid out for the announced length), or is
// kPsdFloorDb when none completed.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "objectives/metric_sums.h"
#include "objectives/metrics.h"
#include "objectives/trace_metrics.h"
#include "signal/iso2631_wk.h"
#include "sim/trace.h"

namespace afcis {

// Hann window of one segment length L and its power sum.
struct SegmentTables {
  std::vector<double> window;
  double window_power = 0;
};

class StreamingMetrics {
 public:
  // sample_count: the number of rows (N + 1) that will be added, >= 0
  // (std::invalid_argument otherwise). Throws std::out_of_range when ctx.psd.column
  // is not a trace column.
  StreamingMetrics(const MetricContext& ctx, long sample_count);

  // Throws std::length_error beyond sample_count rows. Inline (below): it runs
  // once per row inside the simulation loop.
  void Add(const TraceRow<double>& row);
  Metrics Finish() const;

  long rows_added() const { return added_; }

 private:
  struct Candidate {
    double time;
    double error;
  };
  static constexpr int kSlots = 3;

  void AddToSegments(long row_index, double x);
  [[noreturn]] static void ThrowTooManyRows(long sample_count);

  MetricContext ctx_;
  long sample_count_;
  WkFilter wk_;

  long added_ = 0;
  MetricSums sums_;
  std::vector<Candidate> settling_;

  // Welch layout and the band's bins [first_bin_, first_bin_ + bins_).
  int length_ = 0, step_ = 0;
  long segments_ = 0, completed_ = 0, newest_ = 0;  // newest_: the last segment begun
  int first_bin_ = 0, bins_ = 0;
  double TraceRow<double>::* psd_member_ = nullptr;  // the PSD's column
  std::shared_ptr<const SegmentTables> tables_;  // shared by all metrics of this length
  int low_bins_ = 0;                                   // bins [0, low_bins_) have cos omega >= 0
  std::vector<double> kappa_, cos_omega_, sin_omega_;  // per band bin
  std::array<std::vector<double>, kSlots> u_, s_;      // per open segment, per band bin
  std::vector<double> power_;                        // sum over completed segments
};

inline void StreamingMetrics::Add(const TraceRow<double>& row) {
  if (added_ >= sample_count_) ThrowTooManyRows(sample_count_);
  sums_.Add(row, wk_.Step(row.body_acc_mps2), ctx_);

  const double error = std::abs(row.body_disp_m - ctx_.final_reference);
  if (ctx_.settling_defined && error > kSettlingFraction * sums_.max_error) {
    while (!settling_.empty() && settling_.back().error <= error) settling_.pop_back();
    settling_.push_back({row.time_s, error});  // within the reserved capacity
  }

  if (segments_ > 0) AddToSegments(added_, row.*psd_member_);
  ++added_;
}

inline void StreamingMetrics::AddToSegments(long row_index, double x) {
  // Open segments j: j step <= row_index < j step + L. They complete in order, so
  // the oldest open one is the count completed; the newest follows the rows.
  if (newest_ + 1 < segments_ && row_index == (newest_ + 1) * step_) ++newest_;
  const long oldest = completed_;
  for (long j = oldest; j <= newest_; ++j) {
    const long n = row_index - j * step_;
    const double y = tables_->window[n] * x;
    double* u = u_[j % kSlots].data();
    double* s = s_[j % kSlots].data();
    for (int b = 0; b < low_bins_; ++b) {
      u[b] += y - kappa_[b] * s[b];
      s[b] += u[b];
    }
    for (int b = low_bins_; b < bins_; ++b) {
      u[b] = y - u[b] + kappa_[b] * s[b];
      s[b] = u[b] - s[b];
    }
    if (n == length_ - 1) {
      for (int b = 0; b < bins_; ++b) {
        const double re = 0.5 * kappa_[b] * s[b] + (b < low_bins_ ? cos_omega_[b] : -cos_omega_[b]) * u[b];
        const double im = sin_omega_[b] * (s[b] - u[b]);
        power_[b] += re * re + im * im;
        u[b] = 0.0;
        s[b] = 0.0;
      }
      ++completed_;
    }
  }
}

}  // namespace afcis
