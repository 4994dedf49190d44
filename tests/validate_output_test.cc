// `afcis validate` prints everything a run will use: the other kinds' sections
// with every key their readers read, defaults included, one comment per key,
// numbers in shortest round-trip form; the output reads back as the same study;
// the size estimate counts each scenario's own duration.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_support.h"
#include "study/study_file.h"
#include "engine/tune_spec.h"

namespace afcis {
namespace {

using cli_test::Afcis;

class ValidateOutputTest : public cli_test::ScratchDirTest {
 protected:
  ValidateOutputTest() : ScratchDirTest("validate_output") {}
};

constexpr const char* kTune = R"(
[study]
name = "validate_defaults"
kind = "tune"
[vehicle]
sprung_mass = 250
[shaper]
type = "zv"
[[objective.scenarios]]
name = "long payload"
"vehicle.sprung_mass" = 330
"simulation.duration" = 6.0
[[constraints]]
metric = "max_susp_defl"
max = 0.06
[tune]
max_evals = 10
[[tune.variables]]
path = "controller.kp"
lower = 5000.0
upper = 60000.0
)";

TEST_F(ValidateOutputTest, PrintsEveryDefaultOfEveryReadSectionAndReadsBack) {
  std::ofstream(dir_ / "t.toml") << kTune;
  const cli_test::CliRun r = Afcis("validate " + (dir_ / "t.toml").string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* line :
       {"[objective]\nnormalise = true  # true or false; default\n",
        "aggregate = \"mean\"  # one of mean | max; default\n", "max = 0.06  # number\n",
        "[tune]\nalgorithm = \"LN_BOBYQA\"  # text; default\n", "starts = 1  # integer in [1, 100000]; default\n",
        "[[tune.variables]]\npath = \"controller.kp\"", "scale = \"linear\"  # one of linear | log; default\n",
        "initial = 20000.0  # [5000, 60000] N/m; default\n", "[[objective.scenarios]]\nname = 'long payload'"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\nin:\n" << r.output;
  EXPECT_EQ(r.output.find("0.059999999999999998"), std::string::npos);
  // The scenario's own 6 s (6001 samples) are counted, not the study's 5 s.
  EXPECT_NE(r.output.find("simulations of up to 6001 samples"), std::string::npos) << r.output;

  const Study back = ParseStudy(r.output, "validated.toml", dir_);
  const TuneSpec spec = ReadTuneSpec(back);
  EXPECT_EQ(spec.search.algorithm, "LN_BOBYQA");
  EXPECT_EQ(spec.search.max_evals, 10);
  ASSERT_EQ(spec.scenarios.size(), 1u);
  EXPECT_EQ(spec.scenarios[0].study.config.vehicle.sprung_mass, 330);
  EXPECT_EQ(spec.objective.constraints.at(0).max, 0.06);
}

}  // namespace
}  // namespace afcis
