// Tuning runs resume: a multi-start tune killed with SIGKILL at 20 seeded
// moments and resumed each time ends with the history.csv and tuned.toml of
// an unkilled run, byte for byte, an intact catalogue holding every evaluation
// once; a resume is refused (exit 2) when it asks for another seed than the
// run it would continue, for every kind that resumes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <sqlite3.h>

#include "cli_support.h"
#include "results/catalog.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using cli_test::FreshDir;
using cli_test::Slurp;

// 4 starts of ISRES (seeded per start) with a native constraint, each using
// its whole budget: 4 x 1200 evaluations of a 2 s bump.
const std::string kTune =
    "[study]\nname = \"resume_tune\"\nkind = \"tune\"\n[vehicle]\ntyre_contact = \"unilateral\"\n"
    "[controller]\ntype = \"pd_afc\"\n[shaper]\ntype = \"zvdd\"\nfrequency = 1.32\ndamping = 0.21\n"
    "[road]\ntype = \"bump\"\nheight = 0.06\nstart = 0.1\n[simulation]\nduration = 2.0\n"
    "[[constraints]]\nmetric = \"max_susp_defl\"\nmax = 0.06\n"
    "[tune]\nalgorithm = \"GN_ISRES\"\nmax_evals = 1200\nstarts = 4\nseed = 5\n"
    "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\nscale = \"log\"\n"
    "[[tune.variables]]\npath = \"shaper.frequency\"\nlower = 0.8\nupper = 2.5\n";

fs::path Write(const fs::path& dir, const std::string& file, const std::string& text) {
  std::ofstream(dir / file) << text;
  return dir / file;
}

int RunCli(const std::string& args) {
  const cli_test::CliRun r = cli_test::Afcis("run " + args + " --quiet");
  if (r.status != 0) std::cerr << r.output;
  return r.status;
}

long Lines(const std::string& text) { return static_cast<long>(std::count(text.begin(), text.end(), '\n')); }

TEST(TuneResume, TwentyKillsEndWithTheFilesOfAnUnkilledRun) {
  const fs::path dir = FreshDir("tune_resume");
  const fs::path study = Write(dir, "tune.toml", kTune);
  ASSERT_EQ(RunCli(study.string() + " --jobs 2 --results " + (dir / "ref").string() + " --out " +
                (dir / "ref_run").string()), 0);
  const std::string history = Slurp(dir / "ref_run/history.csv");
  const long total = Lines(history) - 1;
  ASSERT_EQ(total, 4 * 1200);

  // Each kill after a seeded random number of further committed evaluations:
  // rows reach the catalogue in batches, so a kill also loses the evaluations
  // made since the last batch, which the resumed run must make again.
  std::mt19937 rng(1327);
  const fs::path catalog = dir / "r/catalog.sqlite";
  const std::vector<std::string> base{"run", study.string(), "--jobs", "2", "--quiet", "--results",
                                      (dir / "r").string(), "--out", (dir / "run").string()};
  int kills = 0;
  for (int k = 0; k < 20; ++k) {
    const long stored = cli_test::StoredEvaluations(catalog, "resume_tune");
    // Every kill lands while the search still has three batches (192 evaluations)
    // to make: a target in the last batch raced the run's end on a loaded
    // machine (the run finished before the poll saw its last commit).
    const long step = std::max(1L, (total - 192 - stored) / (22 - k));
    const long target = stored + std::uniform_int_distribution<long>(1, step)(rng);
    std::vector<std::string> args = base;
    if (k > 0) args.push_back("--resume");
    kills += cli_test::RunAndKillWhen(args, [&] { return cli_test::StoredEvaluations(catalog, "resume_tune") >= target; });
    Catalog c(catalog);
    ASSERT_EQ(c.IntegrityCheck(), "ok") << "after kill " << k;
    ASSERT_EQ(c.ListRuns("resume_tune").size(), 1u) << "after kill " << k;
  }
  EXPECT_EQ(kills, 20) << "a run ended before it was killed";
  EXPECT_FALSE(fs::exists(dir / "run/history.csv"));

  ASSERT_EQ(RunCli(study.string() + " --jobs 2 --resume --results " + (dir / "r").string() + " --out " +
                (dir / "run").string()), 0);
  EXPECT_EQ(Slurp(dir / "run/history.csv"), history);
  EXPECT_EQ(Slurp(dir / "run/tuned.toml"), Slurp(dir / "ref_run/tuned.toml"));
  Catalog c(catalog);
  EXPECT_EQ(c.IntegrityCheck(), "ok");
  const std::vector<RunRow> runs = c.ListRuns("resume_tune");
  ASSERT_EQ(runs.size(), 1u);  // resumed, never restarted
  EXPECT_EQ(runs[0].status, "finished");
  EXPECT_EQ(runs[0].evaluations, total);
  std::set<std::pair<int, long>> keys;
  for (const EvaluationRow& e : c.Evaluations(runs[0].id)) EXPECT_TRUE(keys.insert({e.start, e.idx}).second);
  EXPECT_EQ(static_cast<long>(keys.size()), total);
}

