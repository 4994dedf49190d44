// Sweeps (designs: sweep_design_test.cc): the same points.csv for any --jobs, and a
// run killed with SIGKILL part-way that --resume completes with every point
// exactly once and an intact catalogue.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "app/run_command.h"
#include "base/json.h"
#include "results/catalog.h"
#include "cli_support.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

using cli_test::FreshDir;
using cli_test::Slurp;

fs::path WriteSweep(const fs::path& dir, int mass_levels, int freq_levels) {
  const fs::path file = dir / "sweep.toml";
  std::ofstream(file) << "[study]\nname = \"small_sweep\"\nkind = \"sweep\"\n"
                         "[simulation]\nduration = 2.0\n"
                         "[sweep]\nmethod = \"grid\"\nchunk = 4\nmetrics = [\"rms_body_acc\", \"max_susp_defl\", \"mode_psd_db\"]\n"
                         "[[sweep.variables]]\npath = \"shaper.type\"\nvalues = [\"zv\", \"zvdd\"]\n"
                         "[[sweep.variables]]\npath = \"controller.mass_estimate\"\nlower = 150.0\nupper = 430.0\ncount = "
                      << mass_levels
                      << "\n[[sweep.variables]]\npath = \"shaper.frequency\"\nlower = 0.9\nupper = 1.7\ncount = "
                      << freq_levels << "\n";
  return file;
}

int Afcis(const std::string& args) { return cli_test::Afcis(args + " --quiet").status; }

TEST(Sweep, PointsAreTheSameWhateverTheJobCount) {
  const fs::path dir = FreshDir("jobs");
  const fs::path study = WriteSweep(dir, 4, 3);
  ASSERT_EQ(Afcis("run " + study.string() + " --jobs 1 --results " + (dir / "r").string() + " --out " + (dir / "j1").string()), 0);
  ASSERT_EQ(Afcis("run " + study.string() + " --jobs 2 --results " + (dir / "r").string() + " --out " + (dir / "j2").string()), 0);
  const std::string a = Slurp(dir / "j1/points.csv");
  EXPECT_EQ(a, Slurp(dir / "j2/points.csv"));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 1 + 24);
  const auto s = nlohmann::json::parse(Slurp(dir / "j1/summary.json"));
  EXPECT_EQ(s["points"], 24);
  EXPECT_TRUE(s["complete"].get<bool>());
  EXPECT_TRUE(fs::exists(dir / "j1/sweep.png"));
}

// --seed replaces sweep.seed: the same points as the study with that seed, others
// with another seed.
TEST(Sweep, SeedOptionReplacesTheStudysDesignSeed) {
  const fs::path dir = FreshDir("seed");
  const fs::path study = dir / "random.toml";
  std::ofstream(study) << "[study]\nname = \"random_sweep\"\nkind = \"sweep\"\n[simulation]\nduration = 0.5\n"
                          "[sweep]\nmethod = \"random\"\nsamples = 4\nseed = 1\nmetrics = [\"rms_body_acc\"]\n"
                          "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 40000.0\n";
  auto points = [&](const std::string& name, const std::string& extra) {
    EXPECT_EQ(Afcis("run " + study.string() + extra + " --results " + (dir / "r").string() + " --out " +
                    (dir / name).string()),
              0);
    return Slurp(dir / name / "points.csv");
  };
  const std::string by_option = points("option", " --seed 9");
  EXPECT_EQ(by_option, points("study", " --set sweep.seed=9"));
  EXPECT_NE(by_option, points("default", ""));
}

