// The hostile-run-folder catalogue (a friend of bad_input_test.cc): a run
// folder and a catalogue are data that anyone with write access to a shared
// drive may have edited. Each attack here must run nothing, write nothing
// outside the run folder, hang nothing and crash nothing; where it is refused,
// the message names the file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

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

class HostileRunFolder : public cli_test::ScratchDirTest {
 protected:
  HostileRunFolder() : ScratchDirTest("hostile_folder") {}

  // A finished simulate run in dir_/run.
  fs::path SimulateRun() {
    std::ofstream(dir_ / "s.toml") << "[study]\nname = \"hostile_folder\"\n[simulation]\nduration = 0.5\n";
    const cli_test::CliRun r = Afcis("run " + (dir_ / "s.toml").string() + " --quiet --out " +
                                     (dir_ / "run").string() + " --results " + (dir_ / "r").string());
    EXPECT_EQ(r.status, 0) << r.output;
    return dir_ / "run";
  }
  json Summary(const fs::path& run) { return json::parse(cli_test::Slurp(run / "summary.json")); }
  void Write(const fs::path& run, const json& summary) { std::ofstream(run / "summary.json") << summary.dump(2); }
  bool Pwned() { return fs::exists(dir_ / "PWNED"); }
};

TEST_F(HostileRunFolder, AnEditedPlotObjectIsQuotedOrRefusedAndRunsNothing) {
  const fs::path run = SimulateRun();
  const json summary = Summary(run);
  ASSERT_EQ(summary["plots"].size(), 1u);
  const json plot = summary["plots"][0]["plot"];
  const std::string pwned = "system('touch " + (dir_ / "PWNED").string() + "')";
  fs::create_directories(run / "sub");
  ASSERT_EQ(::mkfifo((run / "sub" / "fifo.csv").c_str(), 0644), 0);
  fs::create_directory_symlink(dir_, run / "out_link");
  struct Attack {
    const char* name;
    std::string script;
    json plot;
    bool drawn;  // else a warning and exit status 1 (a data file missing or refused, a plot refused)
  };
  auto with = [&](const json& patch) { json p = plot; p.merge_patch(patch); return p; };
  const std::vector<Attack> attacks{
      {"title ends the string", "signals.gp", with({{"title", "x'\n" + pwned + "\n#"}}), true},
      {"label with a backquote", "signals.gp", with({{"series", {{{"csv", "traces.csv"}, {"label", "`touch PWNED`"}}}}}), true},
      {"data file a command", "signals.gp", with({{"series", {{{"csv", "<touch " + (dir_ / "PWNED").string()}, {"label", "a"}}}}}), false},
      {"data file outside", "signals.gp", with({{"series", {{{"csv", "/etc/passwd"}, {"label", "a"}}}}}), false},
      {"data file a FIFO", "sub/signals.gp", with({{"series", {{{"csv", "fifo.csv"}, {"label", "a"}}}}}), false},
      {"script outside", "../signals.gp", plot, false},
      {"script through a link out", "out_link/signals.gp", plot, false},
      {"script name with a quote", "it's.gp", plot, false},
      {"unknown type", "signals.gp", with({{"type", "system"}}), false},
      {"number as a string", "signals.gp", with({{"title", 5}}), false},
  };
  for (const Attack& a : attacks) {
    json edited = summary;
    edited["plots"] = json::array({{{"script", a.script}, {"plot", a.plot}}});
    Write(run, edited);
    const cli_test::CliRun r = Afcis("report " + run.string());
    EXPECT_EQ(r.status, a.drawn ? 0 : 1) << a.name << ": " << r.output;
    EXPECT_FALSE(Pwned()) << a.name;
    EXPECT_FALSE(fs::exists(dir_ / "signals.gp")) << a.name;
  }
}

