// `kind = "frequency"` end to end through the real binary: every output the
// study writes (frequency.csv in long form, modes.csv, bode.gp/.png, summary.json
// "modes" and "stable", report.md), the figures against the library's own, and
// shaper.design = "closed_loop" reporting the mode it used.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "app/paper/paper_closed_loop_mode.h"
#include "cli_support.h"
#include "base/json.h"
#include "app/simulate_command.h"
#include "results/report_table.h"
#include "sim/simulator.h"
#include "engine/reproduction_spec.h"
#include "study/resolved_study.h"
#include "study/study_file.h"
#include "analysis/closed_loop_shaper.h"
#include "analysis/frequency_response.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using cli_test::FreshDir;
using cli_test::Slurp;

const std::string kStudy = R"(
[study]
name = "freq_e2e"
kind = "frequency"
[road]
type = "iso8608"
[simulation]
duration = 4.0
[frequency]
method = "both"
low = 0.5
high = 12.0
count = 6
amplitude = 0.002
settle = 3.0
[[variants]]
name = "AFC"
[[variants]]
name = "AFCIS-4 closed loop"
"shaper.type" = "zvdd"
"shaper.design" = "closed_loop"
)";

std::vector<std::vector<std::string>> CsvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

TEST(FrequencyStudy, WritesEveryOutputWithTheLibrarysFigures) {
  const fs::path root = FreshDir("frequency");
  std::ofstream(root / "study.toml") << kStudy;
  const cli_test::CliRun run = cli_test::Afcis("run " + (root / "study.toml").string() + " --results " +
                                               root.string() + " --out " + (root / "r").string() +
                                               " --jobs 2 --quiet");
  ASSERT_EQ(run.status, 0) << run.output;
  const fs::path dir = root / "r";

  const auto rows = CsvRows(Slurp(dir / "frequency.csv"));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"variant", "method", "output", "frequency_hz", "gain", "gain_db",
                                               "phase_deg", "re", "im", "distortion"}));
  // 3 variants (passive first) x 2 methods x 4 outputs x 6 frequencies.
  ASSERT_EQ(rows.size(), 1u + 3 * 2 * 4 * 6);
  EXPECT_EQ(rows[1][0], "passive");
  // The passive car's linear body displacement, row by row, against the library.
  const Study study = LoadStudy(root / "study.toml");
  SimulationConfig passive = study.config;
  passive.controller.type = ControllerType::kPassive;
  const std::vector<double> f = LogSpacedFrequencies(0.5, 12.0, 6);
  const std::vector<FrequencyPoint> h = LinearFrequencyResponse(passive, f);
  for (int i = 0; i < 6; ++i) {
    const auto& r = rows[1 + i];
    ASSERT_EQ(r.size(), 10u);
    EXPECT_EQ(r[1], "linear");
    EXPECT_EQ(r[2], "body_disp");
    EXPECT_DOUBLE_EQ(std::stod(r[3]), f[i]);
    EXPECT_DOUBLE_EQ(std::stod(r[7]), h[i].h[0].real());
    EXPECT_DOUBLE_EQ(std::stod(r[8]), h[i].h[0].imag());
    EXPECT_NEAR(std::stod(r[5]), 20 * std::log10(std::abs(h[i].h[0])), 1e-9);
    EXPECT_EQ(r[9], "");  // no distortion for linear rows
  }
  int sine_rows = 0;
  for (const auto& r : rows)
    if (r.size() == 10 && r[1] == "sine") {
      ++sine_rows;
      EXPECT_FALSE(r[9].empty());
    }
  EXPECT_EQ(sine_rows, 3 * 4 * 6);

  const auto modes = CsvRows(Slurp(dir / "modes.csv"));
  ASSERT_GT(modes.size(), 3u);
  EXPECT_EQ(modes[0][0], "variant");

  const nlohmann::json s = nlohmann::json::parse(Slurp(dir / "summary.json"));
  EXPECT_EQ(s["kind"], "frequency");
  EXPECT_EQ(s["status"], "finished");
  EXPECT_EQ(s["method"], "both");
  for (const char* v : {"passive", "AFC", "AFCIS-4 closed loop"}) {
    ASSERT_TRUE(s["modes"].contains(v)) << v;
    EXPECT_TRUE(s["stable"][v].get<bool>()) << v;
    for (const auto& m : s["modes"][v]) {
      EXPECT_TRUE(m.contains("frequency_hz") && m.contains("damping") && m.contains("magnitude"));
      EXPECT_LT(m["magnitude"].get<double>(), 1.0);
    }
  }
  EXPECT_EQ(s["modes"]["passive"].size(), 2u);  // body and wheel hop
  // The closed-loop design: the shaper sits at the variant's own body mode, and says so.
  const auto& shaped = s["variants"][2];
  EXPECT_EQ(shaped["shaper"]["design"], "closed_loop");
  EXPECT_DOUBLE_EQ(shaped["shaper"]["frequency_hz"].get<double>(), shaped["body_mode"]["frequency_hz"].get<double>());
  EXPECT_DOUBLE_EQ(shaped["shaper"]["damping"].get<double>(), shaped["body_mode"]["damping"].get<double>());
  EXPECT_DOUBLE_EQ(shaped["shaper"]["frequency_hz"].get<double>(),
                   ClosedLoopDesignMode(study.config).frequency_hz);
  for (const auto& v : s["variants"]) {
    const double predicted = v["iso8608_rms"]["predicted"]["body_acc"];
    const double simulated = v["iso8608_rms"]["simulated"]["body_acc"];
    EXPECT_GT(predicted, 0.0);
    EXPECT_NEAR(simulated / predicted, 1.0, 0.5) << v["name"];
  }

  const std::string report = Slurp(dir / "report.md");
  for (const char* fragment : {"## Peak gains", "## Closed-loop modes", "ISO 8608", "closed_loop: ", "bode.png",
                               "Harmonic distortion"})
    EXPECT_NE(report.find(fragment), std::string::npos) << fragment;
  const std::string gp = Slurp(dir / "bode.gp");
  EXPECT_NE(gp.find("'AFCIS-4 closed loop'"), std::string::npos);
  EXPECT_NE(gp.find("dt 2"), std::string::npos);  // the passive car dashed
  // Every series the script reads by row range is exactly that series' rows.
  int clauses = 0;
  const std::regex clause(R"(every ::(\d+)::(\d+) using 4:\(sel\('([^']+)', '(\w+)', '(\w+)', (\d)\)\))");
  for (std::sregex_iterator it(gp.begin(), gp.end(), clause), end; it != end; ++it, ++clauses) {
    const int first = std::stoi((*it)[1]), last = std::stoi((*it)[2]);
    ASSERT_LT(last + 1, static_cast<int>(rows.size()));
    EXPECT_EQ(last - first + 1, 6);
    for (int r = first; r <= last; ++r) {
      EXPECT_EQ(rows[r + 1][0], (*it)[3]) << "row " << r;  // +1: the header
      EXPECT_EQ(rows[r + 1][1], (*it)[4]) << "row " << r;
      EXPECT_EQ(rows[r + 1][2], (*it)[5]) << "row " << r;
    }
  }
  EXPECT_EQ(clauses, 8 * 3 * 2);  // 8 panels x 3 variants x 2 methods
  EXPECT_TRUE(fs::exists(dir / "bode.png"));
  // The same numbers on one thread (each frequency depends only on itself).
  const cli_test::CliRun one = cli_test::Afcis("run " + (root / "study.toml").string() + " --results " +
                                               root.string() + " --out " + (root / "j1").string() +
                                               " --jobs 1 --quiet");
  ASSERT_EQ(one.status, 0) << one.output;
  EXPECT_EQ(Slurp(root / "j1" / "frequency.csv"), Slurp(dir / "frequency.csv"));
  EXPECT_EQ(Slurp(root / "j1" / "modes.csv"), Slurp(dir / "modes.csv"));
  // The resolved study records the design frequency used.
  const std::string resolved = Slurp(dir / "study.toml");
  EXPECT_NE(resolved.find("design = \"fixed\""), std::string::npos);
  fs::remove_all(root);
}

