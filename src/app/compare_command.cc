#include "app/compare_command.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "base/interrupted.h"
#include "results/atomic_file.h"
#include "results/controller_json.h"
#include "results/gnuplot.h"
#include "results/run_warnings.h"
#include "engine/tune_spec.h"
#include "app/paper/paper_reproduction.h"
#include "results/progress.h"
#include "results/report_table.h"
#include "app/simulate_command.h"
#include "engine/compare_spec.h"
#include "study/study_variants.h"
#include "results/summary_json.h"
#include "signal/welch_psd.h"
#include "base/parallel_for.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

struct VariantRun {
  std::string name;
  nlohmann::json overrides;
  Study study;
  TraceResult run;
  Metrics metrics;
  std::string dir;  // relative to the run directory
};

constexpr const char* kPassiveName = "passive";

// "holds" when the variant's metric is <= max, "violated" otherwise (NaN: violated).
const char* Verdict(const Metrics& m, const MetricConstraint& c) {
  return m.*c.metric.member <= c.max ? "holds" : "violated";
}

std::string ConstraintLabel(const MetricConstraint& c) {
  return std::string(c.metric.name) + " <= " + Sig(c.max);
}

std::string Slug(std::size_t index, const std::string& name) {
  std::string slug = std::to_string(index) + "-";
  for (char c : name) slug += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return slug;
}

std::vector<double> ColumnOf(const Trace<double>& trace, TraceColumn column) {
  std::vector<double> x;
  x.reserve(trace.size());
  for (const auto& row : trace) x.push_back(Value(row, column));
  return x;
}

// psd.csv and psd.png: the Welch PSD of every variant on one frequency grid
// (same length and rate). Returns the first mode of the passive car (Hz).
double WritePsd(const Study& study, const std::vector<VariantRun>& variants, const fs::path& dir) {
  // PSD of every variant on one frequency grid (same length and rate).
  const double rate = study.config.controller.rate;
  std::vector<WelchPsd> psd;
  for (const VariantRun& v : variants)
    psd.push_back(ComputeWelchPsd(ColumnOf(v.run.trace, study.psd.column), rate,
                                  study.psd.max_segment));
  std::size_t passive = 0;  // the first mode is the passive car's
  for (std::size_t i = 0; i < variants.size(); ++i)
    if (variants[i].name == kPassiveName) passive = i;
  const BinRange bins = BandBins(psd[0].frequency_hz, study.psd.band_low, study.psd.band_high);
  std::size_t mode_bin = bins.first;
  for (int k = bins.first; k <= bins.last; ++k)
    if (psd[passive].density[k] > psd[passive].density[mode_bin]) mode_bin = k;
  const double mode_hz = psd[0].frequency_hz.empty() ? 0.0 : psd[0].frequency_hz[mode_bin];
  std::ostringstream psd_csv;
  psd_csv << "frequency_hz";
  std::vector<std::string> labels;
  for (const VariantRun& v : variants) {
    psd_csv << "," << v.name;
    labels.push_back(v.name);
  }
  psd_csv << "\n";
  char buf[40];
  for (std::size_t k = 0; k < psd[0].frequency_hz.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.17g", psd[0].frequency_hz[k]);
    psd_csv << buf;
    for (const WelchPsd& p : psd) {
      const bool same = k < p.density.size() && p.frequency_hz.size() == psd[0].frequency_hz.size();
      std::snprintf(buf, sizeof buf, ",%.17g", same ? p.density[k] : 0.0);
      psd_csv << buf;
    }
    psd_csv << "\n";
  }
  WriteFileAtomically(dir / "psd.csv", psd_csv.str());

  const std::string column = std::string(TraceColumnName(study.psd.column));
  PlotPsd(dir, "psd", study.meta.name + ": Welch PSD of " + column, "psd.csv", labels,
          "PSD of " + column + " (" + std::string(TraceColumnUnit(study.psd.column)) + "^2/Hz)", study.psd.band_low,
          study.psd.band_high, mode_hz,
          std::min(rate / 2, 3.0 * study.psd.band_high));
  return mode_hz;
}

}  // namespace