// A sweep over controller and shaper keys shares one passive baseline per chunk;
// adding a road variable that changes nothing (one value, the study's own) makes
// every point simulate its own. The objectives and metrics must not move.
TEST(Sweep, SharedPassiveBaselineGivesThePointsOwnBaselines) {
  const fs::path dir = FreshDir("passive");
  auto write = [&](const std::string& name, const std::string& extra) {
    const fs::path file = dir / (name + ".toml");
    std::ofstream(file) << "[study]\nname = \"" << name << "\"\nkind = \"sweep\"\n[simulation]\nduration = 1.5\n"
                           "[road]\ntype = \"bump\"\nheight = 0.05\n"
                           "[objective]\nweights = { rms_body_acc = 1.0, settling_time = 0.5 }\n"
                           "[[constraints]]\nmetric = \"max_susp_defl\"\nmax = 0.06\n"
                           "[sweep]\nmethod = \"grid\"\nchunk = 3\nmetrics = [\"rms_body_acc\", \"settling_time\"]\n"
                           "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 8000.0\nupper = 30000.0\ncount = 3\n"
                           "[[sweep.variables]]\npath = \"shaper.type\"\nvalues = [\"none\", \"zvd\"]\n"
                        << extra;
    EXPECT_EQ(Afcis("run " + file.string() + " --results " + (dir / "r").string() + " --out " + (dir / name).string()), 0);
    std::ifstream in(dir / name / "points.csv");
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);) rows.push_back(line);
    return rows;
  };
  const std::vector<std::string> shared = write("shared", "");
  const std::vector<std::string> own =
      write("own", "[[sweep.variables]]\npath = \"road.height\"\nvalues = [0.05]\n");
  ASSERT_EQ(shared.size(), 7u);
  ASSERT_EQ(own.size(), shared.size());
  // own has the extra road.height column after shaper.type: drop it, compare the rest.
  for (std::size_t i = 1; i < own.size(); ++i) {
    std::string row = own[i];
    const std::size_t second = row.find(',', row.find(',', row.find(',') + 1) + 1);
    const std::size_t third = row.find(',', second + 1);
    row.erase(second, third - second);
    EXPECT_EQ(row, shared[i]) << i;
  }
}

TEST(Sweep, KilledRunResumesWithEveryPointExactlyOnce) {
  const fs::path dir = FreshDir("kill");
  const fs::path study = WriteSweep(dir, 12, 16);  // 384 points
  const fs::path results = dir / "r";
  // Reference: the same sweep uninterrupted.
  ASSERT_EQ(Afcis("run " + study.string() + " --jobs 2 --results " + (dir / "ref").string() + " --out " +
                  (dir / "ref_run").string()), 0);

  for (int attempt = 0; attempt < 3; ++attempt) {
    std::vector<std::string> args{"run", study.string(), "--jobs", "2", "--results", results.string()};
    if (attempt > 0) args.push_back("--resume");
    // Kill once some points (different counts each attempt) are committed.
    const long target = 30 + 50 * attempt;
    const bool killed = cli_test::RunAndKillWhen(args, [&] {
      if (!fs::exists(results / "catalog.sqlite")) return false;
      try {
        Catalog c(results / "catalog.sqlite");
        const auto runs = c.ListRuns();
        return !runs.empty() && runs.back().evaluations >= target;
      } catch (const std::exception&) {
        return false;
      }
    });
    ASSERT_TRUE(killed) << "the run finished before it could be killed";
    Catalog c(results / "catalog.sqlite");
    const auto runs = c.ListRuns();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].status, "running");  // killed: nobody marked it
    EXPECT_LT(runs[0].evaluations, 384);
  }
  ASSERT_EQ(Afcis("run " + study.string() + " --jobs 2 --resume --results " + results.string()), 0);

  Catalog catalog(results / "catalog.sqlite");
  EXPECT_EQ(catalog.IntegrityCheck(), "ok");
  const auto runs = catalog.ListRuns();
  ASSERT_EQ(runs.size(), 1u);  // resumed, never restarted
  EXPECT_EQ(runs[0].status, "finished");
  const std::vector<long> idx = catalog.PointIndices(runs[0].id);
  ASSERT_EQ(idx.size(), 384u);
  for (long i = 0; i < 384; ++i) EXPECT_EQ(idx[i], i);
  EXPECT_EQ(Slurp(RunDirOf(results, runs[0].run_dir) / "points.csv"), Slurp(dir / "ref_run/points.csv"));
}

TEST(Sweep, ResumeWithoutAnUnfinishedRunIsBadInput) {
  const fs::path dir = FreshDir("noresume");
  const fs::path study = WriteSweep(dir, 2, 2);
  EXPECT_EQ(Afcis("run " + study.string() + " --resume --results " + (dir / "r").string()), 2);
}

}  // namespace
}  // namespace afcis
