// Zero tolerances keep a tuning run: with xtol_rel = ftol_rel = 0 COBYLA's
// linear models degenerate on this study and it proposes controller.kp = NaN
// after 173 evaluations. That proposal is an evaluation fault, not a study
// error: the start ends there and the run writes its history, summary and
// tuned study (it used to fail with "controller.kp = nan: must be a number"
// and keep nothing).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "base/json.h"
#include "cli_support.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using cli_test::FreshDir;
using cli_test::Slurp;

TEST(TuneProposalFault, ZeroTolerancesKeepTheResults) {
  const fs::path dir = FreshDir("tune_nan");
  std::ofstream(dir / "tune.toml")
      << "[study]\nname = \"tune_fault\"\nkind = \"tune\"\n[shaper]\ntype = \"zvd\"\n[simulation]\nduration = 1.0\n"
         "[tune]\nalgorithm = \"LN_COBYLA\"\nmax_evals = 2000\nstarts = 1\n"
         "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\nscale = \"log\"\n"
         "[[tune.variables]]\npath = \"shaper.frequency\"\nlower = 0.8\nupper = 2.5\n";
  const cli_test::CliRun r =
      cli_test::Afcis("run " + (dir / "tune.toml").string() + " --quiet --set tune.xtol_rel=0 --set tune.ftol_rel=0" +
                      " --results " + (dir / "r").string() + " --out " + (dir / "run").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json summary = nlohmann::json::parse(Slurp(dir / "run/summary.json"));
  EXPECT_EQ(summary["status"], "finished");
  const nlohmann::json& start = summary["starts"].at(0);
  EXPECT_NE(start["message"].get<std::string>().find("not a number"), std::string::npos) << start;
  const long evaluations = start["evaluations"].get<long>();
  EXPECT_GT(evaluations, 20);
  EXPECT_LT(evaluations, 2000);  // it did stop at the fault
  const std::string history = Slurp(dir / "run/history.csv");
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 1 + evaluations);
  std::istringstream lines(history);
  std::string line;
  std::getline(lines, line);
  ASSERT_EQ(line.rfind("evaluation,start,index,controller.kp,shaper.frequency,", 0), 0u) << line;
  while (std::getline(lines, line)) {  // no NaN was evaluated: every point is a number
    std::istringstream cells(line);
    std::string cell;
    for (int c = 0; c < 5 && std::getline(cells, cell, ','); ++c)
      if (c >= 3) EXPECT_TRUE(std::isfinite(std::stod(cell))) << line;
  }
  const std::string tuned = Slurp(dir / "run/tuned.toml");
  EXPECT_NE(tuned.find("kp = "), std::string::npos);
  EXPECT_EQ(tuned.find("= nan"), std::string::npos) << tuned;
  EXPECT_EQ(cli_test::Afcis("simulate " + (dir / "run/tuned.toml").string() + " --quiet --out " +
                            (dir / "tuned_again").string()).status, 0);
}

}  // namespace
}  // namespace afcis