nlohmann::json RunCompare(const Study& study, const RunContext& ctx, Catalog& catalog, long run) {
  CompareSpec spec = ReadCompareSpec(study);
  // The automatic passive car comes first, unless a variant of that name replaces it.
  std::vector<VariantRun> variants;
  const bool user_passive = std::any_of(spec.variants.begin(), spec.variants.end(),
                                        [](const NamedStudy& n) { return n.name == kPassiveName; });
  if (!user_passive)
    variants.push_back({kPassiveName, nlohmann::json{{"controller.type", "passive"}},
                        WithOverrides(study, {"controller.type=\"passive\""}), {}, {}, ""});
  for (NamedStudy& n : spec.variants) variants.push_back({n.name, n.overrides, std::move(n.study), {}, {}, ""});
  std::size_t baseline = 0;  // ReadCompareSpec checked that the name is there
  while (variants[baseline].name != spec.baseline) ++baseline;
  const std::vector<MetricConstraint> constraints =
      study.document.contains("constraints") ? ReadObjectiveSpec(study).constraints
                                             : std::vector<MetricConstraint>{};

  Progress progress("compare " + study.meta.name, static_cast<long>(variants.size()), ctx.quiet, ctx.interrupted);
  std::atomic<long> done{0};
  ParallelFor(static_cast<long>(variants.size()), ctx.jobs, [&](long i) {
    if (ctx.Interrupted()) return;
    VariantRun& v = variants[i];
    v.run = SimulateTrace(v.study.config);
    v.metrics = TraceMetricsOf(v.study, v.run.trace);
    progress.Update(++done);
  });
  progress.Finish();

  // A comparison is all its variants or nothing: stopped before they are all
  // simulated and written, it keeps nothing (and stops at the next variant).
  auto stop_if_interrupted = [&](const char* when) {
    if (ctx.Interrupted()) throw Interrupted(std::string("compare: stopped ") + when);
  };
  stop_if_interrupted("before every variant was simulated");
  const fs::path dir = ctx.run_dir;
  std::vector<TraceSeries> series;
  std::vector<EvaluationRow> rows;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    stop_if_interrupted("while writing the traces");
    VariantRun& v = variants[i];
    v.dir = "variants/" + Slug(i, v.name);
    fs::create_directories(dir / v.dir);
    std::ostringstream csv;
    WriteTraceCsv(v.run.trace, csv);
    WriteFileAtomically(dir / v.dir / "traces.csv", csv.str());
    series.push_back({v.name, v.dir + "/traces.csv"});
    rows.push_back({static_cast<long>(i), 0, v.overrides.dump(), v.metrics.rms_body_acc,
                    !v.run.outcome.diverged, v.run.outcome.diverged, MetricsJson(v.metrics).dump()});
  }
  catalog.AddEvaluations(run, rows);

  const double mode_hz = WritePsd(study, variants, dir);
  PlotPaperSignals(dir, "signals", study.meta.name, series);
  const std::string column = std::string(TraceColumnName(study.psd.column));

  nlohmann::json list = nlohmann::json::array();
  std::vector<RunWarning> warnings;
  long diverged = 0;
  for (const VariantRun& v : variants) {
    list.push_back({{"name", v.name},
                    {"overrides", v.overrides},
                    {"outcome", OutcomeJson(v.run.outcome)},
                    {"metrics", MetricsJson(v.metrics)},
                    {"comfort", std::string(ComfortLabel(v.metrics.iso2631_wk_rms))},
                    {"mode_psd_reduction_db",
                     variants[baseline].metrics.mode_psd_db - v.metrics.mode_psd_db},
                    {"deflection_limit_m", v.study.config.vehicle.deflection_limit},
                    {"controller", ControllerJson(v.study.config)},
                    {"traces", v.dir + "/traces.csv"}});
    nlohmann::json verdicts = nlohmann::json::object();
    for (const MetricConstraint& c : constraints) verdicts[ConstraintLabel(c)] = Verdict(v.metrics, c);
    if (!constraints.empty()) list.back()["constraints"] = verdicts;
    for (RunWarning& w : MetricWarnings("variant `" + v.name + "`", v.metrics, v.study.config))
      warnings.push_back(std::move(w));
    diverged += v.run.outcome.diverged;
  }
  for (RunWarning& w : DivergedWarnings(diverged, static_cast<long>(variants.size()), "variants"))
    warnings.push_back(std::move(w));
  nlohmann::json constraint_list = nlohmann::json::array();
  for (const MetricConstraint& c : constraints)
    constraint_list.push_back({{"metric", c.metric.name}, {"max", c.max}, {"label", ConstraintLabel(c)}});
  nlohmann::json summary{{"kind", "compare"},
                         {"baseline", variants[baseline].name},
                         {"first_mode_hz", mode_hz},
                         {"psd_resolution_hz", study.config.controller.rate /
                                                   static_cast<double>(std::min<long>(study.config.SampleCount() + 1,
                                                                                      study.psd.max_segment))},
                         {"psd_signal", column},
                         {"variants", list},
                         {"constraints", constraint_list},
                         {"warnings", WarningsJson(warnings)},
                         {"metric_units", MetricUnitsJson()}};
  if (study.document.contains("reproduction"))
    summary["reproduction"] = RunReproduction(study, ctx, summary);
  return summary;
}

}  // namespace afcis
