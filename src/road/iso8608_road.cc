#include "road/iso8608_road.h"

#include <cmath>
#include <numbers>
#include <random>

namespace afcis {

double Iso8608ReferenceDensity(char road_class) {
  // Class A = 16e-6 m^3, each further class four times the previous.
  return 16e-6 * std::pow(4.0, road_class - 'A');
}

Iso8608Road::Iso8608Road(const Iso8608Params& p) {
  constexpr double kN0 = 0.1;  // cycle/m
  const double gd0 = Iso8608ReferenceDensity(p.road_class);
  const double dn = (p.band_high - p.band_low) / p.count;
  std::mt19937_64 gen(p.seed);
  for (int i = 0; i < p.count; ++i) {
    const double n = p.band_low + (i + 0.5) * dn;
    const double gd = gd0 * (kN0 / n) * (kN0 / n);
    amplitude_.push_back(std::sqrt(2.0 * gd * dn));
    omega_.push_back(2.0 * std::numbers::pi * n * p.speed);
    const double unit = static_cast<double>(gen() >> 11) * 0x1.0p-53;
    phase_.push_back(2.0 * std::numbers::pi * unit);
  }
}

double Iso8608Road::Height(double t) const {
  double z = 0.0;
  for (std::size_t i = 0; i < omega_.size(); ++i)
    z += amplitude_[i] * std::cos(omega_[i] * t + phase_[i]);
  return z;
}

double Iso8608Road::Slope(double t) const {
  double dz = 0.0;
  for (std::size_t i = 0; i < omega_.size(); ++i)
    dz -= amplitude_[i] * omega_[i] * std::sin(omega_[i] * t + phase_[i]);
  return dz;
}

}  // namespace afcis
