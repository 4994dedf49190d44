#include "signal/iso2631_wk.h"

#include <cmath>
#include <complex>
#include <numbers>

namespace afcis {

namespace {

constexpr double kF1 = 0.4, kF2 = 100.0, kF3 = 12.5, kF4 = 12.5, kQ4 = 0.63;
constexpr double kF5 = 2.37, kQ5 = 0.91, kF6 = 3.35, kQ6 = 0.91;

// H(s) = (n2 s^2 + n1 s + n0) / (d2 s^2 + d1 s + d0).
struct AnalogSection {
  double n2, n1, n0;
  double d2, d1, d0;
};

double Omega(double f) { return 2.0 * std::numbers::pi * f; }

std::array<AnalogSection, kWkSections> AnalogSections() {
  const double w1 = Omega(kF1), w2 = Omega(kF2), w3 = Omega(kF3), w4 = Omega(kF4);
  const double w5 = Omega(kF5), w6 = Omega(kF6);
  const double sqrt2 = std::numbers::sqrt2;
  return {{
      {1, 0, 0, 1, sqrt2 * w1, w1 * w1},
      {0, 0, w2 * w2, 1, sqrt2 * w2, w2 * w2},
      {0, 1 / w3, 1, 1 / (w4 * w4), 1 / (kQ4 * w4), 1},
      {1, w5 / kQ5, w5 * w5, 1, w6 / kQ6, w6 * w6},
  }};
}

std::complex<double> Evaluate(const AnalogSection& h, std::complex<double> s) {
  return (h.n2 * s * s + h.n1 * s + h.n0) / (h.d2 * s * s + h.d1 * s + h.d0);
}

// Substituting s = k (1 - z^-1) / (1 + z^-1) and clearing (1 + z^-1)^2.
Biquad Bilinear(const AnalogSection& h, double k) {
  const double k2 = k * k;
  const double a0 = h.d2 * k2 + h.d1 * k + h.d0;
  Biquad q;
  q.b0 = (h.n2 * k2 + h.n1 * k + h.n0) / a0;
  q.b1 = 2.0 * (h.n0 - h.n2 * k2) / a0;
  q.b2 = (h.n2 * k2 - h.n1 * k + h.n0) / a0;
  q.a1 = 2.0 * (h.d0 - h.d2 * k2) / a0;
  q.a2 = (h.d2 * k2 - h.d1 * k + h.d0) / a0;
  return q;
}

}  // namespace

double WkAnalogMagnitude(double frequency_hz) {
  const std::complex<double> s(0.0, Omega(frequency_hz));
  std::complex<double> h = 1.0;
  for (const AnalogSection& section : AnalogSections()) h *= Evaluate(section, s);
  return std::abs(h);
}

std::array<Biquad, kWkSections> WkBiquads(double rate_hz) {
  std::array<Biquad, kWkSections> out;
  const auto analog = AnalogSections();
  for (int i = 0; i < kWkSections; ++i) out[i] = Bilinear(analog[i], 2.0 * rate_hz);
  return out;
}

double WkDigitalMagnitude(double frequency_hz, double rate_hz) {
  const std::complex<double> z1 = std::polar(1.0, -Omega(frequency_hz) / rate_hz);  // z^-1
  std::complex<double> h = 1.0;
  for (const Biquad& q : WkBiquads(rate_hz))
    h *= (q.b0 + z1 * (q.b1 + z1 * q.b2)) / (1.0 + z1 * (q.a1 + z1 * q.a2));
  return std::abs(h);
}

WkFilter::WkFilter(double rate_hz) : sections_(WkBiquads(rate_hz)) {}

void WkFilter::Reset() { state_ = {}; }

}  // namespace afcis
