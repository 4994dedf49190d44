// Metrics of docs/model.md section 7: the Wk weighting against the ISO 2631-1 table,
// the Welch PSD against analytic spectra and Parseval, the trace metrics on traces
// with known answers, and the streaming form against the trace form.
#include "objectives/metrics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "objectives/streaming_metrics.h"
#include "objectives/trace_metrics.h"
#include "signal/iso2631_wk.h"
#include "signal/welch_psd.h"

namespace afcis {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Iso2631Wk, AnalogMagnitudeMatchesIsoTable) {
  EXPECT_NEAR(WkAnalogMagnitude(1.0), 0.482, 0.01 * 0.482);
  EXPECT_NEAR(WkAnalogMagnitude(6.3), 1.054, 0.01 * 1.054);
  EXPECT_NEAR(WkAnalogMagnitude(16.0), 0.768, 0.01 * 0.768);
}

TEST(Iso2631Wk, AnalogBandLimits) {
  // Second-order roll-off below f1 = 0.4 Hz and (two poles above f2 plus the
  // transition's net -1 slope) above 100 Hz.
  EXPECT_LT(WkAnalogMagnitude(0.01), 1e-3);
  EXPECT_LT(WkAnalogMagnitude(1e4), 1e-3);
}

TEST(Iso2631Wk, DigitalAtTraceRateMatchesAnalogInBodyBand) {
  for (double f : {1.0, 6.3, 16.0})
    EXPECT_NEAR(WkDigitalMagnitude(f, 1000.0), WkAnalogMagnitude(f), 0.01 * WkAnalogMagnitude(f))
        << f << " Hz";
}

TEST(Iso2631Wk, DigitalBlocksDcAndPlainBilinearWarpsNearNyquist) {
  EXPECT_NEAR(WkDigitalMagnitude(0.0, 1000.0), 0.0, 1e-12);
  // No prewarping: at 100 Hz the digital low-pass corner sits lower than the analog one.
  EXPECT_LT(WkDigitalMagnitude(100.0, 1000.0), WkAnalogMagnitude(100.0));
}

TEST(Iso2631Wk, FilterSteadyStateSineAmplitudeIsDigitalMagnitude) {
  const double rate = 1000.0, f = 1.0;
  WkFilter filter(rate);
  double sum2 = 0.0;
  const int settle = 30000, measure = 10000;  // 30 s for the 0.4 Hz high-pass, 10 periods
  for (int k = 0; k < settle + measure; ++k) {
    const double y = filter.Step(std::sin(2.0 * kPi * f * k / rate));
    if (k >= settle) sum2 += y * y;
  }
  const double amplitude = std::sqrt(2.0 * sum2 / measure);
  EXPECT_NEAR(amplitude, WkDigitalMagnitude(f, rate), 1e-4);
}

TEST(Iso2631Wk, FilterStartsAtZeroStateAndResets) {
  WkFilter filter(1000.0);
  EXPECT_EQ(filter.Step(0.0), 0.0);
  const double first = filter.Step(1.0);
  filter.Step(5.0);
  filter.Reset();
  EXPECT_EQ(filter.Step(1.0), first);
}

TEST(WelchPsd, SegmentLayout) {
  EXPECT_EQ(WelchSegmentLength(5001, 4096), 4096);
  EXPECT_EQ(WelchSegmentLength(300, 4096), 300);
  EXPECT_EQ(WelchStep(999), 499);
  EXPECT_EQ(WelchSegmentCount(5001, 4096), 1);
  EXPECT_EQ(WelchSegmentCount(5001, 1024), 8);  // starts 0..3584 step 512
  EXPECT_EQ(WelchSegmentCount(300, 300), 1);
  EXPECT_EQ(WelchSegmentCount(1, 1), 0);
  const WelchPsd psd = ComputeWelchPsd(std::vector<double>(301, 1.0), 100.0, 4096);
  ASSERT_EQ(psd.frequency_hz.size(), 151u);  // k = 0..150 for odd L = 301
  EXPECT_DOUBLE_EQ(psd.frequency_hz[1], 100.0 / 301);
}

