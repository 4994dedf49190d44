// The command line's own contracts: option values range-checked, `afcis
// simulate` of a study of another kind only through --variant / --scenario,
// and `afcis validate` printing the run's estimated size.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "base/json.h"
#include "cli_support.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using cli_test::Afcis;

class CommandLine : public cli_test::ScratchDirTest {
 protected:
  CommandLine() : ScratchDirTest("command_line") {}
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  nlohmann::json Metrics(const fs::path& run) {
    return nlohmann::json::parse(cli_test::Slurp(run / "summary.json"))["metrics"];
  }
};

const std::string kShort = "[simulation]\nduration = 1.0\n[road]\ntype = \"bump\"\nheight = 0.03\n";

TEST_F(CommandLine, NoiseThatIsNotAFiniteFractionIsRefused) {
  const fs::path study = Write("s.toml", "[study]\nname = \"s\"\n" + kShort);
  for (const char* bad : {"nan", "inf", "-0.1", "1.5"}) {
    const auto r = Afcis("simulate " + study.string() + " --out " + (dir_ / "o").string() + " --noise " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("afcis: error: --noise"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "o")) << bad;
  }
  EXPECT_EQ(Afcis("simulate " + study.string() + " -q --out " + (dir_ / "o").string() + " --noise 0.01").status, 0);
}

TEST_F(CommandLine, SimulateOfACompareStudyNeedsAVariantAndRunsExactlyThatVariant) {
  const fs::path compare = Write("c.toml", "[study]\nname = \"c\"\nkind = \"compare\"\n" + kShort +
                                               "[[variants]]\nname = \"stiff\"\n\"controller.kp\" = 30000.0\n");
  auto r = Afcis("simulate " + compare.string() + " --out " + (dir_ / "a").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("a compare study: use afcis run"), std::string::npos) << r.output;
  r = Afcis("simulate " + compare.string() + " --variant soft --out " + (dir_ / "a").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("\"stiff\", \"passive\""), std::string::npos) << r.output;

  // The variant is the study with its overrides: the same numbers as that simulate study.
  ASSERT_EQ(Afcis("simulate -q " + compare.string() + " --variant stiff --out " + (dir_ / "v").string()).status, 0);
  const fs::path plain = Write("p.toml", "[study]\nname = \"p\"\n" + kShort + "[controller]\nkp = 30000.0\n");
  ASSERT_EQ(Afcis("simulate -q " + plain.string() + " --out " + (dir_ / "p").string()).status, 0);
  EXPECT_EQ(Metrics(dir_ / "v"), Metrics(dir_ / "p"));
  ASSERT_EQ(Afcis("simulate -q " + compare.string() + " --variant passive --out " + (dir_ / "pa").string()).status, 0);
  EXPECT_NE(Metrics(dir_ / "pa"), Metrics(dir_ / "p"));
}

