#include "signal/welch_psd.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/FFT>

namespace afcis {

std::vector<double> HannWindow(int length) {
  std::vector<double> w(length);
  for (int n = 0; n < length; ++n) w[n] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * n / length);
  return w;
}

int WelchSegmentLength(long count, int max_segment) {
  return static_cast<int>(std::min<long>(count, max_segment));
}

int WelchStep(int segment_length) { return segment_length / 2; }

long WelchSegmentCount(long count, int segment_length) {
  if (segment_length < 2 || count < segment_length) return 0;
  return (count - segment_length) / WelchStep(segment_length) + 1;
}

double WelchBinScale(int k, int segment_length, double rate_hz, double window_power) {
  const double one_sided = (k > 0 && 2 * k < segment_length) ? 2.0 : 1.0;
  return one_sided / (rate_hz * window_power);
}

std::vector<double> WelchFrequencies(int segment_length, double rate_hz) {
  std::vector<double> f(segment_length / 2 + 1);
  for (int k = 0; k < static_cast<int>(f.size()); ++k) f[k] = k * rate_hz / segment_length;
  return f;
}

WelchPsd ComputeWelchPsd(const double* x, long count, double rate_hz, int max_segment) {
  const int length = WelchSegmentLength(count, max_segment);
  const long segments = WelchSegmentCount(count, length);
  if (segments == 0) return {};
  const int step = WelchStep(length);
  const std::vector<double> window = HannWindow(length);
  double window_power = 0.0;
  for (double v : window) window_power += v * v;

  WelchPsd psd;
  psd.frequency_hz = WelchFrequencies(length, rate_hz);
  psd.density.assign(psd.frequency_hz.size(), 0.0);
  Eigen::FFT<double> fft;
  std::vector<double> segment(length);
  std::vector<std::complex<double>> spectrum;
  for (long j = 0; j < segments; ++j) {
    const double* start = x + j * step;
    for (int n = 0; n < length; ++n) segment[n] = window[n] * start[n];
    fft.fwd(spectrum, segment);
    for (int k = 0; k < static_cast<int>(psd.density.size()); ++k)
      psd.density[k] += std::norm(spectrum[k]);
  }
  for (int k = 0; k < static_cast<int>(psd.density.size()); ++k)
    psd.density[k] *= WelchBinScale(k, length, rate_hz, window_power) / segments;
  return psd;
}

WelchPsd ComputeWelchPsd(const std::vector<double>& x, double rate_hz, int max_segment) {
  return ComputeWelchPsd(x.data(), static_cast<long>(x.size()), rate_hz, max_segment);
}

BinRange BandBins(const std::vector<double>& frequency_hz, double lo_hz, double hi_hz) {
  const auto first = std::lower_bound(frequency_hz.begin(), frequency_hz.end(), lo_hz);
  const auto end = std::upper_bound(frequency_hz.begin(), frequency_hz.end(), hi_hz);
  if (first < end)
    return {static_cast<int>(first - frequency_hz.begin()),
            static_cast<int>(end - frequency_hz.begin()) - 1};
  if (frequency_hz.empty()) return {};
  const double centre = 0.5 * (lo_hz + hi_hz);
  int nearest = 0;
  for (int k = 1; k < static_cast<int>(frequency_hz.size()); ++k)
    if (std::abs(frequency_hz[k] - centre) < std::abs(frequency_hz[nearest] - centre)) nearest = k;
  return {nearest, nearest};
}

double BandPeakDb(const WelchPsd& psd, double lo_hz, double hi_hz) {
  const BinRange bins = BandBins(psd.frequency_hz, lo_hz, hi_hz);
  double peak = 0.0;
  for (int k = bins.first; k <= bins.last; ++k) peak = std::max(peak, psd.density[k]);
  return peak > 0.0 ? 10.0 * std::log10(peak) : kPsdFloorDb;
}

}  // namespace afcis
