// What a run's outputs tell the user, end to end through the real binary:
// per-scenario results of a tune run that `afcis simulate` reproduces, the
// warnings, the controller (gains and shaper) a user takes to a car, compare's
// passive baseline and constraint verdicts, and where a sweep is infeasible.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "base/json.h"
#include "cli_support.h"
#include "objectives/metrics.h"
#include "tuners/hydraulic_fit.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using cli_test::Afcis;
using cli_test::Slurp;

class RunReports : public cli_test::ScratchDirTest {
 protected:
  RunReports() : ScratchDirTest("reports") {}

  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }
  // `afcis run FILE --out DIR/OUT`; the summary.
  json Run(const fs::path& study, const std::string& out, const std::string& extra = "") {
    const auto r = Afcis("run " + study.string() + " --quiet --results " + dir_.string() + " --out " +
                         (dir_ / out).string() + " " + extra);
    EXPECT_EQ(r.status, 0) << r.output;
    return json::parse(Slurp(dir_ / out / "summary.json"));
  }
  json Simulate(const fs::path& study, const std::string& out, int expected_status = 0) {
    const auto r = Afcis("simulate " + study.string() + " --out " + (dir_ / out).string());
    EXPECT_EQ(r.status, expected_status) << r.output;
    return json::parse(Slurp(dir_ / out / "summary.json"));
  }
};

fs::path kSourceStudy(const std::string& relative) { return fs::path(AFCIS_SOURCE_DIR) / relative; }

bool HasWarning(const json& summary, const std::string& code, const std::string& text = "") {
  for (const json& w : summary["warnings"])
    if (w["code"] == code && w["message"].get<std::string>().find(text) != std::string::npos) return true;
  return false;
}

// Three scenarios on three road types: bump (the study's own road), step, sine.
constexpr const char* kThreeRoads =
    "[study]\nname = \"three_roads\"\nkind = \"tune\"\n"
    "[vehicle]\ntyre_contact = \"unilateral\"\n"
    "[shaper]\ntype = \"zvd\"\n"
    "[road]\ntype = \"bump\"\nheight = 0.05\n"
    "[simulation]\nduration = 3.0\n"
    "[objective]\nweights = { rms_body_acc = 1.0 }\naggregate = \"max\"\n"
    "[[objective.scenarios]]\nname = \"bump\"\n"
    "[[objective.scenarios]]\nname = \"step\"\n\"road.type\" = \"step\"\n\"road.height\" = 0.04\n"
    "[[objective.scenarios]]\nname = \"sine\"\n\"road.type\" = \"sine\"\n\"road.amplitude\" = 0.01\n"
    "\"road.frequency\" = 1.5\n"
    "[[constraints]]\nmetric = \"max_susp_defl\"\nmax = 0.08\n"
    "[tune]\nalgorithm = \"LN_COBYLA\"\nmax_evals = 12\nstarts = 1\n"
    "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\nscale = \"log\"\n"
    "[[tune.variables]]\npath = \"controller.kd\"\nlower = 1000.0\nupper = 4000.0\ninitial = 1000.0\n";

