// Warnings where a result would mislead a decision (results/run_warnings.h,
// results/pareto_report.h), each on a crafted case and silent on its opposite:
// a tuned unilateral tyre leaving the road more often than its initial design,
// Pareto front points at a variable's bound, a hypervolume of 0 or tiny against
// its reference, a knee dominated by the passive car (other such front points
// marked), and the knee chosen among the points that beat the passive car.
#include <gtest/gtest.h>

#include "base/json.h"
#include <string>
#include <vector>

#include "results/pareto_report.h"
#include "results/run_warnings.h"
#include "tuners/pareto_front.h"

namespace afcis {
namespace {

using json = nlohmann::json;

std::vector<std::string> Codes(const std::vector<RunWarning>& w) {
  std::vector<std::string> codes;
  for (const RunWarning& r : w) codes.push_back(r.code);
  return codes;
}

bool Has(const json& warnings, const std::string& code, const std::string& text = "") {
  for (const json& w : warnings)
    if (w["code"] == code && w["message"].get<std::string>().find(text) != std::string::npos) return true;
  return false;
}

TEST(TyreLiftOffWarning, TunedUnilateralTyreLeavingTheRoadMoreThanItsInitialDesign) {
  SimulationConfig c;
  c.vehicle.tyre_contact = TyreContact::kUnilateral;
  Metrics initial, tuned;
  initial.contact_loss_time = 0.01;
  initial.max_tyre_load_ratio = 1.2;
  tuned.contact_loss_time = 0.037;
  tuned.max_tyre_load_ratio = 1.82;
  const std::vector<RunWarning> w = MetricWarnings("tuned, scenario `iso`", tuned, c, &initial);
  ASSERT_EQ(Codes(w), std::vector<std::string>{"tyre_lift_off"});
  EXPECT_NE(w[0].message.find("3.7 times as often as the initial design"), std::string::npos) << w[0].message;
  EXPECT_NE(w[0].message.find("peak tyre load ratio 1.82 against 1.2"), std::string::npos) << w[0].message;
  initial.contact_loss_time = 0;
  EXPECT_NE(MetricWarnings("t", tuned, c, &initial)[0].message.find("where it never did"), std::string::npos);
  // As often as the initial design, less often, or no initial design: silent.
  for (double before : {0.037, 0.05}) {
    initial.contact_loss_time = before;
    EXPECT_TRUE(MetricWarnings("t", tuned, c, &initial).empty()) << before;
  }
  EXPECT_TRUE(MetricWarnings("t", tuned, c).empty());
}

TEST(ParetoKnee, ChosenAmongThePointsThatBeatThePassiveCar) {
  // Normalised objectives, the passive car at (1, 1). The whole front's knee is
  // (0.2, 1.1), worse than the passive car in the second objective; of the
  // three points that beat it in both, the knee is (0.8, 0.72).
  const std::vector<std::vector<double>> front{{0.1, 2.0}, {0.2, 1.1}, {0.7, 0.8}, {0.8, 0.72}, {0.9, 0.7}, {2.0, 0.1}};
  ASSERT_EQ(Knee(front), 1u);
  EXPECT_EQ(KneeBeating(front, {1.0, 1.0}), 3u);
  // None beats the baseline: the whole front's knee.
  EXPECT_EQ(KneeBeating(front, {0.05, 0.05}), Knee(front));
}

struct ParetoCase {
  Study study;
  ParetoSpec spec;
  std::vector<ParetoRecord> records;
  ParetoReportInputs Inputs(const std::vector<double>& reference, const std::vector<double>& passive) const {
    ParetoReportInputs in{study, spec, records, {}, std::nullopt, reference, passive, 0.0, 1, 0.0, false, {}};
    std::vector<std::vector<double>> points;
    for (std::size_t r = 0; r < records.size(); ++r) {
      in.front.push_back(r);
      points.push_back(records[r].evaluation.value.objectives);
    }
    in.knee = KneeBeating(points, passive);
    in.hypervolume = Hypervolume(points, reference);
    return in;
  }
};

ParetoCase Front(const std::vector<std::vector<double>>& objectives, const std::vector<std::vector<double>>& x) {
  ParetoCase c;
  c.spec.objectives = {*FindMetric("rms_body_acc"), *FindMetric("max_susp_defl")};
  c.spec.tune.variables = {{"controller.kp", 1000.0, 10000.0, 5000.0, false}, {"controller.kd", 100.0, 4000.0, 1000.0, true}};
  for (std::size_t i = 0; i < objectives.size(); ++i) {
    MooEvaluation e;
    e.x = x[i];
    e.value.objectives = objectives[i];
    e.value.extras.assign(kMetricTable.size() + 1, 0.0);
    c.records.push_back({0, static_cast<long>(i), e});
  }
  return c;
}

TEST(ParetoWarnings, FrontPointsAtAVariablesBound) {
  const ParetoCase c = Front({{0.5, 0.9}, {0.7, 0.7}, {0.9, 0.5}}, {{10000.0, 500.0}, {9995.0, 1000.0}, {4000.0, 3999.0}});
  const json s = ParetoSummaryJson(c.Inputs({1, 1}, {1, 1}));
  EXPECT_TRUE(Has(s["warnings"], "at_bound", "`controller.kp`: 2 of 3 front points at its upper bound 10000"))
      << s["warnings"];
  // 3999 of [100, 4000] on a log scale: 0.007 % of the range from the bound.
  EXPECT_TRUE(Has(s["warnings"], "at_bound", "`controller.kd`: 1 of 3 front points at its upper bound 4000"))
      << s["warnings"];
  const ParetoCase inside = Front({{0.5, 0.9}, {0.9, 0.5}}, {{9000.0, 500.0}, {2000.0, 3000.0}});
  EXPECT_FALSE(Has(ParetoSummaryJson(inside.Inputs({1, 1}, {1, 1}))["warnings"], "at_bound"));
}

TEST(ParetoWarnings, HypervolumeOfZeroOrTinyAgainstItsReference) {
  const std::vector<std::vector<double>> x(3, {5000.0, 1000.0});
  // No point below the passive reference (1, 1) in both objectives.
  const ParetoCase none = Front({{0.5, 1.2}, {1.0, 1.0}, {1.3, 0.4}}, x);
  EXPECT_TRUE(Has(ParetoSummaryJson(none.Inputs({1, 1}, {1, 1}))["warnings"], "hypervolume_reference",
                  "the hypervolume is 0"));
  // One point barely below it: hypervolume 1e-6 in the box of 0.5 x 0.5 between
  // the front's best values (0.5, 0.5) and the reference.
  const ParetoCase tiny = Front({{0.5, 1.2}, {0.999, 0.999}, {1.3, 0.5}}, x);
  const ParetoReportInputs in = tiny.Inputs({1, 1}, {1, 1});
  ASSERT_NEAR(in.hypervolume, 1e-6, 1e-12);
  EXPECT_TRUE(Has(ParetoSummaryJson(in)["warnings"], "hypervolume_reference", "0.0004 % of the box"));
  const ParetoCase healthy = Front({{0.3, 0.9}, {0.6, 0.6}, {0.9, 0.3}}, x);
  EXPECT_FALSE(Has(ParetoSummaryJson(healthy.Inputs({1, 1}, {1, 1}))["warnings"], "hypervolume_reference"));
}

TEST(ParetoWarnings, FrontPointsAndAKneeDominatedByThePassiveCar) {
  const std::vector<std::vector<double>> x(3, {5000.0, 1000.0});
  // Every point worse than the passive car in both objectives, the knee too.
  const ParetoCase worse = Front({{1.1, 1.3}, {1.2, 1.2}, {1.3, 1.1}}, x);
  const json s = ParetoSummaryJson(worse.Inputs({2, 2}, {1, 1}));
  EXPECT_TRUE(Has(s["warnings"], "dominated_by_passive", "the knee is dominated by the passive car (1, 1)"))
      << s["warnings"];
  EXPECT_TRUE(Has(s["warnings"], "dominated_by_passive", "3 of 3 are worse than it in all"));
  EXPECT_EQ(s["front_dominated_by_passive"], 3);
  EXPECT_TRUE(s["knee"]["dominated_by_passive"].get<bool>());
  EXPECT_FALSE(s["knee"]["beats_passive"].get<bool>());
  // One dominated point in the front's concave part, marked; the knee (0.3, 1.12)
  // is not dominated: no warning.
  const ParetoCase mixed =
      Front({{0.2, 1.5}, {0.3, 1.12}, {1.1, 1.1}, {1.5, 0.2}}, std::vector<std::vector<double>>(4, {5000.0, 1000.0}));
  const json m = ParetoSummaryJson(mixed.Inputs({2, 2}, {1, 1}));
  EXPECT_FALSE(Has(m["warnings"], "dominated_by_passive")) << m["warnings"];
  EXPECT_EQ(m["front_dominated_by_passive"], 1);
  EXPECT_EQ(m["knee"]["point"], 1);
  EXPECT_FALSE(m["knee"]["dominated_by_passive"].get<bool>());
  EXPECT_FALSE(m["knee"]["beats_passive"].get<bool>());
  EXPECT_TRUE(m["front_table"][2]["dominated_by_passive"].get<bool>());
  EXPECT_FALSE(m["front_table"][1]["dominated_by_passive"].get<bool>());
  // The knee beats the passive car: said so.
  const ParetoCase good = Front({{0.3, 0.9}, {0.6, 0.6}, {0.9, 0.3}}, x);
  EXPECT_TRUE(ParetoSummaryJson(good.Inputs({2, 2}, {1, 1}))["knee"]["beats_passive"].get<bool>());
  // A trade-off front (no point worse in both): silent, nothing marked.
  const ParetoCase trade = Front({{0.5, 1.2}, {0.8, 0.8}, {1.2, 0.5}}, x);
  const json t = ParetoSummaryJson(trade.Inputs({2, 2}, {1, 1}));
  EXPECT_FALSE(Has(t["warnings"], "dominated_by_passive"));
  EXPECT_EQ(t["front_dominated_by_passive"], 0);
}

}  // namespace
}  // namespace afcis
