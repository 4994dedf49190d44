#include "road/iso8608_road.h"

#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace afcis {
namespace {

constexpr int kChains = 4;  // independent Horner chains in Sum

}  // namespace

double Iso8608ReferenceDensity(char road_class) {
  // Class A = 16e-6 m^3, each further class four times the previous.
  return 16e-6 * std::pow(4.0, road_class - 'A');
}

double Iso8608BandIntegral(char road_class, double n_low, double n_high) {
  constexpr double kN0 = 0.1;  // cycle/m
  return Iso8608ReferenceDensity(road_class) * kN0 * kN0 * (1.0 / n_low - 1.0 / n_high);
}

Iso8608Road::Iso8608Road(const Iso8608Params& p) : fade_in_(p.fade_in) {
  const double dn = (p.band_high - p.band_low) / p.count;
  std::mt19937_64 gen(p.seed);
  for (int i = 0; i < p.count; ++i) {
    const double n = p.band_low + (i + 0.5) * dn;
    // Band i's edges; the last one is band_high itself, so the bands tile the range.
    const double n_low = p.band_low + i * dn;
    const double n_high = i + 1 == p.count ? p.band_high : p.band_low + (i + 1) * dn;
    amplitude_.push_back(std::sqrt(2.0 * Iso8608BandIntegral(p.road_class, n_low, n_high)));
    omega_.push_back(2.0 * std::numbers::pi * n * p.speed);
    const double unit = static_cast<double>(gen() >> 11) * 0x1.0p-53;
    phase_.push_back(2.0 * std::numbers::pi * unit);
  }
  omega0_ = 2.0 * std::numbers::pi * (p.band_low + 0.5 * dn) * p.speed;
  domega_ = 2.0 * std::numbers::pi * dn * p.speed;
  for (int i = 0; i < p.count; ++i) {
    c_re_.push_back(amplitude_[i] * std::cos(phase_[i]));
    c_im_.push_back(amplitude_[i] * std::sin(phase_[i]));
    d_re_.push_back(omega_[i] * c_re_[i]);
    d_im_.push_back(omega_[i] * c_im_[i]);
    e_re_.push_back(omega_[i] * d_re_[i]);
    e_im_.push_back(omega_[i] * d_im_[i]);
  }
  // Zero terms up to a multiple of the chain count: no partial block in Sum.
  while (c_re_.size() % kChains != 0)
    for (std::vector<double>* v : {&c_re_, &c_im_, &d_re_, &d_im_, &e_re_, &e_im_}) v->push_back(0.0);
}

void Iso8608Road::Sum(const std::vector<double>& coef_re, const std::vector<double>& coef_im, double t,
                      double& re, double& im) const {
  const double q_re = std::cos(domega_ * t), q_im = std::sin(domega_ * t);
  // q^2, q^3 and Q = q^4.
  const double q2_re = q_re * q_re - q_im * q_im, q2_im = 2.0 * q_re * q_im;
  const double q3_re = q2_re * q_re - q2_im * q_im, q3_im = q2_re * q_im + q2_im * q_re;
  const double Q_re = q2_re * q2_re - q2_im * q2_im, Q_im = 2.0 * q2_re * q2_im;
  // Chain r: sum_m coef_{4m + r} Q^m by Horner, from the highest m down.
  std::array<double, kChains> s_re{}, s_im{};
  for (int base = static_cast<int>(coef_re.size()) - kChains; base >= 0; base -= kChains) {
    for (int r = 0; r < kChains; ++r) {
      const double x = s_re[r], y = s_im[r];
      s_re[r] = x * Q_re - y * Q_im + coef_re[base + r];
      s_im[r] = x * Q_im + y * Q_re + coef_im[base + r];
    }
  }
  // P = s_0 + q s_1 + q^2 s_2 + q^3 s_3, then times e^{i omega_0 t}.
  const double p_re = s_re[0] + (q_re * s_re[1] - q_im * s_im[1]) + (q2_re * s_re[2] - q2_im * s_im[2]) +
                      (q3_re * s_re[3] - q3_im * s_im[3]);
  const double p_im = s_im[0] + (q_re * s_im[1] + q_im * s_re[1]) + (q2_re * s_im[2] + q2_im * s_re[2]) +
                      (q3_re * s_im[3] + q3_im * s_re[3]);
  const double e_re = std::cos(omega0_ * t), e_im = std::sin(omega0_ * t);
  re = e_re * p_re - e_im * p_im;
  im = e_re * p_im + e_im * p_re;
}

double Iso8608Road::SumHeight(double t) const {
  double re, im;
  Sum(c_re_, c_im_, t, re, im);
  return re;
}

double Iso8608Road::SumSlope(double t) const {
  double re, im;
  Sum(d_re_, d_im_, t, re, im);
  return -im;
}

double Iso8608Road::SumCurvature(double t) const {
  double re, im;
  Sum(e_re_, e_im_, t, re, im);
  return -re;
}

Iso8608Road::Fade Iso8608Road::FadeAt(double t) const {
  const double k = std::numbers::pi / fade_in_;
  return {0.5 * (1.0 - std::cos(k * t)), 0.5 * k * std::sin(k * t), 0.5 * k * k * std::cos(k * t)};
}

double Iso8608Road::Height(double t) const {
  if (!Fading(t)) return SumHeight(t);
  if (t <= 0.0) return 0.0;  // at rest before the road begins (+0, not -0 from w = 0)
  return FadeAt(t).w * SumHeight(t);
}

double Iso8608Road::Slope(double t) const {
  if (!Fading(t)) return SumSlope(t);
  if (t <= 0.0) return 0.0;
  const Fade f = FadeAt(t);
  return f.w * SumSlope(t) + f.dw * SumHeight(t);
}

double Iso8608Road::Curvature(double t) const {
  if (!Fading(t)) return SumCurvature(t);
  if (t <= 0.0) return 0.0;
  const Fade f = FadeAt(t);
  return f.w * SumCurvature(t) + 2.0 * f.dw * SumSlope(t) + f.ddw * SumHeight(t);
}

}  // namespace afcis
