// Runs that must not read as a normal result (the third hostile review): an
// unstable closed loop in a frequency study (its linear gains describe no
// steady state), a Pareto run where every evaluation diverged (an empty front),
// and a sine dwell interrupted between frequencies (it stops there and keeps
// nothing, instead of running every frequency first).
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "base/json.h"
#include "cli_support.h"
#include "results/catalog.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using cli_test::Afcis;
using json = nlohmann::json;

class RunVerdicts : public cli_test::ScratchDirTest {
 protected:
  RunVerdicts() : ScratchDirTest("verdicts") {}
  cli_test::CliRun Run(const std::string& name, const std::string& study) {
    std::ofstream(dir_ / (name + ".toml")) << study;
    return Afcis("run " + (dir_ / (name + ".toml")).string() + " --quiet --out " + (dir_ / name).string() +
                 " --results " + (dir_ / "r").string());
  }
  json Summary(const std::string& name) { return json::parse(cli_test::Slurp(dir_ / name / "summary.json")); }
};

bool HasWarning(const json& summary, const std::string& code) {
  for (const json& w : summary.value("warnings", json::array()))
    if (w.value("code", "") == code) return true;
  return false;
}

TEST_F(RunVerdicts, AnUnstableLoopIsWarnedAboutAndItsGainsReadUnstable) {
  // kd = 1e8 N s/m with the full force gain: a mode of the sampled loop outside the unit circle.
  const cli_test::CliRun r =
      Run("unstable", "[study]\nname = \"unstable\"\nkind = \"frequency\"\n[frequency]\nmethod = \"linear\"\n"
                      "count = 10\n[[variants]]\nname = \"AFC\"\n\"controller.type\" = \"pd_afc\"\n"
                      "\"controller.force_gain\" = 1.0\n\"controller.kd\" = 1e8\n");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("variant `AFC`: the closed loop is unstable"), std::string::npos) << r.output;
  const json summary = Summary("unstable");
  ASSERT_FALSE(summary["stable"]["AFC"].get<bool>());
  EXPECT_TRUE(HasWarning(summary, "unstable")) << summary["warnings"];
  const std::string report = cli_test::Slurp(dir_ / "unstable" / "report.md");
  EXPECT_NE(report.find("| AFC | linear | **unstable** |"), std::string::npos) << report;
  // The catalogue holds no gain for it: objective NULL, infeasible.
  const Catalog catalog(dir_ / "r" / "catalog.sqlite", CatalogAccess::kReadOnly);
  const std::vector<EvaluationRow> rows = catalog.Evaluations(catalog.ListRuns().front().id);
  ASSERT_EQ(rows.size(), 2u);  // the passive car, then AFC
  EXPECT_FALSE(std::isnan(rows[0].objective));
  EXPECT_TRUE(std::isnan(rows[1].objective));
  EXPECT_FALSE(rows[1].feasible);
}

TEST_F(RunVerdicts, AParetoRunWhereEverythingDivergedSaysSo) {
  // A 1 kg wheel on a 1e9 N/m tyre: a wheel mode of 5 kHz that RK4 at 1 kHz, one substep, cannot follow.
  const cli_test::CliRun r = Run(
      "diverged", "[study]\nname = \"diverged\"\nkind = \"pareto\"\n[vehicle]\ntyre_stiffness = 1e9\n"
                  "unsprung_mass = 1.0\n[simulation]\nsubsteps = 1\nduration = 3.0\n[pareto]\n"
                  "objectives = [\"rms_body_acc\", \"max_susp_defl\"]\nmethod = \"epsilon\"\npoints = 2\n"
                  "[tune]\nalgorithm = \"LN_COBYLA\"\nmax_evals = 5\n[[tune.variables]]\npath = \"controller.kp\"\n"
                  "lower = 5000.0\nupper = 50000.0\n");
  EXPECT_EQ(r.status, 0) << r.output;  // as the tune kind: the run finished, with warnings
  const json summary = Summary("diverged");
  ASSERT_EQ(summary["diverged_evaluations"], summary["evaluations"]);
  EXPECT_EQ(summary["front_size"], 0);
  EXPECT_TRUE(HasWarning(summary, "diverged")) << summary["warnings"];
  EXPECT_TRUE(HasWarning(summary, "empty_front")) << summary["warnings"];
  EXPECT_NE(cli_test::Slurp(dir_ / "diverged" / "report.md").find("**empty_front**"), std::string::npos);
}

TEST_F(RunVerdicts, ASineDwellStopsBetweenFrequenciesOnSigint) {
  // 5000 frequencies of 22 s each, for two variants: far longer than the
  // moment the interrupt comes. Stopped between frequencies, the run keeps no
  // partial response: summary.json says it was interrupted, with no variants.
  std::ofstream(dir_ / "dwell.toml") << "[study]\nname = \"dwell\"\nkind = \"frequency\"\n[frequency]\n"
                                        "method = \"sine\"\ncount = 5000\nsettle = 20.0\n[[variants]]\nname = \"AFC\"\n";
  const fs::path run = dir_ / "dwell";
  const int status = cli_test::RunAndSignalWhen(
      {"run", (dir_ / "dwell.toml").string(), "--quiet", "--jobs", "1", "--out", run.string(), "--results",
       (dir_ / "r").string()},
      [&] { return fs::exists(run / "run.lock"); }, SIGINT);
  EXPECT_NE(status, 0);
  ASSERT_TRUE(fs::exists(run / "summary.json"));
  const json summary = json::parse(cli_test::Slurp(run / "summary.json"));
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_TRUE(summary["interrupted"].is_string()) << summary.dump().substr(0, 400);
  EXPECT_FALSE(summary.contains("variants"));
}

}  // namespace
}  // namespace afcis
