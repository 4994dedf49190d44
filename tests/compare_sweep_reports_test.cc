// Compare's passive baseline and constraint verdicts, and where a sweep is
// infeasible (report.md, summary.json, sweep.gp), through the real binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "base/json.h"
#include "cli_support.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using cli_test::Afcis;
using cli_test::Slurp;

class CompareSweepReports : public cli_test::ScratchDirTest {
 protected:
  CompareSweepReports() : ScratchDirTest("cmpsweep") {}

  json Run(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / (name + ".toml");
    std::ofstream(file) << text;
    const auto r = Afcis("run " + file.string() + " --quiet --results " + dir_.string() + " --out " +
                         (dir_ / name).string());
    EXPECT_EQ(r.status, 0) << r.output;
    return json::parse(Slurp(dir_ / name / "summary.json"));
  }
};

constexpr const char* kCompare =
    "[study]\nname = \"cmp\"\nkind = \"compare\"\n[simulation]\nduration = 3.0\n"
    "[[constraints]]\nmetric = \"max_susp_defl\"\nmax = 0.04\n"
    "[[constraints]]\nmetric = \"rms_body_acc\"\nmax = 10.0\n"
    "[[variants]]\nname = \"AFC\"\n\"shaper.type\" = \"none\"\n"
    "[[variants]]\nname = \"AFCIS-3\"\n\"shaper.type\" = \"zvd\"\n";

TEST_F(CompareSweepReports, BaselinePassiveSelectsTheAutomaticPassiveCar) {
  const json s = Run("auto", std::string(kCompare) + "[compare]\nbaseline = \"passive\"\n");
  EXPECT_EQ(s["baseline"], "passive");
  ASSERT_EQ(s["variants"].size(), 3u);
  EXPECT_EQ(s["variants"][0]["name"], "passive");
  EXPECT_EQ(s["variants"][0]["mode_psd_reduction_db"].get<double>(), 0.0);
  // A verdict per constraint per variant, matching the metric.
  for (const json& v : s["variants"]) {
    const double defl = v["metrics"]["max_susp_defl"];
    EXPECT_EQ(v["constraints"]["max_susp_defl <= 0.04"], defl <= 0.04 ? "holds" : "violated") << v["name"];
    EXPECT_EQ(v["constraints"]["rms_body_acc <= 10"], "holds") << v["name"];
  }
  // On the default bump the passive car (42.7 mm) exceeds 40 mm, PD-AFC (39.1 mm) does not.
  EXPECT_EQ(s["variants"][0]["constraints"]["max_susp_defl <= 0.04"], "violated");
  EXPECT_EQ(s["variants"][1]["constraints"]["max_susp_defl <= 0.04"], "holds");
  const std::string md = Slurp(dir_ / "auto/report.md");
  EXPECT_NE(md.find("| variant | `max_susp_defl <= 0.04` | `rms_body_acc <= 10` |"), std::string::npos) << md;
  EXPECT_NE(md.find(": violated"), std::string::npos) << md;
}

TEST_F(CompareSweepReports, AVariantNamedPassiveReplacesTheAutomaticOne) {
  // The user's passive car: a stiffer damper (no actuator either way).
  const json s = Run("user", std::string(kCompare) +
                                 "[[variants]]\nname = \"passive\"\n\"controller.type\" = \"passive\"\n"
                                 "\"vehicle.damping\" = 3000.0\n[compare]\nbaseline = \"passive\"\n");
  ASSERT_EQ(s["variants"].size(), 3u);  // AFC, AFCIS-3, passive: no duplicate row
  int passive_rows = 0;
  for (const json& v : s["variants"]) passive_rows += v["name"] == "passive";
  EXPECT_EQ(passive_rows, 1);
  EXPECT_EQ(s["variants"][2]["name"], "passive");
  EXPECT_EQ(s["variants"][2]["overrides"]["vehicle.damping"], 3000.0);
  EXPECT_EQ(s["variants"][2]["mode_psd_reduction_db"].get<double>(), 0.0);  // the baseline
  long folders = 0, passive_folders = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "user/variants")) {
    ++folders;
    passive_folders += e.path().filename().string().find("passive") != std::string::npos;
  }
  EXPECT_EQ(folders, 3);
  EXPECT_EQ(passive_folders, 1);
  // Different from the automatic passive car.
  const json a = Run("auto", std::string(kCompare) + "[compare]\nbaseline = \"passive\"\n");
  EXPECT_NE(a["variants"][0]["metrics"]["rms_body_acc"], s["variants"][2]["metrics"]["rms_body_acc"]);
}

