// `afcis run` end to end through the real binary: compare and tune studies,
// their files, the SQLite catalogue, determinism over --jobs, and a tuner
// started inside a diverging region.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <cmath>

#include "base/json.h"
#include "results/catalog.h"
#include "cli_support.h"
#include "trace_physics.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

using cli_test::FreshDir;
using cli_test::Slurp;

int AfcisStatus(const std::string& args, std::string* output = nullptr) {
  const cli_test::CliRun run = cli_test::Afcis(args);
  if (output) *output = run.output;
  return run.status;
}

nlohmann::json Summary(const fs::path& run_dir) {
  return nlohmann::json::parse(Slurp(run_dir / "summary.json"));
}

const fs::path kSource = AFCIS_SOURCE_DIR;

TEST(RunCommand, CompareEndToEnd) {
  const fs::path root = FreshDir("compare");
  std::string out;
  ASSERT_EQ(AfcisStatus("run " + (kSource / "studies/paper_2008/compare.toml").string() +
                            " --results " + root.string() + " --out " + (root / "c").string(),
                        &out),
            0)
      << out;
  const nlohmann::json s = Summary(root / "c");
  EXPECT_EQ(s["kind"], "compare");
  EXPECT_EQ(s["status"], "finished");
  EXPECT_EQ(s["baseline"], "AFC");
  const auto& v = s["variants"];
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0]["name"], "passive");
  EXPECT_EQ(v[4]["name"], "AFCIS-4");
  // Every variant's trace obeys the plant's equations (constants from the
  // model's preset table, trace_physics.h), and its summary metrics are the
  // definitions of docs/model.md section 7 evaluated on that trace here.
  namespace tp = trace_physics;
  std::vector<std::vector<tp::Row>> traces;
  for (const auto& variant : v) {
    const std::string name = variant["name"];
    traces.push_back(tp::ReadTraces(root / "c" / variant["traces"].get<std::string>()));
    const auto& rows = traces.back();
    ASSERT_EQ(rows.size(), 5001u) << name;
    EXPECT_EQ(tp::PlantEquationsViolation(rows, 0.05), "") << name;
    double sum_as2 = 0, max_defl = 0, peak_force = 0;
    for (const auto& r : rows) {
      sum_as2 += r[tp::kAs] * r[tp::kAs];
      max_defl = std::max(max_defl, std::abs(r[tp::kSusp]));
      peak_force = std::max(peak_force, std::abs(r[tp::kFa]));
    }
    const auto& m = variant["metrics"];
    EXPECT_NEAR(m["rms_body_acc"].get<double>(), std::sqrt(sum_as2 / rows.size()), 1e-12) << name;
    EXPECT_DOUBLE_EQ(m["max_susp_defl"].get<double>(), max_defl) << name;
    EXPECT_DOUBLE_EQ(m["peak_force"].get<double>(), peak_force) << name;
  }
  EXPECT_EQ(v[1]["mode_psd_reduction_db"].get<double>(), 0.0);  // the baseline against itself
  EXPECT_EQ(v[0]["metrics"]["rms_current"].get<double>(), 0.0);  // passive: no actuator
  EXPECT_EQ(v[0]["metrics"]["peak_force"].get<double>(), 0.0);
  // The references: AFC follows the road itself; AFCIS-4 (zvdd at 1.32 Hz,
  // zeta 0.21) the road through [1, 3K, 3K^2, K^3]/(1+K)^3 at j Td/2, with
  // K = exp(-zeta pi / sqrt(1 - zeta^2)), Td = 1 / (f sqrt(1 - zeta^2)).
  const double zeta = 0.21, root_z = std::sqrt(1 - zeta * zeta);
  const double k = std::exp(-zeta * std::acos(-1.0) / root_z), td = 1.0 / (1.32 * root_z);
  const double amp[4] = {1, 3 * k, 3 * k * k, k * k * k}, norm = std::pow(1 + k, 3);
  for (std::size_t row = 0; row < traces[1].size(); row += 7) {
    const double t = traces[1][row][tp::kT];
    EXPECT_NEAR(traces[1][row][tp::kRef], tp::CosineBump(t, 0.05, 0.5, 0.25), 1e-15) << t;
    double r = 0;
    for (int j = 0; j < 4; ++j) r += amp[j] / norm * tp::CosineBump(t - j * td / 2, 0.05, 0.5, 0.25);
    EXPECT_NEAR(traces[4][row][tp::kRef], r, 1e-14) << t;
  }
  for (const char* f : {"signals.png", "signals.gp", "psd.png", "psd.gp", "psd.csv", "report.md", "study.toml"})
    EXPECT_TRUE(fs::exists(root / "c" / f)) << f;

  Catalog catalog(root / "catalog.sqlite");
  const auto runs = catalog.ListRuns();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].study, "paper_2008_compare");
  EXPECT_EQ(runs[0].kind, "compare");
  EXPECT_EQ(runs[0].status, "finished");
  EXPECT_EQ(runs[0].evaluations, 5);
  EXPECT_EQ(runs[0].study_hash, s["study_hash"]);
  EXPECT_FALSE(runs[0].ended.empty());
  EXPECT_EQ(catalog.IntegrityCheck(), "ok");
  ASSERT_EQ(AfcisStatus("list --results " + root.string(), &out), 0);
  EXPECT_NE(out.find("paper_2008_compare"), std::string::npos) << out;
}