// A FIFO where a reader expects a file: refused at once, not waited on
// (`timeout` ends a command that hangs: status 124).
TEST_F(HostileRunFolder, AFifoInPlaceOfAFileHangsNothing) {
  const fs::path run = SimulateRun();
  fs::copy(run, dir_ / "fifo_run", fs::copy_options::recursive);
  const fs::path fifo_run = dir_ / "fifo_run";
  fs::remove(fifo_run / "summary.json");
  ASSERT_EQ(::mkfifo((fifo_run / "summary.json").c_str(), 0644), 0);
  const cli_test::CliRun diff = cli_test::RunShell("timeout -k 5 20 " + cli_test::AfcisBinary() + " diff " +
                                                   run.string() + " " + fifo_run.string());
  EXPECT_EQ(diff.status, 2) << diff.output;
  EXPECT_NE(diff.output.find("not a finished run folder"), std::string::npos) << diff.output;
  const cli_test::CliRun report = cli_test::RunShell("timeout -k 5 20 " + cli_test::AfcisBinary() + " report " +
                                                     fifo_run.string());
  EXPECT_EQ(report.status, 2) << report.output;
  // A FIFO run.lock: list reads past it, and a new run into the folder replaces it.
  ASSERT_EQ(::mkfifo((run / "run.lock").c_str(), 0644), 0);
  const cli_test::CliRun list = cli_test::RunShell("timeout -k 5 20 " + cli_test::AfcisBinary() + " list --results " +
                                                   (dir_ / "r").string());
  EXPECT_EQ(list.status, 0) << list.output;
  const cli_test::CliRun again = cli_test::RunShell("timeout -k 5 60 " + cli_test::AfcisBinary() + " run " +
                                                    (dir_ / "s.toml").string() + " --quiet --out " + run.string() +
                                                    " --results " + (dir_ / "r").string());
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_FALSE(fs::exists(run / "run.lock"));
}

// A run.lock naming pid 0 (kill(0, 0) signals the caller's own group) is no live run.
TEST_F(HostileRunFolder, ALockOfPidZeroIsDead) {
  const fs::path run = SimulateRun();
  std::ifstream real("/proc/sys/kernel/random/boot_id");
  std::string boot;
  real >> boot;
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::ofstream(run / "run.lock") << "0 " << host << " " << boot << "\n";
  const cli_test::CliRun again = Afcis("run " + (dir_ / "s.toml").string() + " --quiet --out " + run.string() +
                                       " --results " + (dir_ / "r").string());
  EXPECT_EQ(again.status, 0) << again.output;
}

// summary.json nested 30000 deep: refused with a message, no crash.
TEST_F(HostileRunFolder, DeepJsonCrashesNothing) {
  const fs::path run = SimulateRun();
  fs::copy(run, dir_ / "deep", fs::copy_options::recursive);
  json summary = Summary(run);
  std::string deep = summary.dump();
  deep.pop_back();
  deep += ", \"deep\": " + std::string(30000, '[') + std::string(30000, ']') + "}";
  std::ofstream(dir_ / "deep" / "summary.json") << deep;
  for (const std::string& command : {"diff " + run.string() + " " + (dir_ / "deep").string(),
                                     "report " + (dir_ / "deep").string()}) {
    const cli_test::CliRun r = Afcis(command);
    EXPECT_EQ(r.status, 2) << command << ": " << r.output;
    EXPECT_NE(r.output.find("afcis: error: "), std::string::npos) << r.output;
  }
  // A key of the wrong type: a message, not a raw JSON error.
  summary["study"] = 5;
  summary["configuration"] = "text";
  Write(dir_ / "deep", summary);
  const cli_test::CliRun typed = Afcis("diff " + run.string() + " " + (dir_ / "deep").string());
  EXPECT_EQ(typed.status, 0) << typed.output;
}