TEST(FrequencyStudy, ClosedLoopDesignIsResolvedWhenTheStudyIsRead) {
  const Study s = ParseStudy("[shaper]\ntype = \"zvd\"\ndesign = \"closed_loop\"\nfrequency = 3.0\n", "a.toml", ".");
  const LoopMode mode = ClosedLoopDesignMode(s.config);
  EXPECT_EQ(s.config.shaper.design, ShaperDesign::kClosedLoop);
  EXPECT_EQ(s.config.shaper.primary.frequency, mode.frequency_hz);  // the given 3 Hz replaced
  EXPECT_EQ(s.config.shaper.primary.damping, mode.damping);
  // The resolved study reads back to the same configuration.
  const Study again = ParseStudy(ResolvedStudyToml(s), "a.toml", ".");
  EXPECT_EQ(again.config.shaper.primary.frequency, mode.frequency_hz);
  EXPECT_NE(ResolvedStudyToml(s).find("design = \"closed_loop\""), std::string::npos);
}

TEST(PaperClosedLoopMode, RowIsAfcis4WithTheShaperAtTheLoopsBodyMode) {
  const Study study = LoadStudy(fs::path(AFCIS_SOURCE_DIR) / "studies/paper_2008/compare.toml");
  const ReproductionSpec spec = ReadReproductionSpec(study);
  const RunContext ctx;
  const nlohmann::json compare = nlohmann::json::array(
      {{{"name", "AFC"}, {"metrics", {{"mode_psd_db", -47.0}}}, {"mode_psd_reduction_db", 0.0}},
       {{"name", "AFCIS-4"},
        {"metrics", {{"mode_psd_db", -50.0}, {"rms_body_acc", 0.5}, {"max_susp_defl", 0.05}, {"settling_time", 1.9}}},
        {"mode_psd_reduction_db", 3.0}}});
  const PaperRun run{study, spec, ctx, ReadNamedStudies(study, "variants"), "AFC", compare};
  const nlohmann::json row = RunClosedLoopModeRow(run);
  EXPECT_EQ(row["name"], "AFCIS-4 at the closed-loop mode");
  // The loop's own body mode, and the simulation with the shaper fixed there.
  SimulationConfig fixed = run.variants.back().study.config;
  const LoopMode mode = ClosedLoopDesignMode(fixed);
  EXPECT_DOUBLE_EQ(row["frequency_hz"].get<double>(), mode.frequency_hz);
  EXPECT_DOUBLE_EQ(row["damping"].get<double>(), mode.damping);
  EXPECT_NE(row["frequency_hz"].get<double>(), fixed.shaper.primary.frequency);
  fixed.shaper.primary.frequency = mode.frequency_hz;
  fixed.shaper.primary.damping = mode.damping;
  Study direct = run.variants.back().study;
  direct.config = fixed;
  const double psd = TraceMetricsOf(direct, SimulateTrace(fixed).trace).mode_psd_db;
  EXPECT_DOUBLE_EQ(row["metrics"]["mode_psd_db"].get<double>(), psd);
  EXPECT_DOUBLE_EQ(row["mode_psd_reduction_db"].get<double>(), -47.0 - psd);
  std::ostringstream md;
  WriteClosedLoopModeSection(md, run, row);
  EXPECT_NE(md.str().find("| AFCIS-4 at the closed-loop mode | " + Sig(mode.frequency_hz, 4) + " | " +
                          Sig(mode.damping, 3) + " |"),
            std::string::npos)
      << md.str();
  EXPECT_NE(md.str().find("| AFCIS-4 | 1.32 | 0.21 | 0.5 |"), std::string::npos) << md.str();
}

}  // namespace
}  // namespace afcis