TEST_F(RunReports, TuneReportsEveryScenarioAndItsStudiesReproduceTheNumbers) {
  const json s = Run(Write("three.toml", kThreeRoads), "t");
  ASSERT_EQ(s["scenarios"].size(), 3u);
  std::map<std::string, json> tuned;
  for (const json& sc : s["scenarios"]) {
    const std::string name = sc["name"];
    EXPECT_EQ(sc["initial"].size(), kMetricTable.size()) << name;  // every metric
    EXPECT_EQ(sc["tuned"].size(), kMetricTable.size()) << name;
    tuned[name] = sc["tuned"];
    // Each scenario's studies simulate to exactly the reported numbers.
    for (const char* which : {"initial", "tuned"}) {
      const fs::path toml = dir_ / "t" / "scenarios" / name / (std::string(which) + ".toml");
      ASSERT_TRUE(fs::exists(toml)) << toml;
      EXPECT_EQ(Simulate(toml, "check_" + name + which)["metrics"], sc[which]) << name << " " << which;
    }
  }
  EXPECT_EQ(s["scenarios"][1]["road"], "step");
  EXPECT_EQ(s["scenarios"][2]["road"], "sine");
  EXPECT_EQ(s["scenarios"][1]["overrides"]["road.type"], "step");
  // The constraint is the worst over the scenarios, and it is named.
  const json& c = s["constraints"][0];
  std::string worst;
  double worst_value = -1;
  for (const auto& [name, m] : tuned)
    if (m["max_susp_defl"].get<double>() > worst_value) worst_value = m["max_susp_defl"], worst = name;
  EXPECT_EQ(c["worst_scenario"], worst);
  EXPECT_EQ(c["tuned_value"].get<double>(), worst_value);
  EXPECT_EQ(c["per_scenario"].size(), 3u);
  // Whatever names a single road says which.
  EXPECT_EQ(s["study_road"], "bump");
  const std::string md = Slurp(dir_ / "t/report.md");
  for (const char* text : {"### Scenario `bump`", "### Scenario `step` (road step", "### Scenario `sine` (road sine",
                           "worst (scenario)", "## On the study's own road"})
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  EXPECT_NE(md.find(" (" + worst + ")"), std::string::npos) << md;

  // history.csv: per-scenario columns of the objective and constraint metrics;
  // the aggregates say how they aggregate (mean.<metric> is the scenario mean).
  std::istringstream csv(Slurp(dir_ / "t/history.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return it - header.begin();
  };
  const auto mean = column("mean.rms_body_acc");
  const std::vector<long> per{column("bump.rms_body_acc"), column("step.rms_body_acc"),
                              column("sine.rms_body_acc")};
  column("step.max_susp_defl");
  EXPECT_EQ(header.back(), "divergence_time_s");
  long rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    for (std::stringstream r(line); std::getline(r, line, ',');) cells.push_back(line);
    double sum = 0;
    for (long k : per) sum += std::stod(cells[k]);
    EXPECT_NEAR(std::stod(cells[mean]), sum / 3, 1e-12 * sum);
    ++rows;
  }
  EXPECT_EQ(rows, s["evaluations"].get<long>());
  EXPECT_TRUE(s["history_columns"].contains("mean.<metric>"));
}

TEST_F(RunReports, TuneAtABoundWarnsAndNamesThePathAndTheBound) {
  // One evaluation: the best point is the initial one, kd on its lower bound.
  std::string text = kThreeRoads;
  text.replace(text.find("max_evals = 12"), 14, "max_evals = 1");
  const json s = Run(Write("bound.toml", text), "b");
  EXPECT_TRUE(HasWarning(s, "at_bound", "`controller.kd` = 1000 is at its lower bound 1000")) << s["warnings"];
  EXPECT_TRUE(HasWarning(s, "at_bound", "widen the range"));
  EXPECT_FALSE(HasWarning(s, "at_bound", "controller.kp")) << s["warnings"];
  const std::string md = Slurp(dir_ / "b/report.md");
  EXPECT_NE(md.find("## Warnings"), std::string::npos);
  EXPECT_NE(md.find("**at_bound**: `controller.kd`"), std::string::npos) << md;
}

TEST_F(RunReports, SimulateWarnsOfASettlingTimeAtTheDurationAndOfTyreLiftOff) {
  // A step at 0.1 s watched for 0.4 s: the body is still moving at the end.
  const json short_run = Simulate(
      Write("short.toml", "[study]\nname = \"short\"\n[road]\ntype = \"step\"\nheight = 0.03\nstart = 0.1\n"
                          "[simulation]\nduration = 0.4\n"),
      "short");
  EXPECT_DOUBLE_EQ(short_run["metrics"]["settling_time"].get<double>(), 0.4);
  EXPECT_TRUE(HasWarning(short_run, "never_settled", "equals the duration 0.4 s")) << short_run["warnings"];
  // A 12 cm bump in 0.1 s: the bilateral tyre pulls the wheel down (load ratio >= 1).
  const std::string bump =
      "[study]\nname = \"lift\"\n[controller]\ntype = \"passive\"\n"
      "[road]\ntype = \"bump\"\nheight = 0.12\nlength = 0.1\n[simulation]\nduration = 3.0\n";
  const json bilateral = Simulate(Write("lift.toml", bump), "lift");
  ASSERT_GE(bilateral["metrics"]["max_tyre_load_ratio"].get<double>(), 1.0);
  EXPECT_TRUE(HasWarning(bilateral, "tyre_lift_off", "set vehicle.tyre_contact = \"unilateral\""))
      << bilateral["warnings"];
  const json unilateral =
      Simulate(Write("lift_u.toml", bump + "[vehicle]\ntyre_contact = \"unilateral\"\n"), "lift_u");
  EXPECT_FALSE(HasWarning(unilateral, "tyre_lift_off")) << unilateral["warnings"];
}

TEST_F(RunReports, DivergedEvaluationsAreWarnings) {
  // valve_time_constant 1e-4 s makes RK4 at 0.5 ms unstable.
  const json s = Simulate(Write("div.toml", "[study]\nname = \"div\"\n[actuator]\nvalve_time_constant = 1e-4\n"),
                          "div", 1);
  ASSERT_TRUE(s["outcome"]["diverged"].get<bool>());
  EXPECT_TRUE(HasWarning(s, "diverged", "1 of 1 simulations diverged")) << s["warnings"];
}

