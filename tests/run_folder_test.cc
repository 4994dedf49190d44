// Run folders through the real binary: --out takes only a new or empty folder
// or a run folder of the same study; afcis list finds runs of a copied results
// tree, says which are missing or killed, filters by glob and creates nothing;
// afcis diff shows what two runs differ in.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "cli_support.h"
#include "results/catalog.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using cli_test::Afcis;
using cli_test::Slurp;

class RunFolder : public cli_test::ScratchDirTest {
 protected:
  RunFolder() : ScratchDirTest("run_folder") {}
  fs::path Study(const std::string& name, const std::string& extra = "") {
    const fs::path file = dir_ / (name + ".toml");
    std::ofstream(file) << "[study]\nname = \"" << name << "\"\n[simulation]\nduration = 1.0\n" << extra;
    return file;
  }
  // The run has its catalogue row (and so its run.lock).
  bool Recorded(const std::string& study) {
    const fs::path file = dir_ / "results" / "catalog.sqlite";
    std::error_code ec;
    try {
      return fs::exists(file, ec) && !Catalog(file, CatalogAccess::kReadOnly).ListRuns(study).empty();
    } catch (const std::runtime_error&) {
      return false;  // the writer is still creating the file
    }
  }
  std::string Run(const fs::path& study, const fs::path& out, int expect = 0) {
    const auto r = Afcis("run -q " + study.string() + " --results " + (dir_ / "results").string() +
                         " --out " + out.string());
    EXPECT_EQ(r.status, expect) << r.output;
    return r.output;
  }
};

