// The paper reproduction at reduced scale (short tuning), checked on its
// physics: every variant's trace obeys the plant's equations; the headline
// figure (the reduction of the PSD at the body mode, Figure 9) recomputed here
// from the traces by a Welch estimate written out in this file; the paper's
// claim that more impulses reduce the mode more, asserted, not just echoed; the
// shaper sensitivity at the design mode against the shapers' defining property
// (V = 0 for zv, zvd, zvdd) and the EI fit's published V = 0.049 at zeta = 0.21
// (docs/model.md section 3); the mass-estimate study at M' = ms equal to the
// comparison itself and different elsewhere. The report states those figures.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "base/json.h"
#include "results/report_table.h"
#include "cli_support.h"
#include "trace_physics.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

using cli_test::Slurp;

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  std::getline(s, cell, '|');
  while (std::getline(s, cell, '|')) {
    const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return cells;
}

// The level at the mode (docs/model.md section 7) from a trace column: Welch
// with a periodic Hann window (scipy.signal.welch's default), segments of
// min(N + 1, 4096) samples at 50 % overlap, one-sided density
// 2 |X_k|^2 / (fs sum w^2) (DC and Nyquist once), the maximum over the bins in
// [0.5, 3] Hz, as 10 log10. A plain DFT at those bins only.
double ModeLevelDb(const std::vector<trace_physics::Row>& rows, int column, double fs = 1000.0) {
  const long count = static_cast<long>(rows.size());
  const int length = static_cast<int>(std::min<long>(count, 4096));
  const int step = length / 2;
  const long segments = (count - length) / step + 1;
  std::vector<double> w(length);
  double power = 0;
  for (int n = 0; n < length; ++n) {
    w[n] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * n / length);
    power += w[n] * w[n];
  }
  double peak = 0;
  for (int k = 0; k <= length / 2; ++k) {
    const double f = k * fs / length;
    if (f < 0.5 || f > 3.0) continue;
    double density = 0;
    for (long j = 0; j < segments; ++j) {
      std::complex<double> x = 0;
      for (int n = 0; n < length; ++n)
        x += w[n] * rows[j * step + n][column] * std::polar(1.0, -2 * std::numbers::pi * k * n / length);
      density += std::norm(x);
    }
    peak = std::max(peak, 2 * density / (fs * power * segments));
  }
  return 10 * std::log10(peak);
}