TEST_F(CommandLine, SimulateOfATuneStudyPicksAScenarioAndRefusesASweep) {
  const std::string tune = "[study]\nname = \"t\"\nkind = \"tune\"\n" + kShort +
                           "[tune]\n[[tune.variables]]\npath = \"controller.kp\"\nlower = 1e4\nupper = 3e4\n"
                           "[[objective.scenarios]]\nname = \"step\"\n\"road.type\" = \"step\"\n";
  const fs::path t = Write("t.toml", tune);
  auto r = Afcis("simulate " + t.string() + " --out " + (dir_ / "a").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--scenario NAME"), std::string::npos) << r.output;
  EXPECT_EQ(Afcis("simulate " + t.string() + " --variant step --out " + (dir_ / "a").string()).status, 2);
  ASSERT_EQ(Afcis("simulate -q " + t.string() + " --scenario step --out " + (dir_ / "s").string()).status, 0);
  // The base road's height applies to a step too: the scenario keeps it (docs/model.md, overrides).
  const fs::path step = Write("st.toml", "[study]\nname = \"st\"\n[simulation]\nduration = 1.0\n[road]\n"
                                         "type = \"step\"\nheight = 0.03\n");
  ASSERT_EQ(Afcis("simulate -q " + step.string() + " --out " + (dir_ / "st").string()).status, 0);
  EXPECT_EQ(Metrics(dir_ / "s"), Metrics(dir_ / "st"));

  const fs::path sweep = Write("w.toml", "[study]\nname = \"w\"\nkind = \"sweep\"\n[sweep]\n[[sweep.variables]]\n"
                                             "path = \"controller.kp\"\nlower = 1.0\nupper = 2.0\n");
  r = Afcis("simulate " + sweep.string() + " --out " + (dir_ / "a").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("a sweep study: use afcis run"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "a"));
}

TEST_F(CommandLine, AFileThatIsNoTableIsNamedButNotQuoted) {
  Write("shadow", "root:$6$secrethash:19000:0:99999:7:::\ndaemon:*:19000:0:99999:7:::\n");
  Write("hostname", "secrethost\n");
  for (const char* file : {"shadow", "hostname"}) {
    const fs::path s = Write("s.toml", "[study]\nname = \"s\"\n[road]\ntype = \"csv\"\npath = \"" +
                                           std::string(file) + "\"\n");
    const auto r = Afcis("validate " + s.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find((dir_ / file).string()), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("secret"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("daemon"), std::string::npos) << r.output;
  }
}

TEST_F(CommandLine, ASymlinkLoopIsCalledOne) {
  fs::create_symlink(dir_ / "loop.toml", dir_ / "loop.toml");
  const auto r = Afcis("validate " + (dir_ / "loop.toml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("Too many levels of symbolic links"), std::string::npos) << r.output;
}

TEST_F(CommandLine, ValidatePrintsTheRunsSize) {
  // 1 s at 1 kHz: 1001 samples of 15 columns; 2 RK4 substeps per period.
  const fs::path compare = Write("c.toml", "[study]\nname = \"c\"\nkind = \"compare\"\n" + kShort +
                                               "[[variants]]\nname = \"a\"\n[[variants]]\nname = \"b\"\n");
  const auto r = Afcis("validate " + compare.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // Two variants and the passive car: 3 simulations of 1000 periods x 2 substeps,
  // 3 traces of 1001 x 15 x 8 B = 360 360 B = 352 KiB held.
  EXPECT_NE(r.output.find("# estimate: at most 3 simulations of 1001 samples, 6000 integrator steps, about 352 KiB"),
            std::string::npos)
      << r.output;
}

TEST_F(CommandLine, AMemoryLimitMustBeASizeAboveZero) {
  const fs::path study = Write("m.toml", "[study]\nname = \"m\"\n" + kShort);
  for (const char* bad : {"-5MB", "0", "+3"}) {
    const auto r = Afcis(std::string("validate ") + study.string() + " --max-memory " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("afcis: error: --max-memory: must be a size above 0"), std::string::npos) << r.output;
  }
  EXPECT_NE(Afcis("validate " + study.string() + " --max-memory 2GiB").output.find("(limit 2 GiB)"), std::string::npos);
}

TEST_F(CommandLine, AFrequencyStudyIsEstimatedByItsSineRecords) {
  // The sine roads stream into accumulators (no trace held); each record is
  // 1 s settle + whole periods of at least 2 s: at 1 Hz 2 periods = 2000
  // samples, at 2 Hz 4 periods = 2000, so 2 x 3000 samples x 2 substeps; the
  // ISO 8608 check (1 s settle + the 1 s duration) 2000 x 2 more: 16000 steps
  // per variant, for "a" and the passive car the run adds. Memory: 1 KiB of
  // results per variant and frequency, and each frequency running (one with
  // --jobs 1) holds a DFT basis of its record per variant, 2000 x 16 B:
  // 4096 + 64000 B = 66.5 KiB.
  const fs::path study = Write("f.toml", "[study]\nname = \"f\"\nkind = \"frequency\"\n" + kShort +
                                             "[frequency]\nmethod = \"sine\"\nlow = 1.0\nhigh = 2.0\ncount = 2\n"
                                             "settle = 1.0\n[[variants]]\nname = \"a\"\n");
  const auto r = Afcis("validate " + study.string() + " --jobs 1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("# estimate: at most 6 simulations of different lengths, 32000 integrator steps, about "
                          "66.5 KiB"),
            std::string::npos)
      << r.output;
}

TEST_F(CommandLine, EveryShippedStudyPassesValidateWithinFourGiB) {
  // The studies the README tells users to run must not be refused by the
  // run's own size estimate (a frequency study once was: 12.5 GiB of traces
  // it never holds).
  int checked = 0;
  for (const char* folder : {"studies", "studies/paper_2008"})
    for (const auto& entry : fs::directory_iterator(fs::path(AFCIS_SOURCE_DIR) / folder)) {
      if (entry.path().extension() != ".toml") continue;
      const auto r = Afcis("validate " + entry.path().string() + " --max-memory 4GiB");
      EXPECT_EQ(r.status, 0) << entry.path() << ": " << r.output;
      ++checked;
    }
  EXPECT_GE(checked, 13);
}

}  // namespace
}  // namespace afcis