// The catalogue a kill can leave (start 0 whole, start 1 cut short, start 2
// not begun; status running), made from a finished run by deleting rows.
void CutShort(const fs::path& catalog) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(catalog.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "DELETE FROM evaluations WHERE (start = 1 AND idx >= 7) OR start = 2;"
                         "UPDATE runs SET status = 'running', ended = NULL;",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
}

// Resumed on threads here and, with MPI, on two ranks (the worker rank runs
// the unfinished starts again whole; rank 0 stores only what was missing).
TEST(TuneResume, ACutShortCatalogueResumesOnThreadsAndOnRanks) {
  const fs::path dir = FreshDir("tune_resume_ranks");
  std::string study_text = kTune;
  const std::string budget = "max_evals = 1200\nstarts = 4";
  study_text.replace(study_text.find(budget), budget.size(), "max_evals = 20\nstarts = 3");
  const fs::path study = Write(dir, "tune.toml", study_text);
  ASSERT_EQ(RunCli(study.string() + " --jobs 1 --results " + (dir / "ref").string() + " --out " +
                (dir / "ref_run").string()), 0);
  const std::string history = Slurp(dir / "ref_run/history.csv");
  ASSERT_EQ(Lines(history), 1 + 3 * 20);
  std::vector<std::string> launchers{""};
#ifdef AFCIS_WITH_MPI
  ASSERT_EQ(std::system("command -v mpirun > /dev/null"), 0) << "MPI build but no mpirun (openmpi-bin)";
  launchers.push_back("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 ");
#endif
  for (std::size_t l = 0; l < launchers.size(); ++l) {
    const fs::path results = dir / ("r" + std::to_string(l)), out = dir / ("run" + std::to_string(l));
    const std::string args = " run " + study.string() + " --quiet --jobs 2 --results " + results.string() +
                             " --out " + out.string();
    ASSERT_EQ(std::system((cli_test::AfcisBinary() + args + " > /dev/null").c_str()), 0);
    CutShort(results / "catalog.sqlite");
    fs::remove(out / "history.csv");
    const std::string log = (dir / "log").string();
    ASSERT_EQ(std::system((launchers[l] + cli_test::AfcisBinary() + args + " --resume > " + log + " 2>&1").c_str()),
              0)
        << launchers[l] << Slurp(log);
    EXPECT_EQ(Slurp(out / "history.csv"), history) << launchers[l];
    EXPECT_EQ(Slurp(out / "tuned.toml"), Slurp(dir / "ref_run/tuned.toml")) << launchers[l];
    Catalog c(results / "catalog.sqlite");
    EXPECT_EQ(c.IntegrityCheck(), "ok");
    const std::vector<RunRow> runs = c.ListRuns("resume_tune");
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].status, "finished");
    EXPECT_EQ(runs[0].evaluations, 3 * 20) << launchers[l];
  }
}

