// The real `afcis` binary end to end: files written, their contracts, and the
// exit status and message of bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "base/json.h"
#include "study/study_file.h"
#include "cli_support.h"
#include "trace_physics.h"
#include "sim/simulator.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

using cli_test::Afcis;
using cli_test::CliRun;
using cli_test::FreshDir;
using cli_test::Slurp;

const fs::path kStudy = fs::path(AFCIS_SOURCE_DIR) / "studies/paper_2008/afcis_zvdd.toml";

TEST(Cli, SimulateWritesTraceSummaryAndPlot) {
  const fs::path out = FreshDir("simulate");
  const CliRun run = Afcis("simulate " + kStudy.string() + " --out " + out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  ASSERT_TRUE(fs::exists(out / "signals.png"));
  ASSERT_TRUE(fs::exists(out / "signals.gp"));
  EXPECT_GT(fs::file_size(out / "signals.png"), 10000u);

  // traces.csv: the exact header, N + 1 rows, 17 significant digits that give
  // back the in-process simulation bit for bit.
  std::ifstream csv(out / "traces.csv");
  std::string line;
  std::getline(csv, line);
  // The header of the contract's trace section, written out here rather than taken from the code.
  EXPECT_EQ(line,
            "time_s,road_m,body_disp_m,body_vel_mps,wheel_disp_m,wheel_vel_mps,pressure_pa,"
            "spool_m,body_acc_mps2,force_n,current_a,reference_m,susp_defl_m,tyre_defl_m,"
            "mass_estimate_kg");
  const Study study = LoadStudy(kStudy);
  const TraceResult expected = SimulateTrace(study.config);
  std::size_t rows = 0;
  double sum_acc2 = 0;
  while (std::getline(csv, line)) {
    std::stringstream cells(line);
    std::string cell;
    const auto want = Columns(expected.trace.at(rows));
    for (int c = 0; c < kTraceColumns; ++c) {
      std::getline(cells, cell, ',');
      ASSERT_EQ(std::stod(cell), want[c]) << "row " << rows << " column " << c;
    }
    const double acc = want[Index(TraceColumn::kBodyAcc)];
    sum_acc2 += acc * acc;
    ++rows;
  }
  EXPECT_EQ(rows, 5001u);
  // The physics of the rows (the plant's equations with the preset's constants
  // written out in trace_physics.h), independent of the code that wrote them.
  const auto traces = trace_physics::ReadTraces(out / "traces.csv");
  EXPECT_EQ(trace_physics::PlantEquationsViolation(traces, 0.05), "");
  // At the bump's crest (t = t0 + L/2 = 0.625 s) the road is the full 5 cm.
  EXPECT_NEAR(traces.at(625)[trace_physics::kRoad], 0.05, 1e-15);

  const nlohmann::json summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(summary["study"], "paper_2008_afcis_zvdd");
  EXPECT_FALSE(summary["outcome"]["diverged"].get<bool>());
  EXPECT_NEAR(summary["metrics"]["rms_body_acc"].get<double>(), std::sqrt(sum_acc2 / rows), 1e-12);
  EXPECT_EQ(summary["metric_units"]["rms_body_acc"], "m/s^2");
  EXPECT_EQ(summary["configuration"]["shaper"]["type"], "zvdd");
  EXPECT_GT(summary["wall_time_s"].get<double>(), 0.0);
  EXPECT_TRUE(summary["version"].contains("afcis"));
  for (const char* m : {"iso2631_wk_rms", "vdv", "settling_time", "mode_psd_db"})
    EXPECT_TRUE(summary["metrics"].contains(m)) << m;

  // `afcis report` redraws the plot from its script and the run's data.
  fs::remove(out / "signals.png");
  const CliRun report = Afcis("report " + out.string());
  EXPECT_EQ(report.status, 0) << report.output;
  EXPECT_TRUE(fs::exists(out / "signals.png"));
}

// --set reaches the simulation, not only the printout: a 10 cm bump on the
// passive car gives a road of 10 cm at the crest, no current, no force, and a
// body that obeys ms as = fsd alone.
TEST(Cli, SetOverridesAnyKeyAndValidatePrintsIt) {
  const CliRun run = Afcis("validate " + kStudy.string() + " --set controller.kp=25000");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("kp = 25000"), std::string::npos) << run.output;

  const fs::path out = FreshDir("set");
  const CliRun sim = Afcis("simulate " + kStudy.string() + " --set road.height=0.1 --set controller.type=passive"
                           " --out " + out.string());
  ASSERT_EQ(sim.status, 0) << sim.output;
  const auto traces = trace_physics::ReadTraces(out / "traces.csv");
  ASSERT_EQ(traces.size(), 5001u);
  EXPECT_EQ(trace_physics::PlantEquationsViolation(traces, 0.1), "");
  EXPECT_NEAR(traces.at(625)[trace_physics::kRoad], 0.1, 1e-15);
  double peak_current = 0, peak_force = 0, peak_acc = 0;
  for (const auto& r : traces) {
    peak_current = std::max(peak_current, std::abs(r[trace_physics::kI]));
    peak_force = std::max(peak_force, std::abs(r[trace_physics::kFa]));
    peak_acc = std::max(peak_acc, std::abs(r[trace_physics::kAs]));
  }
  EXPECT_EQ(peak_current, 0.0);
  EXPECT_EQ(peak_force, 0.0);
  EXPECT_GT(peak_acc, 1.0);  // the bump does reach the body
}

TEST(Cli, BadInputExitsWithTwoAndNamesThePlace) {
  const fs::path dir = FreshDir("bad");
  {
    std::ofstream(dir / "bad.toml") << "[study]\nname = \"x\"\n[controller]\nrate = -5.0\n";
  }
  const CliRun run = Afcis("simulate " + (dir / "bad.toml").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("bad.toml:4"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("controller.rate"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("-5"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "o" / "summary.json"));

  const CliRun missing = Afcis("simulate " + (dir / "nope.toml").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("nope.toml"), std::string::npos) << missing.output;

  const CliRun bad_set = Afcis("validate " + kStudy.string() + " --set controller.nope=1");
  EXPECT_EQ(bad_set.status, 2);
  EXPECT_NE(bad_set.output.find("controller.nope"), std::string::npos) << bad_set.output;

  const CliRun no_command = Afcis("");
  EXPECT_EQ(no_command.status, 2);
}

// The top-level help names every command, each command's help is its own
// (it names the command), and an unknown command is an error (exit 2).
TEST(Cli, HelpForEveryCommand) {
  const CliRun top = Afcis("--help");
  EXPECT_EQ(top.status, 0);
  for (const char* name : {"simulate", "validate", "run", "list", "report"}) {
    EXPECT_NE(top.output.find(name), std::string::npos) << name << top.output;
    const CliRun run = Afcis(std::string(name) + " --help");
    EXPECT_EQ(run.status, 0) << name;
    EXPECT_NE(run.output.find("Usage"), std::string::npos) << name << run.output;
    EXPECT_NE(run.output.find(name), std::string::npos) << name << run.output;
  }
  EXPECT_EQ(Afcis("frobnicate").status, 2);
}

}  // namespace
}  // namespace afcis