TEST_F(RunFolder, OutMustBeNewEmptyOrARunOfTheSameStudy) {
  const fs::path a = Study("a"), b = Study("b");
  // The user's own folder: their file stays as it was.
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "study.toml") << "# my notes\n";
  std::string out = Run(a, dir_ / "mine", 2);
  EXPECT_NE(out.find("not a run folder"), std::string::npos) << out;
  EXPECT_EQ(Slurp(dir_ / "mine" / "study.toml"), "# my notes\n");
  EXPECT_EQ(Afcis("simulate -q " + a.string() + " --out " + (dir_ / "mine").string()).status, 2);

  // A run folder of another study.
  Run(a, dir_ / "ra");
  out = Run(b, dir_ / "ra", 2);
  EXPECT_NE(out.find("run folder of study \"a\""), std::string::npos) << out;

  // The same study again: the folder's old contents go (a file of its own included).
  std::ofstream(dir_ / "ra" / "history.csv") << "stale\n";
  Run(a, dir_ / "ra");
  EXPECT_FALSE(fs::exists(dir_ / "ra" / "history.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "ra" / "summary.json"));
  // An empty folder is fine.
  fs::create_directories(dir_ / "empty");
  Run(b, dir_ / "empty");
}

TEST_F(RunFolder, ListReadsACopiedTreeAndSaysWhatIsMissingOrKilled) {
  const fs::path a = Study("alpha"), b = Study("beta");
  Run(a, dir_ / "results" / "alpha_run");
  Run(b, dir_ / "results" / "beta_run");
  fs::copy(dir_ / "results", dir_ / "copy", fs::copy_options::recursive);
  fs::remove_all(dir_ / "results" / "beta_run");

  auto r = Afcis("list --results " + (dir_ / "copy").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("missing"), std::string::npos) << r.output;  // the copy has both folders
  EXPECT_NE(r.output.find((dir_ / "copy" / "alpha_run").string()), std::string::npos) << r.output;
  r = Afcis("list --results " + (dir_ / "results").string() + " --study 'be*'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("missing"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("alpha"), std::string::npos) << r.output;

  // A run whose process died: recorded as running, its lock's process gone.
  const fs::path slow = dir_ / "slow.toml";
  std::ofstream(slow) << "[study]\nname = \"slow\"\nkind = \"sweep\"\n[simulation]\nduration = 2.0\n"
                         "[sweep]\nmethod = \"random\"\nsamples = 200000\n[[sweep.variables]]\n"
                         "path = \"controller.kp\"\nlower = 1e4\nupper = 3e4\n";
  const int status = cli_test::RunAndKillWhen(
      {"run", slow.string(), "--jobs", "1", "--results", (dir_ / "results").string(), "--out",
       (dir_ / "results" / "slow_run").string()},
      [&] { return Recorded("slow"); });
  EXPECT_TRUE(status);
  r = Afcis("list --results " + (dir_ / "results").string() + " --study slow");
  EXPECT_NE(r.output.find("killed"), std::string::npos) << r.output;
}

TEST_F(RunFolder, TwoResumesAtOnceTheSecondIsToldAnotherProcessHasIt) {
  const fs::path sweep = dir_ / "long.toml";
  std::ofstream(sweep) << "[study]\nname = \"long\"\nkind = \"sweep\"\n[simulation]\nduration = 2.0\n"
                          "[sweep]\nmethod = \"random\"\nsamples = 200000\n[[sweep.variables]]\n"
                          "path = \"controller.kp\"\nlower = 1e4\nupper = 3e4\n";
  const fs::path out = dir_ / "results" / "long_run";
  const std::vector<std::string> args = {"run", sweep.string(), "--jobs", "1", "--results",
                                         (dir_ / "results").string(), "--out", out.string()};
  ASSERT_TRUE(cli_test::RunAndKillWhen(args, [&] { return Recorded("long"); }));
  const std::string dead_lock = Slurp(out / "run.lock");
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  cli_test::CliRun second{0, ""};
  // While the first resume holds the folder (its own run.lock in place of the dead one), a second one.
  cli_test::RunAndSignalWhen(resume, [&] {
    if (!fs::exists(out / "run.lock") || Slurp(out / "run.lock") == dead_lock) return false;
    second = Afcis("run " + sweep.string() + " --jobs 1 --resume --results " + (dir_ / "results").string() +
                   " --out " + out.string());
    return true;
  }, SIGKILL);
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("another process"), std::string::npos) << second.output;
}

TEST_F(RunFolder, ListOfAFolderWithoutACatalogueIsBadInputAndCreatesNothing) {
  auto r = Afcis("list --results " + (dir_ / "nowhere").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no such folder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
  fs::create_directories(dir_ / "empty");
  r = Afcis("list --results " + (dir_ / "empty").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(fs::is_empty(dir_ / "empty"));
}

TEST_F(RunFolder, AResultsFolderThatCannotBeWrittenIsBadInputAndLeavesNoRunFolder) {
  const auto r = Afcis("run -q " + Study("a").string() + " --results /proc/afcis_results --out " +
                       (dir_ / "o").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--results /proc/afcis_results"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(RunFolder, DiffShowsTheKeysAndMetricsThatDiffer) {
  const fs::path a = Study("d");
  Run(a, dir_ / "soft");
  const auto stiff = Afcis("run -q " + a.string() + " --set controller.kp=30000 --results " +
                           (dir_ / "results").string() + " --out " + (dir_ / "stiff").string());
  ASSERT_EQ(stiff.status, 0) << stiff.output;
  const auto r = Afcis("diff " + (dir_ / "soft").string() + " " + (dir_ / "stiff").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("controller.kp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("30000"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("\n  controller.kd "), std::string::npos) << r.output;  // the same in both
  // The derived shaper moved with kp, and says so.
  const std::size_t f = r.output.find("\n  shaper.frequency ");
  ASSERT_NE(f, std::string::npos) << r.output;
  const std::string f_line = r.output.substr(f + 1, r.output.find('\n', f + 1) - f - 1);
  EXPECT_NE(f_line.find("(derived from controller.kp, vehicle.sprung_mass"), std::string::npos) << f_line;
  EXPECT_NE(r.output.find("metrics.rms_body_acc"), std::string::npos) << r.output;
  // A level in dB: its change is B - A dB, no per cent.
  const std::size_t psd = r.output.find("metrics.mode_psd_db");
  ASSERT_NE(psd, std::string::npos) << r.output;
  const std::string psd_line = r.output.substr(psd, r.output.find('\n', psd) - psd);
  EXPECT_NE(psd_line.find(" dB "), std::string::npos) << psd_line;
  EXPECT_EQ(psd_line.find('%'), std::string::npos) << psd_line;
  EXPECT_EQ(Afcis("diff " + (dir_ / "soft").string() + " " + dir_.string()).status, 2);
}

TEST_F(RunFolder, DiffOfTwoTuneRunsShowsTheirTunedMetricsAndBestObjective) {
  const fs::path tune = dir_ / "tune.toml";
  std::ofstream(tune) << "[study]\nname = \"dt\"\nkind = \"tune\"\n[simulation]\nduration = 1.0\n"
                         "[objective]\nweights = { rms_body_acc = 1.0 }\n[tune]\nalgorithm = \"LN_COBYLA\"\n"
                         "max_evals = 6\n[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 40000.0\n";
  for (const char* run : {"t1", "t2"}) {
    const auto r = Afcis("run -q " + tune.string() + " --results " + (dir_ / "results").string() + " --out " +
                         (dir_ / run).string() + (std::string(run) == "t2" ? " --set tune.max_evals=3" : ""));
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const auto r = Afcis("diff " + (dir_ / "t1").string() + " " + (dir_ / "t2").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("tuned_metrics.rms_body_acc"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("best.objective"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("no metric both runs report"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace afcis
