// The metrics of MODEL.md section 7 accumulated row by row, for runs that never
// store a trace (sweeps of millions of simulations). Same definitions and same
// results as ComputeMetrics (objectives/trace_metrics.h) on the full trace, to
// rounding: running sums and maxima, a WkFilter, and two exact replacements for
// the passes over the stored trace:
// - settling time: a stack of suffix maxima (t_k, e_k = |zs - r_end|), strictly
//   decreasing in e. The last row with e > 0.02 max e is never popped (no later row
//   is as large) and never skipped (a row with e <= 0.02 running max cannot exceed
//   0.02 of the final max), so Finish finds it by scanning from the top.
// - mode level: the Welch segment layout follows from the announced row count, so
//   each open segment keeps running DFT sums X_k += w[n] x e^{-2 pi i k n / L} for
//   the band's bins only (tables of length L, index k n mod L). With step L/2 at
//   most 3 segments are open at once (2 for even L).
// All allocation happens in the constructor; Add neither allocates nor touches a
// string, so it can run inside the simulation loop.
//
// A run stopped early (diverged) may call Finish after fewer rows than announced:
// the moments are then over the rows added, and the mode level averages the
// segments completed so far (still laid out for the announced length), or is
// kPsdFloorDb when none completed.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "objectives/metrics.h"
#include "signal/iso2631_wk.h"
#include "sim/trace.h"

namespace afcis {

// Hann window, its power sum, and cos/sin(2 pi n / L) of one segment length L.
struct SegmentTables {
  std::vector<double> window, cos, sin;
  double window_power = 0;
};

class StreamingMetrics {
 public:
  // sample_count: the number of rows (N + 1) that will be added, >= 0
  // (std::invalid_argument otherwise). Throws std::out_of_range when ctx.psd.column
  // is not a trace column.
  StreamingMetrics(const MetricContext& ctx, long sample_count);

  // Throws std::length_error beyond sample_count rows.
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

  MetricContext ctx_;
  long sample_count_;
  WkFilter wk_;

  long added_ = 0;
  double sum_acc2_ = 0, sum_aw2_ = 0, sum_aw4_ = 0, sum_excess_ = 0, sum_tyre2_ = 0;
  double sum_i2_ = 0;
  double peak_acc_ = 0, max_defl_ = 0, max_tyre_ = 0, max_error_ = 0, peak_force_ = 0;
  long violations_ = 0, contact_lost_ = 0;
  std::vector<Candidate> settling_;

  // Welch layout and the band's bins [first_bin_, first_bin_ + bins_).
  int length_ = 0, step_ = 0;
  long segments_ = 0, completed_ = 0;
  int first_bin_ = 0, bins_ = 0;
  double TraceRow<double>::* psd_member_ = nullptr;  // the PSD's column
  std::shared_ptr<const SegmentTables> tables_;  // shared by all metrics of this length
  std::array<std::vector<double>, kSlots> re_, im_;  // per open segment, per band bin
  std::vector<double> power_;                        // sum over completed segments
};

}  // namespace afcis
