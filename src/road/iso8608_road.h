// Random road of ISO 8608 class A-H as a sum of sinusoids (MODEL.md section 4):
//   zr(x) = sum_i sqrt(2 Gd(n_i) dn) cos(2 pi n_i x + phi_i),  x = v t,
//   Gd(n) = Gd(n0) (n / n0)^-2,  n0 = 0.1 cycle/m,
// n_i the centres of `count` equal bands over [band_low, band_high], phases
// uniform on [0, 2 pi) from a seeded 64-bit Mersenne Twister (53-bit mantissa).
#pragma once

#include <cstdint>
#include <vector>

namespace afcis {

struct Iso8608Params {
  char road_class = 'C';    // 'A'..'H'
  double speed = 20.0;      // m/s, > 0
  double band_low = 0.011;  // cycle/m, > 0
  double band_high = 2.83;  // cycle/m, > band_low
  int count = 200;          // sinusoids, 1..100000
  std::uint64_t seed = 1;
};

// Gd(n0) for a class letter, m^3.
double Iso8608ReferenceDensity(char road_class);

class Iso8608Road {
 public:
  explicit Iso8608Road(const Iso8608Params& p);
  double Height(double t) const;
  double Slope(double t) const;

 private:
  std::vector<double> amplitude_;  // m
  std::vector<double> omega_;      // rad/s: 2 pi n_i v
  std::vector<double> phase_;      // rad
};

}  // namespace afcis
