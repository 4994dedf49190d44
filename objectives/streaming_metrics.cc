#include "objectives/streaming_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "objectives/trace_metrics.h"
#include "signal/welch_psd.h"

namespace afcis {

namespace {

// The Hann window of one segment length, built once per process: a sweep's
// simulations all share the same few lengths, and L cosines per simulation
// would cost a sizeable part of the metrics themselves.
std::shared_ptr<const SegmentTables> TablesFor(int length) {
  static std::mutex mutex;
  static std::map<int, std::shared_ptr<const SegmentTables>> cache;
  std::lock_guard lock(mutex);
  std::shared_ptr<const SegmentTables>& entry = cache[length];
  if (!entry) {
    auto t = std::make_shared<SegmentTables>();
    t->window = HannWindow(length);
    for (double v : t->window) t->window_power += v * v;
    entry = std::move(t);
  }
  return entry;
}

}  // namespace

void StreamingMetrics::ThrowTooManyRows(long sample_count) {
  throw std::length_error("StreamingMetrics: more rows added than the announced sample_count " +
                          std::to_string(sample_count));
}

StreamingMetrics::StreamingMetrics(const MetricContext& ctx, long sample_count)
    : ctx_(ctx), sample_count_(sample_count), wk_(ctx.rate) {
  if (Index(ctx.psd.column) < 0 || Index(ctx.psd.column) >= kTraceColumns)
    throw std::out_of_range("psd.column = " + std::to_string(Index(ctx.psd.column)) +
                            ": must be in [0, " + std::to_string(kTraceColumns - 1) + "]");
  if (sample_count < 0)
    throw std::invalid_argument("sample_count = " + std::to_string(sample_count) +
                                ": must be >= 0");
  settling_.reserve(sample_count);
  psd_member_ = kTraceSchema<double>[Index(ctx.psd.column)].member;

  length_ = WelchSegmentLength(sample_count, ctx.psd.max_segment);
  segments_ = WelchSegmentCount(sample_count, length_);
  if (segments_ == 0) return;
  step_ = WelchStep(length_);
  tables_ = TablesFor(length_);
  const BinRange band =
      BandBins(WelchFrequencies(length_, ctx.rate), ctx.psd.band_low, ctx.psd.band_high);
  first_bin_ = band.first;
  bins_ = band.last - band.first + 1;
  for (int b = 0; b < bins_; ++b) {
    const int k = first_bin_ + b;
    const double omega = 2.0 * std::numbers::pi * k / length_;
    if (4 * k <= length_) low_bins_ = b + 1;  // cos omega >= 0
    const double half = 4 * k <= length_ ? std::sin(omega / 2) : std::cos(omega / 2);
    kappa_.push_back(4.0 * half * half);
    cos_omega_.push_back(std::cos(omega));
    sin_omega_.push_back(std::sin(omega));
  }
  for (int slot = 0; slot < kSlots; ++slot) {
    u_[slot].assign(bins_, 0.0);
    s_[slot].assign(bins_, 0.0);
  }
  power_.assign(bins_, 0.0);
}

Metrics StreamingMetrics::Finish() const {
  Metrics m;
  if (added_ == 0) return m;
  sums_.FinishInto(m, added_, ctx_);

  const double threshold = kSettlingFraction * sums_.max_error;
  if (!ctx_.settling_defined) m.settling_time = std::numeric_limits<double>::quiet_NaN();
  for (auto it = settling_.rbegin(); it != settling_.rend(); ++it) {
    if (it->error > threshold) {
      m.settling_time = it->time;
      break;
    }
  }

  double peak = 0.0;
  for (int b = 0; b < bins_ && completed_ > 0; ++b) {
    const double density =
        power_[b] * (WelchBinScale(first_bin_ + b, length_, ctx_.rate, tables_->window_power) /
                     static_cast<double>(completed_));
    peak = std::max(peak, density);
  }
  m.mode_psd_db = peak > 0.0 ? 10.0 * std::log10(peak) : kPsdFloorDb;
  return m;
}

}  // namespace afcis