TEST(PaperReproduction, ReportStatesTheRunsOwnFigures) {
  const fs::path out = fs::temp_directory_path() / ("afcis_paper_" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::remove_all(out.string() + "_results");
  const std::string cmd = cli_test::AfcisBinary() + " run " + AFCIS_SOURCE_DIR +
                          "/studies/paper_2008/compare.toml --quiet --out " + out.string() +
                          " --results " + out.string() + "_results" +
                          " --set reproduction.tune_max_evals=15 --set reproduction.tune_starts=1"
                          " --set reproduction.reach_max_evals=12 --set reproduction.reach_starts=1 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const nlohmann::json s = nlohmann::json::parse(Slurp(out / "summary.json"));
  const std::string report = Slurp(out / "report.md");
  const auto& variants = s["variants"];
  ASSERT_EQ(variants.size(), 5u);

  // The first table after the comparison heading, row by row.
  std::istringstream lines(report.substr(report.find("## The comparison at the hand-tuned values")));
  std::string line;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(lines, line) && rows.size() < 6)
    if (line.rfind("| ", 0) == 0) rows.push_back(Cells(line));
  ASSERT_EQ(rows.size(), 6u);  // header, 5 variants
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const auto& row = rows[i + 1];
    const auto& m = variants[i]["metrics"];
    EXPECT_EQ(row[0], variants[i]["name"].get<std::string>());
    EXPECT_EQ(row[1], Sig(m["rms_body_acc"]));
    EXPECT_EQ(row[2], Sig(m["peak_body_acc"]));
    EXPECT_EQ(row[3], Sig(m["iso2631_wk_rms"]));
    EXPECT_EQ(row[4], variants[i]["comfort"].get<std::string>());
    EXPECT_EQ(row[7], Sig(m["settling_time"], 3));
    EXPECT_EQ(row[8], Sig(m["mode_psd_db"]));
    EXPECT_EQ(row[9], Sig(variants[i]["mode_psd_reduction_db"], 3) + " dB");
  }
  // The paper's figures beside ours (docs/model.md section 8: Figure 9).
  EXPECT_EQ(rows[3][10], "2 dB");   // AFCIS-2
  EXPECT_EQ(rows[5][10], "26 dB");  // AFCIS-4

  // The physics behind the table: each trace obeys the plant's equations, and
  // the PSD reduction at the mode, recomputed from the suspension deflection
  // of the traces, is the summary's.
  namespace tp = trace_physics;
  std::vector<double> level;
  for (const auto& v : variants) {
    const auto rows_v = tp::ReadTraces(out / v["traces"].get<std::string>());
    ASSERT_EQ(rows_v.size(), 5001u) << v["name"];
    EXPECT_EQ(tp::PlantEquationsViolation(rows_v, 0.05), "") << v["name"];
    level.push_back(ModeLevelDb(rows_v, tp::kSusp));
    EXPECT_NEAR(v["metrics"]["mode_psd_db"].get<double>(), level.back(), 1e-6) << v["name"];
  }
  for (std::size_t i = 0; i < variants.size(); ++i)
    EXPECT_NEAR(variants[i]["mode_psd_reduction_db"].get<double>(), level[1] - level[i], 1e-6);
  // Shaping reduces the mode (both shaped variants below AFC), and the report's
  // verdict on the paper's claim "more impulses reduce the mode more" (the
  // paper: 2 dB and 26 dB) states the figures recomputed here and follows from
  // them. (In this model, at the hand-tuned values, 4 impulses reduce it less
  // than 2: about 4 dB against 7 dB; the report says so.)
  const double r2 = level[1] - level[2], r4 = level[1] - level[4];
  EXPECT_GT(r2, 0.0);
  EXPECT_GT(r4, 0.0);
  const std::string order = "More impulses reduce the mode more";
  const auto at = report.find(order);
  ASSERT_NE(at, std::string::npos);
  const std::string verdict = report.substr(at, report.find('\n', at) - at);
  EXPECT_NE(verdict.find(r4 > r2 ? "Holds." : "Does not hold"), std::string::npos) << verdict;
  EXPECT_NE(verdict.find("here " + Sig(r4, 3) + " dB vs " + Sig(r2, 3) + " dB"), std::string::npos) << verdict;
  std::string best;
  double best_rms = 1e300;
  for (const auto& v : variants)
    if (v["name"] != "passive" && v["metrics"]["rms_body_acc"].get<double>() < best_rms) {
      best_rms = v["metrics"]["rms_body_acc"];
      best = v["name"];
    }
  EXPECT_NE(report.find("the lowest RMS body acceleration here is " + best), std::string::npos);

  // Tuned tables and the studies beyond the paper come from the same run.
  const auto& rep = s["reproduction"];
  EXPECT_EQ(rep["shaper_tuned"].size(), 3u);
  EXPECT_EQ(rep["controller_tuned"].size(), 4u);
  for (const auto& t : rep["shaper_tuned"])
    EXPECT_NE(report.find("| " + t["name"].get<std::string>() + " | " + Sig(t["frequency_hz"])), std::string::npos);
  EXPECT_EQ(rep["iso8608"].size(), 5u);
  // The mass-estimate study: at M' = ms (ratio 1) it is the comparison itself,
  // at M' = ms / 2 it is not.
  const auto& mass = rep["mass_estimate_error"];
  ASSERT_EQ(mass.size(), 10u);
  for (const auto& row : mass) {
    const std::string name = row["name"];
    const auto same = std::find_if(variants.begin(), variants.end(), [&](const auto& v) { return v["name"] == name; });
    ASSERT_NE(same, variants.end()) << name;
    const double ratio = row["mass_ratio"];
    if (ratio == 1.0)
      EXPECT_EQ(row["metrics"]["rms_body_acc"], (*same)["metrics"]["rms_body_acc"]) << name;
    if (ratio == 0.5)
      EXPECT_NE(row["metrics"]["rms_body_acc"], (*same)["metrics"]["rms_body_acc"]) << name;
  }
  // How large the 4-impulse reduction gets: the summary's points and verdict in the report.
  const auto& reach = rep["reduction_reach"];
  const std::string reach_verdict = reach["verdict"];
  EXPECT_TRUE(reach_verdict == "reproduced" || reach_verdict == "reachable only under stated conditions" ||
              reach_verdict == "not reachable in this box")
      << reach_verdict;
  EXPECT_NE(report.find("**Verdict: " + reach_verdict + ".**"), std::string::npos);
  EXPECT_EQ(reach["evaluations"], 24);
  const double largest = reach["largest_afcis4"]["reduction_db"]["AFCIS-4"];
  EXPECT_NE(report.find("| largest AFCIS-4 reduction | "), std::string::npos);
  EXPECT_NE(report.find(" | " + Sig(largest, 3) + " dB | "), std::string::npos);
  const double h = reach["closest_to_paper"]["parameters"]["road.bump.height"];
  EXPECT_GE(h, 0.02);
  EXPECT_LE(h, 0.08);
  const double d2 = reach["closest_to_paper"]["reduction_db"]["AFCIS-2"];
  const double d4 = reach["closest_to_paper"]["reduction_db"]["AFCIS-4"];
  EXPECT_NEAR(reach["closest_to_paper"]["distance_db"].get<double>(), std::hypot(d2 - 2.0, d4 - 26.0), 1e-9);
  EXPECT_NE(report.find("Generated by `afcis run"), std::string::npos);
  EXPECT_NE(report.find("at commit `"), std::string::npos);
  for (const char* f : {"signals.png", "psd.png", "sensitivity.png", "closed_loop.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  // sensitivity.csv: V(f / f_design) of zv, zvd, zvdd and ei designed at the
  // study's mode (1.32 Hz, zeta 0.21). At the design mode zv, zvd and zvdd
  // leave no vibration; the EI fit leaves V = 0.049 at zeta = 0.21 (Singhose's
  // fit as docs/model.md section 3 states it); and the band where V <= 5 %
  // widens with each impulse: zv < zvd < zvdd.
  std::istringstream sens(Slurp(out / "sensitivity.csv"));
  std::getline(sens, line);
  EXPECT_EQ(line, "frequency_ratio,zv,zvd,zvdd,ei");
  int within[4] = {0, 0, 0, 0};
  bool saw_design = false;
  while (std::getline(sens, line)) {
    std::stringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ',');
    const double ratio = std::stod(cell);
    double v[4];
    for (double& x : v) {
      std::getline(cells, cell, ',');
      x = std::stod(cell);
    }
    for (int i = 0; i < 4; ++i) within[i] += v[i] <= 0.05;
    if (std::abs(ratio - 1.0) < 1e-9) {
      saw_design = true;
      for (int i = 0; i < 3; ++i) EXPECT_LT(v[i], 1e-9) << i;
      EXPECT_NEAR(v[3], 0.049, 0.002);
    }
  }
  EXPECT_TRUE(saw_design);
  EXPECT_LT(within[0], within[1]);
  EXPECT_LT(within[1], within[2]);
}

}  // namespace
}  // namespace afcis
