// The ISO 8608 road starts from rest (road/iso8608_road.h): zr = w z_iso with the
// raised cosine w = (1 - cos(pi t / T_f))/2 for t < T_f, 1 after. Checked: at rest
// over the first 20 ms (the road and a simulated car's trace), the un-faded sum
// unchanged from T_f on and w times it before, zr' and zr'' against central
// differences across the whole fade, fade_in = 0 the plain sum, and the stage-grid
// table reading the faded road.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "road/iso8608_road.h"
#include "road/tabulated_road.h"
#include "sim/simulator.h"
#include "study/study_error.h"
#include "study/study_file.h"

namespace afcis {
namespace {

// Class C at seed 3: z_iso(0) = -27.7 mm, the step a new user met at t = 0.
Iso8608Params IssueRoad(double fade_in) {
  Iso8608Params p;
  p.road_class = 'C';
  p.seed = 3;
  p.fade_in = fade_in;
  return p;
}

double Raised(double t, double tf) { return t >= tf ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * t / tf)); }

TEST(IsoRoadFadeIn, WithinATenthOfAMillimetreOfRestOverTheFirst20Ms) {
  const Iso8608Road plain(IssueRoad(0.0)), faded(IssueRoad(1.0));
  ASSERT_GT(std::abs(plain.Height(0.0)), 0.01);  // the un-faded road starts centimetres off
  EXPECT_EQ(faded.Height(0.0), 0.0);
  EXPECT_EQ(faded.Slope(0.0), 0.0);
  double worst = 0;
  for (int k = 0; k <= 2000; ++k) worst = std::max(worst, std::abs(faded.Height(k * 1e-5)));
  EXPECT_LE(worst, 1e-4);
}

TEST(IsoRoadFadeIn, TheSimulatedCarStartsAtRest) {
  SimulationConfig c;
  c.road.type = RoadType::kIso8608;
  c.road.iso8608 = IssueRoad(1.0);
  c.simulation.duration = 0.02;
  const TraceResult r = SimulateTrace(c);
  ASSERT_EQ(r.trace.size(), 21u);
  for (const TraceRow<double>& row : r.trace) {
    EXPECT_LE(std::abs(row.road_m), 1e-4) << row.time_s;
    EXPECT_LE(std::abs(row.tyre_defl_m), 1e-4) << row.time_s;
  }
}

TEST(IsoRoadFadeIn, IsTheRaisedCosineTimesTheSumAndTheSumFromTfOn) {
  for (double tf : {1.0, 0.37}) {
    const Iso8608Road plain(IssueRoad(0.0)), faded(IssueRoad(tf));
    for (double t : {1e-3, 0.1, 0.5 * tf, 0.9 * tf, tf - 1e-6}) {
      EXPECT_NEAR(faded.Height(t), Raised(t, tf) * plain.Height(t), 1e-15) << tf << " " << t;
      const double w = Raised(t, tf), dw = 0.5 * std::numbers::pi / tf * std::sin(std::numbers::pi * t / tf);
      EXPECT_NEAR(faded.Slope(t), w * plain.Slope(t) + dw * plain.Height(t), 1e-14) << tf << " " << t;
    }
    for (double t : {tf, tf + 1e-9, 2.5, 60.0}) {
      EXPECT_EQ(faded.Height(t), plain.Height(t)) << tf << " " << t;
      EXPECT_EQ(faded.Slope(t), plain.Slope(t)) << tf << " " << t;
      EXPECT_EQ(faded.Curvature(t), plain.Curvature(t)) << tf << " " << t;
    }
  }
}

TEST(IsoRoadFadeIn, SlopeAndCurvatureAreTheCentralDifferencesThroughTheFade) {
  const Iso8608Road road(IssueRoad(1.0));
  const double h = 1e-6;  // truncation (omega h)^2 / 6 < 3e-8 at the top of the band
  for (double t : {2e-6, 0.01, 0.25, 0.5, 0.77, 0.999, 1.0 + 2e-6, 1.3}) {
    const double dz = (road.Height(t + h) - road.Height(t - h)) / (2 * h);
    EXPECT_NEAR(road.Slope(t), dz, 1e-6 * std::abs(dz) + 1e-9) << t;
    const double ddz = (road.Slope(t + h) - road.Slope(t - h)) / (2 * h);
    EXPECT_NEAR(road.Curvature(t), ddz, 1e-6 * std::abs(ddz) + 1e-7) << t;
  }
}