// A run of each kind that resumes, finished and then marked interrupted (as a
// SIGTERM leaves it), resumed with another --seed: refused, and the run is
// left as it was; with its own seed it resumes.
TEST(TuneResume, AnotherSeedIsRefusedForEveryKindThatResumes) {
  const fs::path dir = FreshDir("resume_seed");
  const std::string small_tune = "[tune]\nmax_evals = 6\nstarts = 2\nseed = 4\n"
                                 "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\n";
  const std::string head = "[controller]\ntype = \"pd_afc\"\n[road]\ntype = \"bump\"\n[simulation]\nduration = 1.0\n";
  const std::vector<std::pair<std::string, std::string>> studies{
      {"seed_tune", "kind = \"tune\"\n" + head + small_tune},
      {"seed_pareto", "kind = \"pareto\"\n" + head + "[pareto]\nobjectives = [\"rms_body_acc\", \"max_susp_defl\"]\n"
                      "points = 3\n" + small_tune},
      {"seed_sweep", "kind = \"sweep\"\n" + head + "[sweep]\nmethod = \"lhs\"\nsamples = 6\nseed = 4\n"
                     "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\n"}};
  const std::string results = (dir / "r").string();
  for (const auto& [name, body] : studies) {
    const fs::path study = Write(dir, name + ".toml", "[study]\nname = \"" + name + "\"\n" + body);
    const std::string out = (dir / name).string();
    ASSERT_EQ(RunCli(study.string() + " --results " + results + " --out " + out), 0) << name;
    {
      Catalog c(dir / "r/catalog.sqlite");
      c.FinishRun(c.ListRuns(name).at(0).id, "interrupted");
    }
    const cli_test::CliRun other =
        cli_test::Afcis("run " + study.string() + " --quiet --resume --seed 9 --results " + results + " --out " + out);
    EXPECT_EQ(other.status, 2) << name << ": " << other.output;
    EXPECT_NE(other.output.find("seed 4"), std::string::npos) << other.output;
    EXPECT_NE(other.output.find("seed 9"), std::string::npos) << other.output;
    Catalog c(dir / "r/catalog.sqlite");
    EXPECT_EQ(c.ListRuns(name).at(0).status, "interrupted") << name;
    EXPECT_EQ(RunCli(study.string() + " --resume --seed 4 --results " + results + " --out " + out), 0) << name;
    EXPECT_EQ(c.ListRuns(name).at(0).status, "finished") << name;
  }
}

// Two unfinished runs of one study: --resume --out DIR continues the one in
// DIR, not the latest; an --out holding none is refused.
TEST(TuneResume, OutNamesTheRunToResume) {
  const fs::path dir = FreshDir("resume_out");
  const fs::path study = Write(dir, "t.toml", "[study]\nname = \"resume_out\"\nkind = \"tune\"\n[simulation]\n"
                                              "duration = 1.0\n[tune]\nmax_evals = 6\n[[tune.variables]]\n"
                                              "path = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\n");
  const std::string results = " --results " + (dir / "r").string();
  for (const char* out : {"a", "b"}) {
    ASSERT_EQ(RunCli(study.string() + results + " --out " + (dir / out).string()), 0);
    Catalog c(dir / "r/catalog.sqlite");
    c.FinishRun(c.ListRuns("resume_out").back().id, "interrupted");
  }
  EXPECT_EQ(cli_test::Afcis("run " + study.string() + " --quiet --resume" + results + " --out " +
                            (dir / "c").string()).status, 2);
  ASSERT_EQ(RunCli(study.string() + " --resume" + results + " --out " + (dir / "x/../a").string()), 0);
  Catalog c(dir / "r/catalog.sqlite");
  const std::vector<RunRow> runs = c.ListRuns("resume_out");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].status, "finished");  // a
  EXPECT_EQ(runs[1].status, "interrupted");  // b, the latest
}

}  // namespace
}  // namespace afcis
