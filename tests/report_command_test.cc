// `afcis report RUN_DIR` rebuilds report.md from the run's summary.json, byte
// for byte what the run wrote, for every kind, reading nothing outside RUN_DIR;
// it builds each plot script again from the plot the summary records and runs
// no file of the folder (a planted or edited script); it refuses a folder that
// is not a run folder (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "base/fnv_hash.h"
#include "base/json.h"
#include "cli_support.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using cli_test::Afcis;
using cli_test::FreshDir;

// What an attacker who can edit a run folder does to a script: appends a
// command, and rewrites whatever the folder records about it to match (an FNV-1a
// hash, as an earlier afcis recorded).
void PlantCommand(const fs::path& run, const std::string& script, const std::string& command) {
  std::ofstream(run / script, std::ios::app) << command << "\n";
  nlohmann::json summary = nlohmann::json::parse(cli_test::Slurp(run / "summary.json"));
  if (summary.contains("plot_scripts"))
    for (nlohmann::json& entry : summary["plot_scripts"])
      entry["fnv1a64"] = Fnv1a64Hex(cli_test::Slurp(run / entry["path"].get<std::string>()));
  std::ofstream(run / "summary.json") << summary.dump(2);
}

TEST(ReportCommand, RedrawsFromTheSummaryAndRunsNothingFromTheFolder) {
  const fs::path dir = FreshDir("report");
  std::ofstream(dir / "s.toml") << "[study]\nname = \"report_test\"\n[simulation]\nduration = 1.0\n";
  const fs::path run = dir / "run";
  ASSERT_EQ(Afcis("run " + (dir / "s.toml").string() + " --quiet --out " + run.string() +
                  " --results " + (dir / "r").string()).status, 0);
  ASSERT_TRUE(fs::exists(run / "signals.gp"));
  const std::string script = cli_test::Slurp(run / "signals.gp");
  fs::remove(run / "signals.png");
  cli_test::CliRun r = Afcis("report " + run.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("1 plot(s) redrawn"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(run / "signals.png"));

  // A planted script and a changed one run nothing: the script is built again
  // from the summary. A PNG that is a link is replaced, not written through.
  const std::string pwned = "system('touch " + (dir / "PWNED").string() + "')";
  std::ofstream(run / "evil.gp") << pwned << "\n";
  PlantCommand(run, "signals.gp", pwned);
  std::ofstream(dir / "victim") << "precious";
  fs::remove(run / "signals.png");
  fs::create_symlink(dir / "victim", run / "signals.png");
  r = Afcis("report " + run.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
  EXPECT_EQ(cli_test::Slurp(dir / "victim"), "precious");
  EXPECT_FALSE(fs::is_symlink(run / "signals.png"));
  EXPECT_TRUE(fs::is_regular_file(run / "signals.png"));
  EXPECT_EQ(cli_test::Slurp(run / "signals.gp"), script);
  fs::remove_all(dir);
}

// A study of each kind, small: name, kind and the kind's sections. The road is
// a CSV file outside the run folder, removed before the rebuild.
struct KindStudy {
  const char* kind;
  std::string sections;
};

TEST(ReportCommand, RebuildsReportMdOfEveryKindFromTheRunsOwnSummary) {
  const fs::path dir = FreshDir("report_rebuild");
  const std::string tune_variables =
      "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 50000.0\nscale = \"log\"\n"
      "[[tune.variables]]\npath = \"shaper.frequency\"\nlower = 0.8\nupper = 2.5\n";
  const std::vector<KindStudy> kinds{
      {"simulate", ""},
      {"compare", "[[variants]]\nname = \"AFC\"\n\"shaper.type\" = \"none\"\n[[variants]]\nname = \"ZV\"\n"
                  "\"shaper.type\" = \"zv\"\n[[constraints]]\nmetric = \"max_susp_defl\"\nmax = 0.02\n"},
      {"tune", "[objective]\nweights = { rms_body_acc = 1.0 }\n[[objective.scenarios]]\nname = \"csv\"\n"
               "[[objective.scenarios]]\nname = \"step\"\n\"road.type\" = \"step\"\n\"road.height\" = 0.02\n"
               "[[constraints]]\nmetric = \"max_susp_defl\"\nmax = 0.05\n"
               "[tune]\nalgorithm = \"LN_COBYLA\"\nmax_evals = 8\nstarts = 2\n" + tune_variables},
      {"sweep", "[objective]\nweights = { rms_body_acc = 1.0 }\n[[constraints]]\nmetric = \"max_susp_defl\"\n"
                "max = 0.012\n[sweep]\nmethod = \"grid\"\n[[sweep.variables]]\npath = \"controller.kp\"\n"
                "lower = 5000.0\nupper = 50000.0\ncount = 4\nscale = \"log\"\n"
                "[[sweep.variables]]\npath = \"shaper.type\"\nvalues = [\"zv\", \"zvdd\"]\n"},
      {"frequency", "[frequency]\nmethod = \"linear\"\nlow = 0.5\nhigh = 20.0\ncount = 30\n[[variants]]\nname = \"ZVD\"\n\"shaper.type\" = \"zvd\"\n"},
      {"pareto", "[pareto]\nobjectives = [\"rms_body_acc\", \"max_susp_defl\"]\nmethod = \"epsilon\"\npoints = 3\n"
                 "[tune]\nalgorithm = \"LN_COBYLA\"\nmax_evals = 8\n" + tune_variables},
  };
  {
    std::ofstream road(dir / "road.csv");
    road << "time_s,road_m\n";
    for (int i = 0; i <= 200; ++i) road << i * 0.01 << "," << (i >= 50 && i < 75 ? 0.03 : 0.0) << "\n";
  }
  std::vector<fs::path> runs;
  for (const KindStudy& k : kinds) {
    const fs::path study = dir / (std::string(k.kind) + ".toml");
    std::ofstream(study) << "[study]\nname = \"rebuild_" << k.kind << "\"\nkind = \"" << k.kind
                         << "\"\ndescription = \"a `" << k.kind << "` run\"\n[vehicle]\nsprung_mass = 260.0\n"
                         << "[road]\ntype = \"csv\"\npath = \"road.csv\"\n[simulation]\nduration = 2.0\n" << k.sections;
    runs.push_back(dir / "runs" / k.kind);
    const cli_test::CliRun r = Afcis("run " + study.string() + " --quiet --out " + runs.back().string() +
                                     " --results " + (dir / "r").string());
    ASSERT_TRUE(r.status == 0 || r.status == 1) << k.kind << ": " << r.output;
  }
  runs.push_back(dir / "runs" / "fit");
  ASSERT_EQ(Afcis("run " + (fs::path(AFCIS_SOURCE_DIR) / "studies/fit_hydraulics.toml").string() +
                  " --quiet --set fit.max_iterations=3 --out " + runs.back().string() + " --results " +
                  (dir / "r").string()).status, 0);
  runs.push_back(dir / "runs" / "paper");
  ASSERT_EQ(Afcis("run " + (fs::path(AFCIS_SOURCE_DIR) / "studies/paper_2008/compare.toml").string() +
                  " --quiet --set reproduction.tune_max_evals=6 --set reproduction.tune_starts=1"
                  " --set reproduction.reach_max_evals=6 --set reproduction.reach_starts=1 --out " +
                  runs.back().string() + " --results " + (dir / "r").string()).status, 0);
  fs::remove(dir / "road.csv");  // nothing outside RUN_DIR is read
  for (const fs::path& run : runs) {
    const std::string written = cli_test::Slurp(run / "report.md");
    ASSERT_FALSE(written.empty()) << run;
    fs::remove(run / "report.md");
    const cli_test::CliRun r = Afcis("report " + run.string());
    EXPECT_EQ(r.status, 0) << run << ": " << r.output;
    EXPECT_NE(r.output.find("report.md rebuilt from the run's own files"), std::string::npos) << r.output;
    EXPECT_EQ(cli_test::Slurp(run / "report.md"), written) << run;
  }
  fs::remove_all(dir);
}

TEST(ReportCommand, RefusesAFolderThatIsNotARunFolder) {
  const fs::path dir = FreshDir("report_refuse");
  // A run folder whose summary.json links to a run's summary elsewhere: the
  // report would be built from a file outside RUN_DIR.
  std::ofstream(dir / "s.toml") << "[study]\nname = \"linked\"\n[simulation]\nduration = 0.5\n";
  ASSERT_EQ(Afcis("run " + (dir / "s.toml").string() + " --quiet --out " + (dir / "real").string() +
                  " --results " + (dir / "r").string()).status, 0);
  fs::create_directories(dir / "linked");
  fs::copy_file(dir / "real" / "study.toml", dir / "linked" / "study.toml");
  fs::create_symlink(dir / "real" / "summary.json", dir / "linked" / "summary.json");
  const cli_test::CliRun linked = Afcis("report " + (dir / "linked").string());
  EXPECT_EQ(linked.status, 2) << linked.output;
  EXPECT_NE(linked.output.find("not links to files elsewhere"), std::string::npos) << linked.output;
  EXPECT_FALSE(fs::exists(dir / "linked" / "report.md"));
  // A summary.json edited so that what its report reads is gone: refused, nothing written.
  fs::remove(dir / "linked" / "summary.json");
  std::ofstream(dir / "linked" / "summary.json") << R"({"kind": "tune", "plot_scripts": [], "configuration": {}})";
  const cli_test::CliRun edited = Afcis("report " + (dir / "linked").string());
  EXPECT_EQ(edited.status, 2) << edited.output;
  EXPECT_NE(edited.output.find("not a summary.json that `afcis run` wrote"), std::string::npos) << edited.output;
  EXPECT_FALSE(fs::exists(dir / "linked" / "report.md"));
  std::ofstream(dir / "evil.gp") << "system('touch " + (dir / "PWNED").string() + "')\n";
  for (const std::string& target : {dir.string(), std::string("/"), (dir / "missing").string()}) {
    const cli_test::CliRun r = Afcis("report " + target);
    EXPECT_EQ(r.status, 2) << target << ": " << r.output;
    EXPECT_NE(r.output.find("not a run folder"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace afcis