TEST(WelchPsd, PeriodicHannWindow) {
  const std::vector<double> w = HannWindow(8);
  EXPECT_EQ(w[0], 0.0);
  EXPECT_NEAR(w[4], 1.0, 1e-15);
  EXPECT_NEAR(w[2], 0.5, 1e-15);
  EXPECT_NEAR(w[6], 0.5, 1e-15);
}

TEST(WelchPsd, SineIntegratesToHalfSquaredAmplitude) {
  const double rate = 1000.0, a = 2.0, f = 50.0;  // L = 1000: bin k = 50 exactly
  std::vector<double> x(10000);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = a * std::sin(2.0 * kPi * f * k / rate + 0.3);
  const WelchPsd psd = ComputeWelchPsd(x, rate, 1000);
  const double df = psd.frequency_hz[1];
  double power = 0.0;
  for (int k = 47; k <= 53; ++k) power += psd.density[k] * df;
  EXPECT_NEAR(power, a * a / 2, 0.02 * a * a / 2);
  // The Hann main lobe of a bin-centred sine is three bins wide.
  EXPECT_LT(psd.density[47], 1e-20);
  EXPECT_NEAR(BandPeakDb(psd, 40.0, 60.0), 10 * std::log10(psd.density[50]), 1e-12);
}

TEST(WelchPsd, WhiteNoiseLevelIsTwiceVarianceOverRate) {
  const double rate = 1000.0, sigma = 0.3;
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> x(200000);
  for (double& v : x) v = noise(rng);
  const WelchPsd psd = ComputeWelchPsd(x, rate, 1024);
  double mean = 0.0;
  for (std::size_t k = 1; k + 1 < psd.density.size(); ++k) mean += psd.density[k];
  mean /= psd.density.size() - 2;
  EXPECT_NEAR(mean, sigma * sigma * 2 / rate, 0.05 * sigma * sigma * 2 / rate);
}

// One segment: sum_k P_k df = sum (w x)^2 / sum w^2 exactly (Parseval), which holds
// only if DC, Nyquist (even L) and the doubled bins are all scaled right.
TEST(WelchPsd, SingleSegmentParseval) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  for (int length : {256, 257}) {
    std::vector<double> x(length);
    for (double& v : x) v = u(rng);  // nonzero mean: DC bin carries power
    const double rate = 200.0;
    const WelchPsd psd = ComputeWelchPsd(x, rate, 4096);
    double integral = 0.0;
    for (double p : psd.density) integral += p * rate / length;
    const std::vector<double> w = HannWindow(length);
    double wx2 = 0.0, w2 = 0.0;
    for (int n = 0; n < length; ++n) {
      wx2 += w[n] * x[n] * w[n] * x[n];
      w2 += w[n] * w[n];
    }
    EXPECT_NEAR(integral, wx2 / w2, 1e-12 * wx2 / w2) << "L = " << length;
  }
}

TEST(WelchPsd, BandPeakDbPicksPeakBinInclusive) {
  WelchPsd psd;
  for (int k = 0; k <= 10; ++k) psd.frequency_hz.push_back(k);
  psd.density = {9, 1, 2, 5, 3, 1, 100, 1, 1, 1, 1};
  EXPECT_DOUBLE_EQ(BandPeakDb(psd, 1.0, 5.0), 10 * std::log10(5.0));
  EXPECT_DOUBLE_EQ(BandPeakDb(psd, 4.0, 6.0), 20.0);  // both edges inclusive
  EXPECT_DOUBLE_EQ(BandPeakDb(psd, 0.0, 0.0), 10 * std::log10(9.0));
  // No bin inside [2.6, 2.9]: the bin nearest the centre 2.75 is 3.
  EXPECT_DOUBLE_EQ(BandPeakDb(psd, 2.6, 2.9), 10 * std::log10(5.0));
  EXPECT_DOUBLE_EQ(BandPeakDb(psd, 20.0, 30.0), 0.0);  // beyond the axis: last bin
  psd.density.assign(11, 0.0);
  EXPECT_EQ(BandPeakDb(psd, 1.0, 5.0), kPsdFloorDb);
  EXPECT_EQ(BandPeakDb(WelchPsd{}, 1.0, 5.0), kPsdFloorDb);
}

