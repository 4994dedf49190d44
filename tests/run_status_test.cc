// What `afcis run` says about a run that did not simply finish: a simulate
// study that diverges is "diverged" (exit 1), never "finished"; SIGTERM (Slurm's
// time limit, `timeout`) and SIGINT stop any kind cleanly, keep what is done,
// mark the run "interrupted" and exit 143 or 130.
#include <gtest/gtest.h>
#include <signal.h>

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
using cli_test::FreshDir;
using cli_test::Slurp;

nlohmann::json Summary(const fs::path& dir) { return nlohmann::json::parse(Slurp(dir / "summary.json")); }

long Stored(const fs::path& catalog) {
  if (!fs::exists(catalog)) return 0;
  try {
    long n = 0;
    for (const RunRow& r : Catalog(catalog, CatalogAccess::kReadOnly).ListRuns()) n += r.evaluations;
    return n;
  } catch (const std::exception&) {
    return 0;
  }
}

TEST(RunStatus, ADivergedSimulationIsReportedDivergedWithExitOne) {
  const fs::path dir = FreshDir("diverged_run");
  // A valve time constant of 0.1 ms is beyond RK4's stability at 0.5 ms steps.
  std::ofstream(dir / "s.toml") << "[study]\nname = \"diverging\"\n[actuator]\nvalve_time_constant = 1e-4\n";
  const cli_test::CliRun r = Afcis("run " + (dir / "s.toml").string() + " --out " + (dir / "o").string() +
                                   " --results " + (dir / "r").string());
  EXPECT_EQ(r.status, 1) << r.output;
  const nlohmann::json s = Summary(dir / "o");
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_TRUE(s["outcome"]["diverged"].get<bool>());
  EXPECT_NE(Slurp(dir / "o/report.md").find("**Diverged** at t ="), std::string::npos);
  EXPECT_EQ(Catalog(dir / "r/catalog.sqlite").ListRuns().at(0).status, "diverged");
  // `afcis simulate` of the same study agrees.
  EXPECT_EQ(Afcis("simulate " + (dir / "s.toml").string() + " --quiet --out " + (dir / "s").string()).status, 1);
  fs::remove_all(dir);
}

TEST(RunStatus, SigtermStopsATuneKeepsTheBestAndExits143) {
  const fs::path dir = FreshDir("sigterm_tune");
  std::ofstream(dir / "t.toml")
      << "[study]\nname = \"sigterm_tune\"\nkind = \"tune\"\n[tune]\nalgorithm = \"LN_COBYLA\"\n"
         "max_evals = 100000\nxtol_rel = 0.0\nftol_rel = 0.0\n"
         "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\n";
  const fs::path results = dir / "r";
  const int status = cli_test::RunAndSignalWhen(
      {"run", (dir / "t.toml").string(), "--jobs", "1", "--out", (dir / "o").string(), "--results",
       results.string()},
      [&] { return Stored(results / "catalog.sqlite") >= 64; }, SIGTERM);
  EXPECT_EQ(status, 143);
  const nlohmann::json s = Summary(dir / "o");
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_TRUE(s["interrupted"].get<bool>());
  EXPECT_GE(s["evaluations"].get<long>(), 64);
  EXPECT_TRUE(fs::exists(dir / "o/tuned.toml"));
  EXPECT_EQ(Catalog(results / "catalog.sqlite").ListRuns().at(0).status, "interrupted");
  fs::remove_all(dir);
}

TEST(RunStatus, ProgressCountsTheBudgetStillOpenNotTheWholeBudget) {
  // One start of at most 5000 evaluations that converges after a few dozen: the
  // progress total (the ETA's budget) falls to what was spent, so the last line
  // reads N/N, not N/5000.
  const fs::path dir = FreshDir("open_budget");
  std::ofstream(dir / "t.toml") << "[study]\nname = \"open_budget\"\nkind = \"tune\"\n[simulation]\nduration = 1.0\n"
                                   "[tune]\nalgorithm = \"LN_COBYLA\"\nmax_evals = 5000\nxtol_rel = 1e-3\n"
                                   "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\n";
  const auto r = Afcis("run " + (dir / "t.toml").string() + " --jobs 1 --results " + (dir / "results").string() +
                       " --out " + (dir / "o").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const long evaluations = Summary(dir / "o")["evaluations"].get<long>();
  ASSERT_LT(evaluations, 5000);
  const std::string done = std::to_string(evaluations) + "/" + std::to_string(evaluations) + ",";
  EXPECT_NE(r.output.find("tune open_budget: " + done), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(RunStatus, SigintStopsACompareWithItsOwnStatus) {
  const fs::path dir = FreshDir("sigint_compare");
  const fs::path results = dir / "r";
  // The paper study: the compare part, then its tunings (minutes of work).
  const int status = cli_test::RunAndSignalWhen(
      {"run", std::string(AFCIS_SOURCE_DIR) + "/studies/paper_2008/compare.toml", "--jobs", "1", "--out",
       (dir / "o").string(), "--results", results.string()},
      [&] { return fs::exists(dir / "o/variants"); }, SIGINT);
  EXPECT_EQ(status, 130);
  const nlohmann::json s = Summary(dir / "o");
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_EQ(Catalog(results / "catalog.sqlite").ListRuns().at(0).status, "interrupted");
  fs::remove_all(dir);
}

TEST(RunStatus, SigintWhileACompareWritesItsTracesStopsAtTheNextVariant) {
  const fs::path dir = FreshDir("sigint_compare_write");
  std::ofstream(dir / "c.toml") << "[study]\nname = \"long_compare\"\nkind = \"compare\"\n[simulation]\n"
                                   "duration = 60.0\n[[variants]]\nname = \"AFC\"\n[[variants]]\nname = \"ZV\"\n"
                                   "\"shaper.type\" = \"zv\"\n[[variants]]\nname = \"ZVD\"\n\"shaper.type\" = \"zvd\"\n"
                                   "[[variants]]\nname = \"ZVDD\"\n\"shaper.type\" = \"zvdd\"\n";
  // Five traces of 60001 rows (about 20 MB each), then the PSD and two plots:
  // the signal comes as the first trace appears.
  const int status = cli_test::RunAndSignalWhen(
      {"run", (dir / "c.toml").string(), "--jobs", "2", "--out", (dir / "o").string(), "--results",
       (dir / "r").string()},
      [&] { return fs::exists(dir / "o/variants/0-passive/traces.csv"); }, SIGINT);
  EXPECT_EQ(status, 130);
  EXPECT_EQ(Summary(dir / "o")["status"], "interrupted");
  EXPECT_FALSE(fs::exists(dir / "o/psd.csv"));  // it did not go on to the PSD and the plots
  EXPECT_FALSE(fs::exists(dir / "o/signals.png"));
  EXPECT_NE(cli_test::Slurp(dir / "o/report.md").find("Interrupted"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace afcis