TEST(IsoRoadFadeIn, ZeroFadeIsThePlainSumEverywhere) {
  const Iso8608Road road(IssueRoad(0.0));
  // The plain sum is a cosine series: even in t only through the phases, so not
  // zero before t = 0 (a faded road is).
  EXPECT_NE(road.Height(-0.5), 0.0);
  EXPECT_EQ(Iso8608Road(IssueRoad(1.0)).Height(-0.5), 0.0);
  double direct = 0;
  for (std::size_t i = 0; i < road.amplitudes().size(); ++i)
    direct += road.amplitudes()[i] * std::cos(road.phases()[i]);
  EXPECT_NEAR(road.Height(0.0), direct, 1e-15);
}

// A bound on |d^n zr / dt^n| of the faded road: by Leibniz, sum_k C(n, k)
// max|w^(k)| m_(n-k), m_j = sum_i a_i omega_i^j, max|w^(k)| = (pi / T_f)^k / 2 for k >= 1.
double FadedDerivativeBound(const Iso8608Road& road, int n, double tf) {
  auto m = [&](int j) {
    double sum = 0;
    for (std::size_t i = 0; i < road.amplitudes().size(); ++i) sum += road.amplitudes()[i] * std::pow(road.omegas()[i], j);
    return sum;
  };
  double bound = m(n), binomial = 1;
  for (int k = 1; k <= n; ++k) {
    binomial = binomial * (n - k + 1) / k;
    bound += binomial * 0.5 * std::pow(std::numbers::pi / tf, k) * m(n - k);
  }
  return bound;
}

TEST(IsoRoadFadeIn, TheStageGridTableReadsTheFadedRoad) {
  const Iso8608Params p = IssueRoad(1.0);
  const StageGrid grid{1000.0, 2, 2000};
  const Iso8608Road exact(p);
  const TabulatedRoad table(SharedRoadTable(p, grid));
  for (double t : {0.0, 0.0005, 0.01, 0.5, 1.0, 1.5}) {  // nodes: the exact values
    EXPECT_EQ(table.Height(t), exact.Height(t)) << t;
    EXPECT_EQ(table.Slope(t), exact.Slope(t)) << t;
  }
  // Between nodes inside the fade: within the Hermite remainder of the faded road.
  const double d = 1.0 / (2 * 2 * 1000.0);
  const double height_bound = FadedDerivativeBound(exact, 4, p.fade_in) * std::pow(d, 4) / 384;
  const double slope_bound = FadedDerivativeBound(exact, 5, p.fade_in) * std::pow(d, 4) / 384;
  for (double t : {0.0101, 0.4321, 0.90013}) {
    EXPECT_NE(table.Height(t), exact.Height(t)) << t;  // interpolated, not a node
    EXPECT_LE(std::abs(table.Height(t) - exact.Height(t)), height_bound) << t;
    EXPECT_LE(std::abs(table.Slope(t) - exact.Slope(t)), slope_bound) << t;
  }
  // zr'' jumps at T_f by w''(T_f-) z_iso(T_f) = -(pi^2 / 2 T_f^2) z_iso(T_f); on the
  // interval ending at T_f the slope's interpolant takes the right-hand zr'', an
  // error of at most (4/27) d |jump| (the weight s^2 (1 - s) d of y1') more.
  const double jump = 0.5 * std::numbers::pi * std::numbers::pi * std::abs(exact.Height(1.0));
  for (double s : {0.25, 2.0 / 3.0, 0.9}) {
    const double t = 1.0 - d + s * d;
    EXPECT_LE(std::abs(table.Slope(t) - exact.Slope(t)), 4.0 / 27.0 * d * jump + slope_bound) << t;
  }
}

std::string StudyErrorOf(const std::string& text) {
  try {
    ParseStudy(text, "fade.toml", ".");
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}

TEST(IsoRoadFadeIn, StudyKeyRoadFadeIn) {
  EXPECT_EQ(ParseStudy("[road]\ntype = \"iso8608\"\n", "fade.toml", ".").config.road.iso8608.fade_in, 1.0);
  EXPECT_EQ(ParseStudy("[road]\ntype = \"iso8608\"\nfade_in = 0\n", "fade.toml", ".").config.road.iso8608.fade_in,
            0.0);
  EXPECT_EQ(ParseStudy("[road]\ntype = \"iso8608\"\nfade_in = 2.5\n", "fade.toml", ".").config.road.iso8608.fade_in,
            2.5);
  const std::string negative = StudyErrorOf("[road]\ntype = \"iso8608\"\nfade_in = -1\n");
  EXPECT_NE(negative.find("fade.toml:3:11: road.fade_in = -1: must be >= 0 s"), std::string::npos) << negative;
  const std::string bump = StudyErrorOf("[road]\ntype = \"bump\"\nfade_in = 1\n");
  EXPECT_NE(bump.find("road.fade_in = 1: does not apply to road.type = \"bump\""), std::string::npos) << bump;
}

}  // namespace
}  // namespace afcis
