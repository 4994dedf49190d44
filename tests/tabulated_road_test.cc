// The ISO road on the stage grid (road/tabulated_road.h) against the road summed
// at every call: the same doubles at every stage time (an unshaped run, scalar and
// batched, bit for bit), the Hermite remainder bound between the nodes, a shaped
// run within the documented few nanometres, one table shared by every caller,
// and a tuning candidate whose road is a variable running on its own road.
#include "road/tabulated_road.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "objectives/composite_objective.h"
#include "objectives/simulate_metrics.h"
#include "sim/batch_simulator.h"
#include "sim/simulator.h"

namespace afcis {
namespace {

std::string Text(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

SimulationConfig IsoStudy(ShaperType shaper) {
  SimulationConfig c;
  c.road.type = RoadType::kIso8608;  // class C, 200 lines, 20 m/s
  c.shaper.primary.type = shaper;
  c.shaper.primary.frequency = 1.3217;
  c.shaper.primary.damping = 0.2076;
  return c;
}

Trace<double> RunOn(const SimulationConfig& c, const Road& road) {
  Trace<double> trace;
  Simulate(c, road, DesignShaper(c.shaper), [&](const TraceRow<double>& row) { trace.push_back(row); });
  return trace;
}

bool SameBits(const Trace<double>& a, const Trace<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto x = Columns(a[k]), y = Columns(b[k]);
    for (int c = 0; c < kTraceColumns; ++c)
      if (std::bit_cast<std::uint64_t>(x[c]) != std::bit_cast<std::uint64_t>(y[c])) return false;
  }
  return true;
}

TEST(TabulatedRoad, StageTimesAreTheSteppersDoubles) {
  const StageGrid grid{1000.0, 3, 7};
  const std::vector<double> t = StageTimes(grid);
  ASSERT_EQ(t.size(), 1u + 2 * 7 * 3);
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
  for (long k = 0; k <= 7; ++k) EXPECT_EQ(t[2 * 3 * k], static_cast<double>(k) / 1000.0) << k;
}

// Without a shaper every road value a run reads is at a stage time (the
// reference at t_k itself): the table gives the exact sum's doubles, so the run
// is bit for bit the one on the summed road, in the scalar and the batched kernel.
TEST(TabulatedRoad, UnshapedRunIsBitForBitTheSummedRoads) {
  const SimulationConfig c = IsoStudy(ShaperType::kNone);
  const Road direct = MakeRoad(c.road);
  const Road table = MakeSimulationRoad(c);
  ASSERT_TRUE(std::holds_alternative<TabulatedRoad>(table));
  const Trace<double> a = RunOn(c, direct), b = RunOn(c, table);
  EXPECT_GT(std::abs(a[2500].road_m), 1e-4);  // a road, not zeros
  EXPECT_TRUE(SameBits(a, b));

  std::vector<SimulationConfig> lanes(4, c);
  for (int l = 0; l < 4; ++l) lanes[l].controller.kp = 15000.0 + 2000.0 * l;
  const std::vector<ImpulseSequence> shapers(4, DesignShaper(c.shaper));
  std::vector<Trace<double>> batch(4);
  SimulateBatch<kBatchLanes4>(lanes, table, shapers,
                              [&](int l, const TraceRow<double>& row) { batch[l].push_back(row); });
  for (int l = 0; l < 4; ++l) EXPECT_TRUE(SameBits(batch[l], RunOn(lanes[l], direct))) << l;
}

// Between nodes: cubic Hermite interpolation's remainder (e.g. Burden & Faires,
// Numerical Analysis, Theorem 3.9), |f - H| <= max|f''''| d^4 / 384 on an interval
// of width d, with max|zr''''| <= sum_i a_i omega_i^4 for the sum of sinusoids
// (and sum_i a_i omega_i^5 for the slope's interpolant from zr', zr'').
TEST(TabulatedRoad, BetweenNodesWithinTheHermiteRemainder) {
  for (char road_class : {'C', 'H'}) {
    SimulationConfig c = IsoStudy(ShaperType::kNone);
    c.road.iso8608.road_class = road_class;
    const Iso8608Road exact(c.road.iso8608);
    const TabulatedRoad table(SharedRoadTable(c.road.iso8608, StageGridOf(c)));
    double m4 = 0, m5 = 0;
    for (std::size_t i = 0; i < exact.amplitudes().size(); ++i) {
      m4 += exact.amplitudes()[i] * std::pow(exact.omegas()[i], 4);
      m5 += exact.amplitudes()[i] * std::pow(exact.omegas()[i], 5);
    }
    const double d = 1.0 / (2 * 2 * 1000.0);
    std::mt19937_64 gen(5);
    std::uniform_real_distribution<double> uniform(0.0, 5.0);
    double worst_h = 0, worst_s = 0;
    for (int n = 0; n < 20000; ++n) {
      const double t = uniform(gen);
      worst_h = std::max(worst_h, std::abs(table.Height(t) - exact.Height(t)));
      // zr'' jumps at the end of the fade-in: the interval ending there has its
      // own bound (tests/road_fade_in_test.cc).
      const double fade = c.road.iso8608.fade_in;
      if (!(t >= fade - d && t < fade)) worst_s = std::max(worst_s, std::abs(table.Slope(t) - exact.Slope(t)));
      double h, sl;  // the shaped reference's call: the same doubles as the two alone
      table.HeightAndSlope(t, h, sl);
      EXPECT_EQ(h, table.Height(t));
      EXPECT_EQ(sl, table.Slope(t));
    }
    EXPECT_LE(worst_h, m4 * std::pow(d, 4) / 384) << road_class;
    EXPECT_LE(worst_s, m5 * std::pow(d, 4) / 384) << road_class;
    EXPECT_GT(worst_h, 0.0);  // the samples are between nodes: interpolated, not looked up
    // Outside the grid: the exact sum.
    EXPECT_EQ(table.Height(7.25), exact.Height(7.25));
    EXPECT_EQ(table.Slope(-0.5), exact.Slope(-0.5));
  }
}

// AFCIS-4: three of the four impulses read the road between nodes. The
// difference from the summed road, measured: reference <= 2e-10 m, body and
// wheel displacement <= 1e-10 m, body acceleration <= 1e-7 m/s^2 (class C).
TEST(TabulatedRoad, ShapedRunWithinNanometresOfTheSummedRoads) {
  const SimulationConfig c = IsoStudy(ShaperType::kZvdd);
  const Trace<double> a = RunOn(c, MakeRoad(c.road)), b = RunOn(c, MakeSimulationRoad(c));
  ASSERT_EQ(a.size(), b.size());
  double ref = 0, disp = 0, acc = 0, peak = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ref = std::max(ref, std::abs(a[k].reference_m - b[k].reference_m));
    disp = std::max({disp, std::abs(a[k].body_disp_m - b[k].body_disp_m),
                     std::abs(a[k].wheel_disp_m - b[k].wheel_disp_m)});
    acc = std::max(acc, std::abs(a[k].body_acc_mps2 - b[k].body_acc_mps2));
    peak = std::max(peak, std::abs(a[k].body_disp_m));
  }
  RecordProperty("reference_m", Text(ref));
  RecordProperty("displacement_m", Text(disp));
  RecordProperty("body_acc_mps2", Text(acc));
  EXPECT_GT(ref, 0.0);
  EXPECT_LT(ref, 2e-10);
  EXPECT_LT(disp, 1e-10);
  EXPECT_LT(acc, 1e-7);
  EXPECT_GT(peak, 1e-3);
}

TEST(TabulatedRoad, OneTablePerRoadAndGridSharedByEveryThread) {
  SimulationConfig c = IsoStudy(ShaperType::kNone);
  c.road.iso8608.seed = 991;  // not in the cache from another test
  std::vector<const RoadTable*> seen(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] { seen[i] = &std::get<TabulatedRoad>(MakeSimulationRoad(c)).table(); });
  for (std::thread& t : threads) t.join();
  for (int i = 1; i < 4; ++i) EXPECT_EQ(seen[i], seen[0]);
  SimulationConfig other_seed = c, other_grid = c, cvode = c;
  other_seed.road.iso8608.seed = 992;
  other_grid.simulation.substeps = 4;
  cvode.simulation.integrator = Integrator::kCvode;
  EXPECT_NE(&std::get<TabulatedRoad>(MakeSimulationRoad(other_seed)).table(), seen[0]);
  EXPECT_NE(&std::get<TabulatedRoad>(MakeSimulationRoad(other_grid)).table(), seen[0]);
  EXPECT_TRUE(std::holds_alternative<Iso8608Road>(MakeSimulationRoad(cvode)));
  SimulationConfig bump;
  EXPECT_TRUE(std::holds_alternative<BumpRoad>(MakeSimulationRoad(bump)));
}

// A candidate that changes a road key (here the bump height, or the ISO seed)
// runs on its own road, not on the scenario's shared one.
TEST(TabulatedRoad, CandidateWithAnotherRoadRunsOnItsOwnRoad) {
  ObjectiveSpec spec;
  spec.terms.push_back({*FindMetric("rms_body_acc"), 1.0});
  for (bool iso : {false, true}) {
    SimulationConfig scenario = iso ? IsoStudy(ShaperType::kZv) : SimulationConfig{};
    const CompositeObjective objective(spec, {{"s", scenario}}, PsdOptions{});
    SimulationConfig candidate = scenario;
    if (iso) candidate.road.iso8608.seed = 77;
    else candidate.road.bump.height = 0.08;
    const Evaluation e = objective.Evaluate({candidate});
    const MetricRun own = SimulateMetrics(candidate, PsdOptions{});
    const MetricRun shared = SimulateMetrics(scenario, PsdOptions{});
    EXPECT_EQ(e.scenarios[0].metrics.rms_body_acc, own.metrics.rms_body_acc) << iso;
    EXPECT_NE(e.scenarios[0].metrics.rms_body_acc, shared.metrics.rms_body_acc) << iso;
  }
}

}  // namespace
}  // namespace afcis