// A small tune study on the default bump.
fs::path WriteTuneStudy(const fs::path& dir, const std::string& extra) {
  const fs::path file = dir / "tune.toml";
  std::ofstream(file) << "[study]\nname = \"small_tune\"\nkind = \"tune\"\n"
                         "[shaper]\ntype = \"zv\"\n"
                         "[[constraints]]\nmetric = \"max_susp_defl\"\nmax = 0.045\n"
                         "[tune]\nalgorithm = \"LN_COBYLA\"\nmax_evals = 25\nstarts = 3\nseed = 5\n"
                         "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\nscale = \"log\"\n"
                         "[[tune.variables]]\npath = \"shaper.frequency\"\nlower = 0.8\nupper = 2.5\n"
                      << extra;
  return file;
}

TEST(RunCommand, TuneIsTheSameForOneOrTwoJobsAndWritesItsRecord) {
  const fs::path root = FreshDir("tune");
  const fs::path study = WriteTuneStudy(root, "");
  std::string out;
  ASSERT_EQ(AfcisStatus("run " + study.string() + " --jobs 1 --results " + root.string() +
                            " --out " + (root / "j1").string(), &out), 0) << out;
  ASSERT_EQ(AfcisStatus("run " + study.string() + " --jobs 2 --results " + root.string() +
                            " --out " + (root / "j2").string(), &out), 0) << out;
  EXPECT_EQ(Slurp(root / "j1/history.csv"), Slurp(root / "j2/history.csv"));
  const nlohmann::json a = Summary(root / "j1"), b = Summary(root / "j2");
  EXPECT_EQ(a["best"], b["best"]);
  EXPECT_EQ(a["evaluations"].get<long>(), 75);  // 3 starts x 25
  EXPECT_EQ(a["starts"].size(), 3u);

  // The written-back study simulates to the reported metrics exactly.
  ASSERT_EQ(AfcisStatus("simulate " + (root / "j1/tuned.toml").string() + " --out " +
                            (root / "check").string(), &out), 0) << out;
  EXPECT_EQ(Summary(root / "check")["metrics"], a["tuned_metrics"]);
  EXPECT_TRUE(a["best"]["feasible"].get<bool>());
  EXPECT_LE(a["tuned_metrics"]["max_susp_defl"].get<double>(), 0.045 * (1 + 1e-9));

  // history.csv: a header and one row per evaluation.
  std::istringstream history(Slurp(root / "j1/history.csv"));
  std::string line;
  long rows = -1;
  while (std::getline(history, line)) ++rows;
  EXPECT_EQ(rows, 75);

  Catalog catalog(root / "catalog.sqlite");
  const auto runs = catalog.ListRuns("small_tune");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].evaluations, 75);
  EXPECT_EQ(runs[0].study_hash, runs[1].study_hash);
  EXPECT_EQ(runs[0].seed, 5u);
  EXPECT_EQ(catalog.Evaluations(runs[0].id).size(), 75u);
}

TEST(RunCommand, TunerStartedInADivergingRegionEndsFeasible) {
  const fs::path root = FreshDir("diverge");
  // valve_time_constant < ~2e-4 s makes RK4 at 0.5 ms unstable: |pl| > 10 Ps.
  const fs::path study = WriteTuneStudy(
      root,
      "[[tune.variables]]\npath = \"actuator.valve_time_constant\"\nlower = 5e-5\nupper = 0.02\n"
      "initial = 1e-4\nscale = \"log\"\n");
  std::string out;
  ASSERT_EQ(AfcisStatus("run " + study.string() + " --results " + root.string() + " --out " +
                            (root / "d").string() + " --set tune.max_evals=60", &out), 0) << out;
  const nlohmann::json s = Summary(root / "d");
  EXPECT_GT(s["diverged_evaluations"].get<long>(), 0);
  EXPECT_TRUE(s["best"]["feasible"].get<bool>());
  // Out of the diverging region it started in: the tuned study simulates without diverging.
  EXPECT_GT(s["best"]["parameters"]["actuator.valve_time_constant"].get<double>(), 1e-4);
  EXPECT_FALSE(Summary(root / "d/tuned")["outcome"]["diverged"].get<bool>());
  // Each diverged evaluation says when (history.csv's last column) and counts as infeasible.
  std::istringstream history(Slurp(root / "d/history.csv"));
  std::string line;
  std::getline(history, line);
  EXPECT_NE(line.find(",divergence_time_s"), std::string::npos);
  long diverged_rows = 0;
  while (std::getline(history, line)) {
    const double t = std::stod(line.substr(line.rfind(',') + 1));
    if (!std::isnan(t)) {
      ++diverged_rows;
      EXPECT_GT(t, 0.0);
      EXPECT_LE(t, 5.0);
    }
  }
  EXPECT_EQ(diverged_rows, s["diverged_evaluations"].get<long>());
}

TEST(RunCommand, BadTuneSectionsExitWithTwo) {
  const fs::path root = FreshDir("badtune");
  std::string out;
  const fs::path a = WriteTuneStudy(root, "[[tune.variables]]\npath = \"controller.nope\"\nlower = 0.0\nupper = 1.0\n");
  EXPECT_EQ(AfcisStatus("run " + a.string() + " --results " + root.string(), &out), 2);
  EXPECT_NE(out.find("controller.nope"), std::string::npos) << out;
  EXPECT_NE(out.find("tune.toml:"), std::string::npos) << out;
  EXPECT_EQ(AfcisStatus("run " + WriteTuneStudy(root, "").string() + " --results " + root.string() +
                            " --set tune.algorithm=LN_NOPE", &out), 2);
  EXPECT_NE(out.find("LN_NOPE"), std::string::npos) << out;
}

}  // namespace
}  // namespace afcis
