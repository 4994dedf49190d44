// Roads: the ISO 8608 road's fast evaluation against its defining sum, its
// slope against a central difference, its class densities against the ISO 8608
// table, and its variance (total and per octave) against the integral of Gd.
// These are properties of the stationary sum: fade_in = 0 where the first
// second matters (the fade-in from rest: tests/road_fade_in_test.cc).
#include "road/iso8608_road.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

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
    p.fade_in = 0;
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

// ISO 8608 (1995 and 2016 editions), the table of road classes by degree of
// unevenness Gd(n0) at n0 = 0.1 cycle/m, its geometric-mean column, 1e-6 m^3:
// A 16, B 64, C 256, D 1024, E 4096, F 16384, G 65536, H 262144.
constexpr double kIsoTableGd0[8] = {16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6, 16384e-6, 65536e-6, 262144e-6};

std::string Text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Integral of Gd(n) = Gd0 (n0/n)^2 over [a, b] (analytic), m^2.
double GdIntegral(double gd0, double a, double b) { return gd0 * 0.1 * 0.1 * (1 / a - 1 / b); }

TEST(Iso8608Road, ReferenceDensityIsTheIso8608TableGeometricMean) {
  for (int c = 0; c < 8; ++c)
    EXPECT_NEAR(Iso8608ReferenceDensity(static_cast<char>('A' + c)), kIsoTableGd0[c], 1e-12 * kIsoTableGd0[c])
        << static_cast<char>('A' + c);
}

// A record whose length L = 200 m is a whole number of periods of every line:
// bands of 0.01 cycle/m from 0.01 to 2.56, centres n_i = 0.015 + 0.01 i, so n_i L
// = 3 + 2 i. The one-sided DFT of 20000 samples (100 per metre, far above the
// top line) then holds each line's variance a_i^2/2 in its own bin, and the
// variance between two band edges is the sum over the bins between them. Every
// octave from 0.01 cycle/m (0.01-0.02, ..., 1.28-2.56) is a union of bands, so
// its variance must equal the analytic integral of Gd over it (ISO 8608's
// power law), and the total the integral over the whole band.
TEST(Iso8608Road, EveryOctavesVarianceIsTheIntegralOfGdOverItForEveryClass) {
  constexpr double kLength = 200.0, kSpeed = 20.0;  // m, m/s
  constexpr int kSamples = 20000;
  std::vector<double> twiddle_cos(kSamples), twiddle_sin(kSamples);
  for (int j = 0; j < kSamples; ++j) {
    twiddle_cos[j] = std::cos(2 * std::numbers::pi * j / kSamples);
    twiddle_sin[j] = std::sin(2 * std::numbers::pi * j / kSamples);
  }
  for (int c = 0; c < 8; ++c) {
    Iso8608Params p;
    p.road_class = static_cast<char>('A' + c);
    p.speed = kSpeed;
    p.band_low = 0.01;
    p.band_high = 2.56;
    p.count = 255;
    p.seed = 3 + c;
    p.fade_in = 0;
    const Iso8608Road road(p);
    std::vector<double> z(kSamples);
    for (int k = 0; k < kSamples; ++k) z[k] = road.Height(k * (kLength / kSamples) / kSpeed);
    // Bin m (m / L cycle/m) of the one-sided periodogram (the DFT's twiddles from one table).
    auto bin_variance = [&](int m) {
      double re = 0, im = 0;
      for (long k = 0; k < kSamples; ++k) {
        const long j = (m * k) % kSamples;
        re += z[k] * twiddle_cos[j];
        im -= z[k] * twiddle_sin[j];
      }
      return 2 * (re * re + im * im) / (static_cast<double>(kSamples) * kSamples);
    };
    double total = 0, mean_square = 0;
    for (double v : z) mean_square += v * v / kSamples;
    for (double lo = 0.01; lo < 2.5; lo *= 2) {
      double octave = 0;
      for (int m = static_cast<int>(std::lround(lo * kLength)); m < std::lround(2 * lo * kLength); ++m)
        octave += bin_variance(m);
      const double expected = GdIntegral(kIsoTableGd0[c], lo, 2 * lo);
      EXPECT_NEAR(octave, expected, 1e-9 * expected) << p.road_class << " octave from " << lo;
      total += octave;
    }
    const double expected_total = GdIntegral(kIsoTableGd0[c], p.band_low, p.band_high);
    EXPECT_NEAR(total, expected_total, 1e-9 * expected_total) << p.road_class;
    EXPECT_NEAR(mean_square, expected_total, 1e-9 * expected_total) << p.road_class;
  }
}

// The default road (0.011-2.83 cycle/m, 200 bands) over a record that is not a
// whole number of periods: 1000 s at 20 m/s sampled at 200 Hz (above twice the
// top line's 56.6 Hz). The sample variance is the integral of Gd over the band
// within the record's estimation error (cross terms of lines 0.28 Hz apart,
// ~1/(2 pi 0.28 Hz 1000 s) each), for every class; the midpoint amplitudes
// sqrt(2 Gd(n_i) dn) fail this (0.90).
TEST(Iso8608Road, LongRecordVarianceIsTheIntegralOfGdForEveryClass) {
  constexpr long kSamples = 200000;
  for (int c = 0; c < 8; ++c) {
    Iso8608Params p;
    p.road_class = static_cast<char>('A' + c);
    p.seed = 17 + c;
    const Iso8608Road road(p);
    double sum2 = 0;
    for (long k = 0; k < kSamples; ++k) {
      const double z = road.Height(k * 5e-3);
      sum2 += z * z;
    }
    const double expected = GdIntegral(kIsoTableGd0[c], p.band_low, p.band_high);
    EXPECT_NEAR(sum2 / kSamples, expected, 0.01 * expected) << p.road_class;
    RecordProperty(std::string("variance_ratio_") + p.road_class, Text(sum2 / kSamples / expected));
  }
}

}  // namespace
}  // namespace afcis