// The analog Wk cascade of ISO 2631-1 (the four sections written out here from
// the standard's parameters, independent of src/signal) driven by a step of
// `amplitude` m/s^2, integrated by RK4 at 1/40 of the sample period; returns
// the RMS of its output at the samples t_k = k / rate, k = 0..rows-1. The
// bilinear filter sees the step as a ramp over [-h, 0], i.e. a step at -h/2,
// so the analog step starts there too.
double AnalogWkStepRms(double amplitude, int rows, double rate) {
  struct Section {
    double n2, n1, n0, d1, d0;  // (n2 s^2 + n1 s + n0) / (s^2 + d1 s + d0)
  };
  const double w = 2 * kPi, r2 = std::sqrt(2.0);
  const double w1 = w * 0.4, w2 = w * 100, w3 = w * 12.5, w4 = w * 12.5, w5 = w * 2.37, w6 = w * 3.35;
  const Section sections[4] = {
      {1, 0, 0, r2 * w1, w1 * w1},                         // high-pass
      {0, 0, w2 * w2, r2 * w2, w2 * w2},                   // low-pass
      {0, w4 * w4 / w3, w4 * w4, w4 / 0.63, w4 * w4},      // transition
      {1, w5 / 0.91, w5 * w5, w6 / 0.91, w6 * w6}};        // upward step
  using State = std::array<double, 8>;
  // Controllable canonical form per section: x1' = x2, x2' = u - d0 x1 - d1 x2,
  // y = (n0 - n2 d0) x1 + (n1 - n2 d1) x2 + n2 u; each output drives the next.
  auto derivative = [&](const State& x, State& dx) {
    double u = amplitude;
    for (int i = 0; i < 4; ++i) {
      const Section& q = sections[i];
      const double x1 = x[2 * i], x2 = x[2 * i + 1];
      dx[2 * i] = x2;
      dx[2 * i + 1] = u - q.d0 * x1 - q.d1 * x2;
      u = (q.n0 - q.n2 * q.d0) * x1 + (q.n1 - q.n2 * q.d1) * x2 + q.n2 * u;
    }
    return u;
  };
  State x{}, k1, k2, k3, k4, tmp;
  auto step = [&](double h) {
    auto axpy = [&](const State& k, double c) { for (int i = 0; i < 8; ++i) tmp[i] = x[i] + c * k[i]; };
    derivative(x, k1);
    axpy(k1, h / 2);
    derivative(tmp, k2);
    axpy(k2, h / 2);
    derivative(tmp, k3);
    axpy(k3, h);
    derivative(tmp, k4);
    for (int i = 0; i < 8; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  };
  const double h = 1.0 / rate;
  for (int j = 0; j < 20; ++j) step(h / 40);  // -h/2 .. 0
  double sum2 = 0;
  for (int k = 0; k < rows; ++k) {
    State unused;
    const double y = derivative(x, unused);
    sum2 += y * y;
    for (int j = 0; j < 40; ++j) step(h / 40);
  }
  return std::sqrt(sum2 / rows);
}

TraceRow<double> ZeroRow(double t) { return {t, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}; }

TEST(TraceMetrics, EmptyTraceGivesZeros) {
  const Metrics m = ComputeMetrics({}, MetricContext{});
  for (const MetricInfo& info : kMetricTable) EXPECT_EQ(m.*info.member, 0.0) << info.name;
}

TEST(TraceMetrics, HandBuiltTraceHasKnownValues) {
  MetricContext ctx;  // 1000 Hz, kt 190000 N/m, static load 3423.69 N, limit 0.06 m
  ctx.unilateral = true;
  Trace<double> trace;
  for (int k = 0; k < 1000; ++k) {
    TraceRow<double> row = ZeroRow(k / ctx.rate);
    row.body_acc_mps2 = -2.0;
    row.force_n = k % 2 ? 300.0 : -450.0;
    row.current_a = 0.01;
    row.susp_defl_m = k % 4 == 0 ? -0.07 : 0.01;  // 1 row in 4 exceeds by 0.01 m
    row.tyre_defl_m = k < 100 ? 0.02 : 0.0;       // 0.02 > 3423.69 / 190000 m: lifted
    row.body_disp_m = k <= 300 ? 0.5 : (k < 900 ? 0.009 : 0.0);  // 0.009 < 0.02 * 0.5
    trace.push_back(row);
  }
  const Metrics m = ComputeMetrics(trace, ctx);
  EXPECT_NEAR(m.rms_body_acc, 2.0, 1e-13);
  EXPECT_DOUBLE_EQ(m.peak_body_acc, 2.0);
  EXPECT_DOUBLE_EQ(m.peak_force, 450.0);
  EXPECT_NEAR(m.rms_current, 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(m.max_susp_defl, 0.07);
  EXPECT_DOUBLE_EQ(m.defl_violation_time, 0.25);
  EXPECT_NEAR(m.defl_violation, 0.25 * 0.01, 1e-15);
  EXPECT_NEAR(m.rms_tyre_defl, 0.02 * std::sqrt(0.1), 1e-15);
  EXPECT_DOUBLE_EQ(m.max_tyre_load_ratio, 190000.0 * 0.02 / 3423.69);
  EXPECT_DOUBLE_EQ(m.contact_loss_time, 0.1);
  EXPECT_DOUBLE_EQ(m.settling_time, 0.3);
  // A constant acceleration is blocked by the Wk high-pass but its onset is not:
  // the weighted RMS is that of the analog Wk's step response over the second.
  EXPECT_NEAR(m.iso2631_wk_rms, AnalogWkStepRms(-2.0, 1000, ctx.rate), 0.01 * m.iso2631_wk_rms);

  ctx.unilateral = false;
  EXPECT_EQ(ComputeMetrics(trace, ctx).contact_loss_time, 0.0);
}

TEST(TraceMetrics, SettlingTimeIsZeroAtRestAndRelativeToFinalReference) {
  MetricContext ctx;
  Trace<double> trace;
  for (int k = 0; k < 100; ++k) trace.push_back(ZeroRow(k / ctx.rate));
  EXPECT_EQ(ComputeMetrics(trace, ctx).settling_time, 0.0);
  // A step to r_end = 0.1 m reached at row 40: rows before it are 0.1 m off.
  ctx.final_reference = 0.1;
  for (int k = 0; k < 100; ++k) trace[k].body_disp_m = k < 40 ? 0.0 : 0.1;
  EXPECT_DOUBLE_EQ(ComputeMetrics(trace, ctx).settling_time, 0.039);
}

TEST(TraceMetrics, WeightedRmsAndVdvOfSine) {
  MetricContext ctx;
  const double a = 1.5, f = 4.0;
  Trace<double> trace;
  for (int k = 0; k <= 40000; ++k) {  // 40 s: the 0.4 Hz high-pass transient is negligible
    TraceRow<double> row = ZeroRow(k / ctx.rate);
    row.body_acc_mps2 = a * std::sin(2.0 * kPi * f * row.time_s);
    trace.push_back(row);
  }
  const Metrics m = ComputeMetrics(trace, ctx);
  const double amplitude = a * WkDigitalMagnitude(f, ctx.rate);
  EXPECT_NEAR(m.iso2631_wk_rms, amplitude / std::sqrt(2.0), 0.005 * amplitude);
  EXPECT_NEAR(m.rms_body_acc, a / std::sqrt(2.0), 1e-4);
  // mean(sin^4) = 3/8, so vdv = A (3/8 T)^(1/4).
  EXPECT_NEAR(m.vdv, amplitude * std::pow(0.375 * 40.0, 0.25), 0.005 * amplitude);
}

TEST(TraceMetrics, RejectsBadPsdColumn) {
  MetricContext ctx;
  ctx.psd.column = static_cast<TraceColumn>(kTraceColumns);
  EXPECT_THROW(ComputeMetrics({ZeroRow(0)}, ctx), std::out_of_range);
  EXPECT_THROW(StreamingMetrics(ctx, 10), std::out_of_range);
}

enum class Shape { kDecaying, kRandom, kUnilateral };

Trace<double> SyntheticTrace(Shape shape, int rows, double rate, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Trace<double> trace;
  for (int k = 0; k < rows; ++k) {
    const double t = k / rate;
    TraceRow<double> row = ZeroRow(t);
    const double decay = std::exp(-1.5 * t);
    row.road_m = 0.05 * std::sin(2.0 * kPi * 0.7 * t);
    row.body_disp_m = 0.04 * decay * std::sin(2.0 * kPi * 1.3 * t) + 0.01 * (1 - decay);
    row.wheel_disp_m = 0.02 * decay * std::sin(2.0 * kPi * 9.4 * t);
    row.body_acc_mps2 =
        -0.04 * std::pow(2.0 * kPi * 1.3, 2) * decay * std::sin(2.0 * kPi * 1.3 * t);
    row.force_n = 800.0 * decay * std::cos(2.0 * kPi * 1.3 * t);
    row.current_a = 0.02 * decay * std::sin(2.0 * kPi * 2.0 * t);
    if (shape != Shape::kDecaying) {
      row.body_acc_mps2 += 3.0 * noise(rng);
      row.wheel_disp_m += 0.01 * noise(rng);
      row.current_a += 0.005 * noise(rng);
    }
    row.susp_defl_m = row.body_disp_m - row.wheel_disp_m + (k % 97 == 0 ? 0.07 : 0.0);
    row.tyre_defl_m = row.wheel_disp_m - row.road_m;
    trace.push_back(row);
  }
  return trace;
}

Metrics Stream(const Trace<double>& trace, const MetricContext& ctx, long announced) {
  StreamingMetrics streaming(ctx, announced);
  for (const TraceRow<double>& row : trace) streaming.Add(row);
  return streaming.Finish();
}

void ExpectSameMetrics(const Metrics& streamed, const Metrics& stored) {
  for (const MetricInfo& info : kMetricTable) {
    const double want = stored.*info.member;
    EXPECT_NEAR(streamed.*info.member, want, std::max(1e-12, 1e-9 * std::abs(want))) << info.name;
  }
}

TEST(StreamingMetrics, EqualsTraceFormOnFullTraces) {
  const double rate = 1000.0;
  for (Shape shape : {Shape::kDecaying, Shape::kRandom, Shape::kUnilateral}) {
    const Trace<double> trace = SyntheticTrace(shape, 5001, rate, 42);
    MetricContext ctx;
    ctx.unilateral = shape == Shape::kUnilateral;
    ctx.final_reference = 0.01;
    // Overlapping layouts: one 4096 segment, eight 1024 segments, and odd L (3 open).
    for (int segment : {4096, 1024, 999}) {
      for (TraceColumn column :
           {TraceColumn::kSuspDefl, TraceColumn::kBodyDisp, TraceColumn::kBodyAcc}) {
        ctx.psd.max_segment = segment;
        ctx.psd.column = column;
        SCOPED_TRACE(testing::Message() << "shape " << static_cast<int>(shape) << " segment "
                                        << segment << " column " << Index(column));
        const Metrics stored = ComputeMetrics(trace, ctx);
        ExpectSameMetrics(Stream(trace, ctx, 5001), stored);
        if (shape == Shape::kUnilateral) {
          EXPECT_GT(stored.contact_loss_time, 0.0);
          EXPECT_LT(stored.contact_loss_time, 1.0);
        }
      }
    }
    EXPECT_GT(ComputeMetrics(trace, ctx).settling_time, 1.0);
  }
}

TEST(StreamingMetrics, EqualsTraceFormOnShortTraceAndNarrowBand) {
  const Trace<double> trace = SyntheticTrace(Shape::kRandom, 300, 1000.0, 3);
  MetricContext ctx;  // L = 300 = the whole trace; bins 3.33 Hz apart
  ExpectSameMetrics(Stream(trace, ctx, 300), ComputeMetrics(trace, ctx));
  ctx.psd.band_low = 1.0;  // no bin inside: nearest the centre
  ctx.psd.band_high = 1.2;
  ctx.psd.column = TraceColumn::kBodyAcc;
  ExpectSameMetrics(Stream(trace, ctx, 300), ComputeMetrics(trace, ctx));
}

// Bins above rate / 4 (cos omega < 0) take the other form of the recurrence: a
// band up to Nyquist on white noise, where the peak can sit anywhere.
TEST(StreamingMetrics, EqualsTraceFormUpToNyquist) {
  const Trace<double> trace = SyntheticTrace(Shape::kRandom, 2001, 1000.0, 9);
  MetricContext ctx;
  ctx.psd.max_segment = 512;
  ctx.psd.column = TraceColumn::kBodyAcc;  // white noise on top
  for (double low : {0.5, 200.0, 260.0}) {
    ctx.psd.band_low = low;
    ctx.psd.band_high = 500.0;
    SCOPED_TRACE(low);
    ExpectSameMetrics(Stream(trace, ctx, 2001), ComputeMetrics(trace, ctx));
  }
}

TEST(StreamingMetrics, EarlyFinishUsesRowsAddedAndCompletedSegments) {
  const Trace<double> full = SyntheticTrace(Shape::kRandom, 5001, 1000.0, 9);
  MetricContext ctx;
  ctx.psd.max_segment = 1024;
  // 3000 of 5001 rows: segments starting at 0, 512, 1024, 1536 complete, the same
  // layout the trace form picks for 3000 rows.
  const Trace<double> head(full.begin(), full.begin() + 3000);
  ExpectSameMetrics(Stream(head, ctx, 5001), ComputeMetrics(head, ctx));
  // No segment completed: the moments are still there, the mode level is the floor.
  const Trace<double> stub(full.begin(), full.begin() + 500);
  const Metrics early = Stream(stub, ctx, 5001);
  EXPECT_EQ(early.mode_psd_db, kPsdFloorDb);
  EXPECT_DOUBLE_EQ(early.rms_body_acc, ComputeMetrics(stub, ctx).rms_body_acc);
  EXPECT_EQ(Stream({}, ctx, 5001).rms_body_acc, 0.0);
}

TEST(StreamingMetrics, RejectsRowsBeyondAnnounced) {
  StreamingMetrics streaming(MetricContext{}, 2);
  streaming.Add(ZeroRow(0.0));
  streaming.Add(ZeroRow(0.001));
  EXPECT_THROW(streaming.Add(ZeroRow(0.002)), std::length_error);
  EXPECT_EQ(streaming.rows_added(), 2);
}

TEST(MetricTable, FindMetricByName) {
  for (const MetricInfo& info : kMetricTable) {
    const auto found = FindMetric(info.name);
    ASSERT_TRUE(found.has_value()) << info.name;
    EXPECT_EQ(found->member, info.member);
  }
  const auto vdv = FindMetric("vdv");
  ASSERT_TRUE(vdv.has_value());
  EXPECT_EQ(vdv->unit, "m/s^1.75");
  Metrics m;
  m.vdv = 1.25;
  EXPECT_EQ(m.*(vdv->member), 1.25);
  EXPECT_FALSE(FindMetric("VDV").has_value());
  EXPECT_FALSE(FindMetric("").has_value());
}

// final_mass_estimate is M' of the last row (docs/model.md section 2.1), in the
// trace form and the streaming form, whatever M' did before.
TEST(MetricTable, FinalMassEstimateIsTheLastRowsMass) {
  Trace<double> trace(50, TraceRow<double>{});
  for (std::size_t k = 0; k < trace.size(); ++k) {
    trace[k].time_s = 1e-3 * k;
    trace[k].mass_estimate_kg = 290.0 + 3.0 * k - (k == 49 ? 100.0 : 0.0);
  }
  const MetricContext ctx;
  EXPECT_EQ(ComputeMetrics(trace, ctx).final_mass_estimate, 290.0 + 147.0 - 100.0);
  StreamingMetrics streaming(ctx, static_cast<long>(trace.size()));
  for (const TraceRow<double>& row : trace) streaming.Add(row);
  EXPECT_EQ(streaming.Finish().final_mass_estimate, 290.0 + 147.0 - 100.0);
  EXPECT_EQ(FindMetric("final_mass_estimate")->unit, "kg");
}

TEST(MetricTable, ComfortLabelBoundaries) {
  EXPECT_EQ(ComfortLabel(0.0), "not uncomfortable");
  EXPECT_EQ(ComfortLabel(0.3149), "not uncomfortable");
  EXPECT_EQ(ComfortLabel(0.315), "a little uncomfortable");
  EXPECT_EQ(ComfortLabel(0.6299), "a little uncomfortable");
  EXPECT_EQ(ComfortLabel(0.63), "fairly uncomfortable");
  EXPECT_EQ(ComfortLabel(1.0), "uncomfortable");
  EXPECT_EQ(ComfortLabel(1.6), "very uncomfortable");
  EXPECT_EQ(ComfortLabel(2.4999), "very uncomfortable");
  EXPECT_EQ(ComfortLabel(2.5), "extremely uncomfortable");
}

}  // namespace
}  // namespace afcis
