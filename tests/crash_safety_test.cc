// Nothing lost: sweeps and tuning runs killed with SIGKILL at seeded random
// moments, 20 kills in all, leave an intact catalogue in which every finished
// evaluation is present exactly once; --resume completes the sweep to the same
// points.csv as an uninterrupted run. A full disk (a file-size limit) gives a
// clear error and no half-written results.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "app/run_command.h"
#include "results/catalog.h"
#include "cli_support.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

using cli_test::FreshDir;
using cli_test::RunAndKillWhen;
using cli_test::Slurp;

int Afcis(const std::string& args) { return cli_test::Afcis(args + " --quiet").status; }

TEST(CrashSafety, TwentyKillsLoseAndDuplicateNothing) {
  std::mt19937 rng(20081227);
  const fs::path dir = FreshDir("kills");
  std::ofstream(dir / "sweep.toml")
      << "[study]\nname = \"kill_sweep\"\nkind = \"sweep\"\n"
         "[sweep]\nmethod = \"lhs\"\nsamples = 1500\nseed = 3\nchunk = 8\nmetrics = [\"rms_body_acc\", \"max_susp_defl\"]\n"
         "[[sweep.variables]]\npath = \"controller.mass_estimate\"\nlower = 150.0\nupper = 430.0\n"
         "[[sweep.variables]]\npath = \"shaper.frequency\"\nlower = 0.9\nupper = 1.7\n";
  std::ofstream(dir / "tune.toml")
      << "[study]\nname = \"kill_tune\"\nkind = \"tune\"\n[shaper]\ntype = \"zvd\"\n"
         "[tune]\nalgorithm = \"LN_SBPLX\"\nmax_evals = 2000\nstarts = 4\nftol_rel = 0.0\nxtol_rel = 0.0\n"
         "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\nscale = \"log\"\n"
         "[[tune.variables]]\npath = \"shaper.frequency\"\nlower = 0.8\nupper = 2.5\n";
  const std::string results = (dir / "results").string();
  const std::string sweep = (dir / "sweep.toml").string(), tune = (dir / "tune.toml").string();
  const fs::path catalog_file = dir / "results/catalog.sqlite";

  int kills = 0;
  // 12 kills of one sweep, resumed each time, each after a seeded random number
  // (8 to 100) of further points has been committed.
  std::uniform_int_distribution<long> more_points(8, 100);
  for (int k = 0; k < 12; ++k) {
    std::vector<std::string> args{"run", sweep, "--jobs", "2", "--results", results};
    if (k > 0) args.push_back("--resume");
    const long target = cli_test::StoredEvaluations(catalog_file, "kill_sweep") + more_points(rng);
    kills += RunAndKillWhen(args, [&] { return cli_test::StoredEvaluations(catalog_file, "kill_sweep") >= target; });
    Catalog c(catalog_file);
    ASSERT_EQ(c.IntegrityCheck(), "ok") << "after kill " << k;
  }
  // 8 kills of tuning runs, each after a seeded random number (1 to 300) of
  // evaluations. These are not resumed (tune_resume_test.cc resumes them): each
  // stays "running" in the catalogue with the evaluations it committed.
  std::uniform_int_distribution<long> evaluations(1, 300);
  for (int k = 0; k < 8; ++k) {
    const long target = cli_test::StoredEvaluations(catalog_file, "kill_tune") + evaluations(rng);
    kills += RunAndKillWhen({"run", tune, "--jobs", "2", "--results", results},
                            [&] { return cli_test::StoredEvaluations(catalog_file, "kill_tune") >= target; });
  }
  EXPECT_EQ(kills, 20);

  // The last resume cuts the rest into other work units: no point changes.
  ASSERT_EQ(Afcis("run " + sweep + " --jobs 2 --resume --set sweep.chunk=32 --results " + results), 0);
  ASSERT_EQ(Afcis("run " + sweep + " --jobs 2 --results " + (dir / "ref").string() + " --out " +
                  (dir / "ref_run").string()), 0);
  Catalog catalog(dir / "results/catalog.sqlite");
  EXPECT_EQ(catalog.IntegrityCheck(), "ok");
  const auto sweeps = catalog.ListRuns("kill_sweep");
  ASSERT_EQ(sweeps.size(), 1u);
  EXPECT_EQ(sweeps[0].status, "finished");
  const std::vector<long> idx = catalog.PointIndices(sweeps[0].id);
  ASSERT_EQ(idx.size(), 1500u);
  for (long i = 0; i < 1500; ++i) ASSERT_EQ(idx[i], i);
  EXPECT_EQ(Slurp(RunDirOf(dir / "results", sweeps[0].run_dir) / "points.csv"), Slurp(dir / "ref_run/points.csv"));

  for (const RunRow& r : catalog.ListRuns("kill_tune")) {
    EXPECT_EQ(r.status, "running");  // killed before it could say otherwise
    const auto rows = catalog.Evaluations(r.id);
    std::set<std::pair<int, long>> keys;
    for (const EvaluationRow& e : rows) EXPECT_TRUE(keys.insert({e.start, e.idx}).second);
    EXPECT_FALSE(fs::exists(RunDirOf(dir / "results", r.run_dir) / "summary.json"));
  }
}

TEST(CrashSafety, FullDiskIsAClearErrorAndLeavesNoHalfWrittenFile) {
  const fs::path dir = FreshDir("disk");
  std::ofstream(dir / "s.toml") << "[study]\nname = \"disk_full\"\n";
  // 200 KiB: the catalogue fits, the 1.2 MB trace does not.
  const std::string cmd = "ulimit -f 200; " + cli_test::AfcisBinary() + " run " + (dir / "s.toml").string() +
                          " --results " + (dir / "results").string() + " --out " + (dir / "out").string() +
                          " > " + (dir / "log").string() + " 2>&1";
  const int s = std::system(("bash -c '" + cmd + "'").c_str());
  EXPECT_EQ(WEXITSTATUS(s), 1);
  const std::string log = Slurp(dir / "log");
  EXPECT_NE(log.find("File too large"), std::string::npos) << log;
  EXPECT_NE(log.find("traces.csv"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out/traces.csv"));
  EXPECT_FALSE(fs::exists(dir / "out/summary.json"));
  for (const auto& e : fs::directory_iterator(dir / "out"))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  Catalog catalog(dir / "results/catalog.sqlite");
  EXPECT_EQ(catalog.IntegrityCheck(), "ok");
  const auto runs = catalog.ListRuns();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, "failed");
}

}  // namespace
}  // namespace afcis