TEST(FitIdentifiability, CorrelatedPairIsMarkedNotIdentifiableAsItsWarningSays) {
  HydraulicFitResult r;
  r.parameters = {{HydraulicParameter::kGamma}, {HydraulicParameter::kValveGain},
                  {HydraulicParameter::kValveTimeConstant}};
  r.correlation = Eigen::MatrixXd::Identity(3, 3);
  r.correlation(0, 1) = r.correlation(1, 0) = -0.995;
  r.correlation(0, 2) = r.correlation(2, 0) = 0.98;  // below the limit: identifiable
  MarkCorrelatedPairs(r);
  EXPECT_FALSE(r.parameters[0].identifiable);
  EXPECT_FALSE(r.parameters[1].identifiable);
  EXPECT_TRUE(r.parameters[2].identifiable);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("gamma and valve_gain are not separately identifiable"), std::string::npos)
      << r.warnings[0];
}

// Singhose's ZV and ZVD on an undamped mode: V(r) = |cos(pi r / 2)|^n with
// n = 1 (ZV) and 2 (ZVD), so the 5 % band is r in [1 - d, 1 + d] with
// 1 - d = (2 / pi) acos(0.05^(1/n)) (Singhose, Seering & Singer 1990).
TEST_F(RunReports, SimulateSummaryGivesTheShaperAndTheGains) {
  const json s = Simulate(Write("zvd.toml", "[study]\nname = \"zvd\"\n[controller]\nkp = 15000.0\nkd = 1200.0\n"
                                            "[shaper]\ntype = \"zvd\"\nfrequency = 1.5\ndamping = 0.0\n"),
                          "zvd");
  const json& c = s["controller"];
  EXPECT_EQ(c["gains"]["kp_n_per_m"].get<double>(), 15000.0);
  EXPECT_EQ(c["gains"]["kd_n_s_per_m"].get<double>(), 1200.0);
  EXPECT_EQ(c["gains"]["type"], "pd_afc");
  const json& imp = c["shaper"]["impulses"];
  ASSERT_EQ(imp.size(), 3u);
  const double td = 1 / 1.5;
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(imp[j]["time_s"].get<double>(), j * td / 2, 1e-12);
    EXPECT_NEAR(imp[j]["amplitude"].get<double>(), j == 1 ? 0.5 : 0.25, 1e-12);
  }
  const json& mode = c["shaper"]["modes"][0];
  EXPECT_LT(mode["residual_vibration"].get<double>(), 1e-12);
  const double low = 2 / std::numbers::pi * std::acos(std::sqrt(0.05));
  EXPECT_NEAR(mode["insensitivity_band"]["low_ratio"].get<double>(), low, 1e-6);
  EXPECT_NEAR(mode["insensitivity_band"]["high_ratio"].get<double>(), 2 - low, 1e-6);
  EXPECT_NEAR(mode["insensitivity_band"]["low_hz"].get<double>(), 1.5 * low, 1e-6);
  EXPECT_EQ(mode["insensitivity_band"]["tolerance"].get<double>(), 0.05);
}

TEST_F(RunReports, TuneWritesTheTunedControllerAndCompareEachVariants) {
  std::string text = kThreeRoads;
  text.replace(text.find("max_evals = 12"), 14, "max_evals = 4");
  const json s = Run(Write("ctl.toml", text), "ctl");
  const json file = json::parse(Slurp(dir_ / "ctl/tuned/controller.json"));
  EXPECT_EQ(file, s["controller"]["tuned"]);
  EXPECT_EQ(file["gains"]["kp_n_per_m"], s["best"]["parameters"]["controller.kp"]);
  EXPECT_EQ(file["gains"]["kd_n_s_per_m"], s["best"]["parameters"]["controller.kd"]);
  EXPECT_EQ(s["controller"]["initial"]["gains"]["kd_n_s_per_m"].get<double>(), 1000.0);
  EXPECT_EQ(file["shaper"]["impulses"].size(), 3u);  // zvd
  EXPECT_EQ(json::parse(Slurp(dir_ / "ctl/tuned/summary.json"))["controller"], file);

  const json cmp = Run(kSourceStudy("studies/paper_2008/compare.toml"), "cmp");
  for (const json& v : cmp["variants"]) ASSERT_TRUE(v["controller"]["shaper"].contains("impulses")) << v["name"];
  EXPECT_EQ(cmp["variants"].back()["controller"]["shaper"]["impulses"].size(), 4u);  // AFCIS-4: zvdd
}

}  // namespace
}  // namespace afcis
