// Roads: the ISO 8608 road's fast evaluation against its defining sum, its
// slope against a central difference, and its variance against the spectrum.
#include "road/iso8608_road.h"

#include <gtest/gtest.h>

#include <cmath>

namespace afcis {
namespace {

double DirectHeight(const Iso8608Road& road, double t) {
  double z = 0;
  for (std::size_t i = 0; i < road.amplitudes().size(); ++i)
    z += road.amplitudes()[i] * std::cos(road.omegas()[i] * t + road.phases()[i]);
  return z;
}

double DirectSlope(const Iso8608Road& road, double t) {
  double dz = 0;
  for (std::size_t i = 0; i < road.amplitudes().size(); ++i)
    dz -= road.amplitudes()[i] * road.omegas()[i] * std::sin(road.omegas()[i] * t + road.phases()[i]);
  return dz;
}

TEST(Iso8608Road, EqualsTheSumOfItsSinusoids) {
  for (int count : {1, 3, 200, 1001}) {
    Iso8608Params p;
    p.road_class = 'D';
    p.speed = 27.0;
    p.count = count;
    p.seed = 11;
    const Iso8608Road road(p);
    double amplitude_sum = 0, slope_scale = 0;
    for (std::size_t i = 0; i < road.amplitudes().size(); ++i) {
      amplitude_sum += road.amplitudes()[i];
      slope_scale += road.amplitudes()[i] * road.omegas()[i];
    }
    for (double t : {0.0, 1e-3, 0.4999, 2.5, 7.77, 60.0}) {
      EXPECT_NEAR(road.Height(t), DirectHeight(road, t), 1e-12 * amplitude_sum) << count << " " << t;
      EXPECT_NEAR(road.Slope(t), DirectSlope(road, t), 1e-12 * slope_scale) << count << " " << t;
    }
  }
}

TEST(Iso8608Road, SlopeIsTheDerivativeOfTheHeight) {
  const Iso8608Road road(Iso8608Params{});
  const double h = 1e-6;  // truncation (omega h)^2 / 6 < 3e-8 at the top of the band
  for (double t : {0.3, 1.7, 4.2}) {
    const double fd = (road.Height(t + h) - road.Height(t - h)) / (2 * h);
    EXPECT_NEAR(road.Slope(t), fd, 1e-6 * std::abs(fd) + 1e-9) << t;
  }
}

// Mean square of zr over a long run = sum_i a_i^2 / 2 = sum_i Gd(n_i) dn (the
// sinusoids are at distinct frequencies, 0.28 Hz apart): class C, 20 m/s,
// 2000 s sampled at 100 Hz. And that sum is the integral of Gd over the band to
// within the midpoint rule's error on (n0/n)^2, a few per cent here.
TEST(Iso8608Road, MeanSquareMatchesTheSpectrum) {
  Iso8608Params p;  // class C, 0.011-2.83 cycle/m, 200 bands
  const Iso8608Road road(p);
  double sum2 = 0;
  const long n = 200000;
  for (long k = 0; k < n; ++k) {
    const double z = road.Height(k * 0.01);
    sum2 += z * z;
  }
  double spectrum = 0;
  for (double a : road.amplitudes()) spectrum += a * a / 2;
  EXPECT_NEAR(sum2 / n, spectrum, 0.01 * spectrum);
  const double gd0 = Iso8608ReferenceDensity('C'), n0 = 0.1;
  const double integral = gd0 * n0 * n0 * (1 / p.band_low - 1 / p.band_high);
  EXPECT_LT(spectrum, integral);  // the midpoint rule under-estimates a convex integrand
  EXPECT_GT(spectrum, 0.85 * integral);
}

}  // namespace
}  // namespace afcis