// Six runs of one study at once into one catalogue, each with its own --out
// (a Slurm array): all land, each with its own run id.
TEST_F(HostileRunFolder, ConcurrentRunsOfOneStudyAllLand) {
  std::ofstream(dir_ / "s.toml") << "[study]\nname = \"concurrent\"\n[simulation]\nduration = 0.2\n";
  constexpr int kRuns = 6;
  std::string command = "pids=''; for i in $(seq 1 " + std::to_string(kRuns) + "); do " +
                        cli_test::AfcisBinary() + " run " + (dir_ / "s.toml").string() + " --quiet --out " +
                        (dir_ / "out").string() + "$i --results " + (dir_ / "r").string() +
                        " & pids=\"$pids $!\"; done; failed=0; for p in $pids; do wait $p || failed=1; done; "
                        "exit $failed";
  const cli_test::CliRun r = cli_test::RunShell(command);
  EXPECT_EQ(r.status, 0) << r.output;
  const Catalog catalog(dir_ / "r" / "catalog.sqlite", CatalogAccess::kReadOnly);
  const std::vector<RunRow> runs = catalog.ListRuns();
  EXPECT_EQ(runs.size(), static_cast<std::size_t>(kRuns));
  for (const RunRow& row : runs) EXPECT_EQ(row.status, "finished") << row.run_id;
  for (int i = 1; i <= kRuns; ++i)
    EXPECT_TRUE(fs::exists(dir_ / ("out" + std::to_string(i)) / "summary.json")) << i;
  // Two runs into one folder: one lands, the other is refused with a message.
  const cli_test::CliRun same = cli_test::RunShell(
      "for i in 1 2; do " + cli_test::AfcisBinary() + " run " + (dir_ / "s.toml").string() + " --quiet --out " +
      (dir_ / "same").string() + " --results " + (dir_ / "r").string() + " & done; wait");
  EXPECT_EQ(same.output.find("filesystem error"), std::string::npos) << same.output;
  EXPECT_TRUE(fs::exists(dir_ / "same" / "summary.json"));
}

// A catalogue row edited to name another folder: --resume writes nothing there.
TEST_F(HostileRunFolder, AResumeWritesOnlyInItsOwnRunFolder) {
  std::ofstream(dir_ / "sweep.toml")
      << "[study]\nname = \"edited\"\nkind = \"sweep\"\n[simulation]\nduration = 0.2\n[sweep]\nmethod = \"grid\"\n"
         "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 50000.0\ncount = 3\n";
  const std::string run = "run " + (dir_ / "sweep.toml").string() + " --quiet --results " + (dir_ / "r").string();
  ASSERT_EQ(Afcis(run + " --out " + (dir_ / "sweep_run").string()).status, 0);
  const fs::path db = dir_ / "r" / "catalog.sqlite";
  auto sql = [&](const std::string& statement) {
    return cli_test::RunShell("sqlite3 " + db.string() + " \"" + statement + "\"");
  };
  if (sql("SELECT 1").status != 0) GTEST_SKIP() << "the sqlite3 shell is not installed";
  ASSERT_EQ(sql("UPDATE runs SET status = 'failed', run_dir = '" + (dir_ / "victim").string() + "'").status, 0);
  const cli_test::CliRun edited = Afcis(run + " --resume");
  EXPECT_EQ(edited.status, 2) << edited.output;
  EXPECT_NE(edited.output.find("catalogue row edited"), std::string::npos) << edited.output;
  EXPECT_FALSE(fs::exists(dir_ / "victim"));
  // Point indices outside the design: refused, not adopted.
  ASSERT_EQ(sql("UPDATE runs SET run_dir = 'x'; UPDATE runs SET run_dir = '" + (dir_ / "sweep_run").string() +
                "'; INSERT INTO evaluations SELECT run, 999999, start, parameters, objective, feasible, diverged, "
                "metrics FROM evaluations LIMIT 1").status, 0);
  const cli_test::CliRun outside = Afcis(run + " --resume");
  EXPECT_EQ(outside.status, 2) << outside.output;
  EXPECT_NE(outside.output.find("sweep point 999999"), std::string::npos) << outside.output;
  // A link planted in the run folder (a resumed run writes into its subfolders): refused.
  ASSERT_EQ(sql("DELETE FROM evaluations WHERE idx = 999999").status, 0);
  fs::create_directories(dir_ / "victim_dir");
  fs::create_directory_symlink(dir_ / "victim_dir", dir_ / "sweep_run" / "tuned");
  const cli_test::CliRun linked = Afcis(run + " --resume");
  EXPECT_EQ(linked.status, 2) << linked.output;
  EXPECT_NE(linked.output.find("is a link"), std::string::npos) << linked.output;
  EXPECT_TRUE(fs::is_empty(dir_ / "victim_dir"));
}

}  // namespace
}  // namespace afcis
