#include "analysis/sine_response.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "base/number_text.h"
#include "base/parallel_for.h"
#include "sim/grouped_simulation.h"

namespace afcis {
namespace {

using Complex = std::complex<double>;

// The four outputs, then the road and the reference.
constexpr int kChannels = kResponseOutputs + 2;
constexpr int kRoadChannel = kResponseOutputs;
constexpr int kReferenceChannel = kResponseOutputs + 1;

// e^{-j 2 pi m i / N}, i = 0..N-1, the angle reduced exactly (m i mod N) first.
std::vector<Complex> DftBasis(const SineRecord& r) {
  std::vector<Complex> basis(r.record_samples);
  const double n = static_cast<double>(r.record_samples);
  for (long i = 0; i < r.record_samples; ++i) {
    const long turn = (r.periods * i) % r.record_samples;
    basis[i] = std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(turn) / n);
  }
  return basis;
}

// Sums over the record of one run: the first harmonic and the first two moments of
// each channel, the values taken relative to the record's first sample (the
// fundamental's bin is blind to a constant; the variance loses no digits to it).
class HarmonicAccumulator {
 public:
  HarmonicAccumulator(const SineRecord& record, const std::vector<Complex>& basis)
      : record_(record), basis_(basis) {}

  void Add(const TraceRow<double>& row) {
    const long i = next_row_++ - record_.settle_samples;
    if (i < 0 || i >= record_.record_samples) return;
    const double y[kChannels] = {row.body_disp_m, row.body_acc_mps2, row.susp_defl_m,
                                 row.tyre_defl_m, row.road_m,        row.reference_m};
    for (int c = 0; c < kChannels; ++c) {
      if (i == 0) shift_[c] = y[c];
      const double v = y[c] - shift_[c];
      sum_[c] += v;
      sum_sq_[c] += v * v;
      dft_[c] += v * basis_[i];
    }
    ++taken_;
  }

  SinePoint Finish(double requested_hz, const SimulationOutcome& outcome) const {
    SinePoint p;
    p.requested_hz = requested_hz;
    p.frequency_hz = record_.frequency_hz;
    p.outcome = outcome;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (outcome.diverged || taken_ != record_.record_samples) {
      p.h.fill(Complex(nan, nan));
      p.reference = Complex(nan, nan);
      p.distortion.fill(nan);
      return p;
    }
    const double n = static_cast<double>(record_.record_samples);
    const Complex road = dft_[kRoadChannel];
    for (int o = 0; o < kResponseOutputs; ++o) {
      p.h[o] = dft_[o] / road;
      const double mean = sum_[o] / n;
      const double variance = sum_sq_[o] / n - mean * mean;
      const double fundamental = 2.0 * std::norm(dft_[o]) / (n * n);
      p.distortion[o] = std::sqrt(std::max(0.0, variance - fundamental) / fundamental);
    }
    p.reference = dft_[kReferenceChannel] / road;
    return p;
  }

 private:
  const SineRecord& record_;
  const std::vector<Complex>& basis_;
  long next_row_ = 0;
  long taken_ = 0;
  double shift_[kChannels] = {};
  double sum_[kChannels] = {};
  double sum_sq_[kChannels] = {};
  Complex dft_[kChannels] = {};
};

SimulationConfig SineConfig(const SimulationConfig& variant, const SineRecord& r, double amplitude) {
  SimulationConfig c = variant;
  c.road.type = RoadType::kSine;
  c.road.sine = SineParams{amplitude, r.frequency_hz, 0.0};
  c.simulation.duration = static_cast<double>(r.settle_samples + r.record_samples) / c.controller.rate;
  return c;
}

// Every variant at one asked frequency; point[v] receives variant v's result.
// Variants with the same rate have the same record, hence the same road.
void RunFrequency(std::span<const SimulationConfig> variants, std::span<const ImpulseSequence> shapers,
                  double frequency_hz, const SineSettings& settings, std::vector<SinePoint*>& point) {
  const int nv = static_cast<int>(variants.size());
  std::vector<SineRecord> plans;
  std::vector<SimulationConfig> configs;
  std::vector<std::vector<Complex>> bases;
  for (const SimulationConfig& v : variants) {
    plans.push_back(PlanSineRecord(frequency_hz, v.controller.rate, settings));
    configs.push_back(SineConfig(v, plans.back(), settings.amplitude));
  }
  for (const SineRecord& r : plans) bases.push_back(DftBasis(r));
  std::vector<HarmonicAccumulator> acc;
  for (int v = 0; v < nv; ++v) acc.emplace_back(plans[v], bases[v]);
  const std::vector<SimulationOutcome> outcomes = SimulateGrouped(
      configs, shapers, [&](int v, const TraceRow<double>& row) { acc[v].Add(row); });
  for (int v = 0; v < nv; ++v) *point[v] = acc[v].Finish(frequency_hz, outcomes[v]);
}

}  // namespace

SineRecord PlanSineRecord(double frequency_hz, double rate, const SineSettings& settings) {
  if (!(frequency_hz > 0.0 && frequency_hz < 0.5 * rate))
    throw std::invalid_argument("sine response: frequency = " + FormatNumber(frequency_hz) +
                                " Hz: must be > 0 and < rate / 2 = " + FormatNumber(0.5 * rate) + " Hz");
  SineRecord r;
  r.settle_samples = static_cast<long>(std::ceil(settings.settle * rate - 1e-9));
  r.periods = std::max(1L, static_cast<long>(std::ceil(frequency_hz * settings.min_record - 1e-9)));
  r.record_samples = std::lround(static_cast<double>(r.periods) * rate / frequency_hz);
  if (r.record_samples <= 2 * r.periods) r.record_samples = 2 * r.periods + 1;
  r.frequency_hz = static_cast<double>(r.periods) * rate / static_cast<double>(r.record_samples);
  return r;
}

std::vector<std::vector<SinePoint>> SineFrequencyResponse(
    std::span<const SimulationConfig> variants, std::span<const double> frequencies_hz,
    const SineSettings& settings, const std::function<void()>& done) {
  if (!(settings.amplitude > 0.0 && settings.settle >= 0.0 && settings.min_record > 0.0))
    throw std::invalid_argument("sine response: amplitude = " + FormatNumber(settings.amplitude) +
                                " m, settle = " + FormatNumber(settings.settle) + " s, min_record = " +
                                FormatNumber(settings.min_record) +
                                " s: need amplitude > 0, settle >= 0, min_record > 0");
  const long nf = static_cast<long>(frequencies_hz.size());
  std::vector<std::vector<SinePoint>> result(variants.size(), std::vector<SinePoint>(nf));
  std::vector<ImpulseSequence> shapers;
  for (const SimulationConfig& v : variants) shapers.push_back(DesignShaper(v.shaper));
  ParallelFor(nf, settings.jobs, [&](long i) {
    if (settings.stop && settings.stop()) return;
    std::vector<SinePoint*> point;
    for (auto& row : result) point.push_back(&row[i]);
    RunFrequency(variants, shapers, frequencies_hz[i], settings, point);
    if (done) done();
  });
  return result;
}

}  // namespace afcis