// valve_time_constant below ~2e-4 s makes RK4 at 0.5 ms unstable: those points
// diverge, so they are the infeasible ones.
TEST_F(CompareSweepReports, SweepSaysWhereItIsInfeasible) {
  const json s = Run("sw",
                     "[study]\nname = \"sw\"\nkind = \"sweep\"\n[simulation]\nduration = 2.0\n"
                     "[sweep]\nmethod = \"grid\"\nmetrics = [\"rms_body_acc\"]\n"
                     "[[sweep.variables]]\npath = \"actuator.valve_time_constant\"\nlower = 5e-5\n"
                     "upper = 0.02\ncount = 7\nscale = \"log\"\n");
  const long feasible = s["feasible_points"], infeasible = s["infeasible_points"];
  EXPECT_EQ(feasible + infeasible, 7);
  ASSERT_GT(infeasible, 0);
  ASSERT_GT(feasible, 0);
  // The range agrees with points.csv.
  std::istringstream csv(Slurp(dir_ / "sw/points.csv"));
  std::string line;
  std::getline(csv, line);
  double lo = INFINITY, hi = -INFINITY;
  long bad = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> c;
    for (std::stringstream r(line); std::getline(r, line, ',');) c.push_back(line);
    if (c[3] == "0") {  // point, valve_time_constant, rms_body_acc, feasible, diverged
      ++bad;
      lo = std::min(lo, std::stod(c[1]));
      hi = std::max(hi, std::stod(c[1]));
    }
  }
  EXPECT_EQ(bad, infeasible);
  const json& range = s["infeasible_ranges"]["actuator.valve_time_constant"];
  EXPECT_DOUBLE_EQ(range["min"].get<double>(), lo);
  EXPECT_DOUBLE_EQ(range["max"].get<double>(), hi);
  EXPECT_NEAR(lo, 5e-5, 1e-12);
  EXPECT_LT(hi, 3e-4);
  EXPECT_EQ(range["unit"], "s");
  const std::string md = Slurp(dir_ / "sw/report.md");
  EXPECT_NE(md.find(std::to_string(feasible) + " of 7 points feasible"), std::string::npos) << md;
  EXPECT_NE(md.find("`actuator.valve_time_constant` |"), std::string::npos) << md;
  EXPECT_NE(md.find("Every point on the study's road (bump)."), std::string::npos) << md;
  // The plot: log axis over the sampled range, the unit, the infeasible points marked.
  const std::string gp = Slurp(dir_ / "sw/sweep.gp");
  EXPECT_NE(gp.find("set xrange [5.0000000000000002e-05:0.02]"), std::string::npos) << gp;
  EXPECT_NE(gp.find("\nset logscale x"), std::string::npos) << gp;  // not "unset logscale x"
  EXPECT_NE(gp.find("actuator.valve_time_constant (s)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("rms_body_acc (m/s^2)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("title 'infeasible'"), std::string::npos) << gp;
  EXPECT_TRUE(fs::exists(dir_ / "sw/sweep.png"));
}

TEST_F(CompareSweepReports, TwoVariableSweepPlotSpansBothRanges) {
  Run("sw2",
      "[study]\nname = \"sw2\"\nkind = \"sweep\"\n[simulation]\nduration = 1.0\n"
      "[sweep]\nmethod = \"grid\"\nmetrics = [\"max_susp_defl\"]\n"
      "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 40000.0\ncount = 2\nscale = \"log\"\n"
      "[[sweep.variables]]\npath = \"controller.kd\"\nlower = 500.0\nupper = 2000.0\ncount = 2\n");
  const std::string gp = Slurp(dir_ / "sw2/sweep.gp");
  EXPECT_NE(gp.find("set xrange [5000:40000]\nset logscale x"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set yrange [500:2000]\nunset logscale y"), std::string::npos) << gp;
  EXPECT_NE(gp.find("controller.kp (N/m)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("title 'infeasible'"), std::string::npos) << gp;
  EXPECT_TRUE(fs::exists(dir_ / "sw2/sweep.png"));
}

TEST_F(CompareSweepReports, ParallelAxesDrawALogVariableAsLog10AndInfeasibleLinesRed) {
  Run("sw3",
      "[study]\nname = \"sw3\"\nkind = \"sweep\"\n[simulation]\nduration = 1.0\n"
      "[sweep]\nmethod = \"lhs\"\nsamples = 8\nmetrics = [\"rms_body_acc\"]\n"
      "[[sweep.variables]]\npath = \"actuator.valve_time_constant\"\nlower = 5e-5\nupper = 0.02\nscale = \"log\"\n"
      "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 30000.0\n"
      "[[sweep.variables]]\npath = \"controller.kd\"\nlower = 500.0\nupper = 2000.0\n");
  const std::string gp = Slurp(dir_ / "sw3/sweep.gp");
  EXPECT_NE(gp.find("set paxis 1 range [-4.3010299956639813:-1.6989700043360187]"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set paxis 2 range [5000:30000]"), std::string::npos) << gp;
  EXPECT_NE(gp.find("using (log10(column(2))):(column(6) == 1 ? 0x204080 : 0xd00000)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("title 'log10 actuator.valve_time_constant (s)'"), std::string::npos) << gp;
  ASSERT_TRUE(fs::exists(dir_ / "sw3/sweep.png"));
  EXPECT_GT(fs::file_size(dir_ / "sw3/sweep.png"), 1000u);  // gnuplot drew it
}

}  // namespace
}  // namespace afcis
