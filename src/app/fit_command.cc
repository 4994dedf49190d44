#include "app/fit_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "base/number_text.h"
#include "results/atomic_file.h"
#include "results/fit_report.h"
#include "results/plot_spec.h"
#include "results/report_table.h"
#include "engine/fit_spec.h"
#include "study/study_keys.h"

namespace afcis {
namespace {

// Plot data and script, then the plot (a missing gnuplot costs the PNG, not the fit).
bool WritePlot(const Study& study, const FitSpec& spec, const HydraulicFitProblem& problem,
               const HydraulicFitResult& result, const std::filesystem::path& run_dir) {
  std::vector<FitPlotPanel> panels;
  auto plot_data = [&](const char* set, const std::vector<ReferenceTrace>& traces,
                       const std::vector<TraceFit>& fits) {
    for (std::size_t i = 0; i < traces.size(); ++i) {
      const std::string csv = std::string(set) + "_trace_" + std::to_string(i) + ".csv";
      WriteFileAtomically(run_dir / csv, FitPlotDataCsv(traces[i], fits[i]));
      for (std::size_t s = 0; s < traces[i].signals.size(); ++s) {
        const SignalFit& f = fits[i].signals[s];
        panels.push_back({csv, std::string(set) + ": " + traces[i].label,
                          std::string(TraceColumnName(f.column)),
                          !fits[i].diverged && f.rms_error > 1e-9 * f.rms_measured});
      }
    }
  };
  plot_data("fit", problem.traces, result.fit_traces);
  plot_data("holdout", problem.holdout, result.holdout_traces);
  return DrawPlot(run_dir,
                  FitPlot(study.meta.name + ": measured vs fitted (" + FitModeName(spec.mode) + " mode)", panels));
}

void LogResult(const HydraulicFitResult& result, const std::vector<std::string>& warnings) {
  std::string line = "fit: " + result.termination + " after " +
                     std::to_string(result.iterations) + " iterations, " +
                     Sig(result.solve_time_s, 3) + " s:";
  for (const FittedParameter& p : result.parameters)
    line.append(" ")
        .append(HydraulicParameterName(p.parameter))
        .append(" = ")
        .append(Sig(p.value, 6))
        .append(" +- ")
        .append(Sig(p.sigma, 2))
        .append(";");
  std::fprintf(stderr, "%s\n", line.c_str());
  for (const std::string& w : warnings) std::fprintf(stderr, "fit: warning: %s\n", w.c_str());
}

}  // namespace

nlohmann::json RunFit(const Study& study, const RunContext& ctx) {
  const auto wall_start = std::chrono::steady_clock::now();
  const FitSpec spec = ReadFitSpec(study);

  HydraulicFitProblem problem;
  problem.mode = spec.mode;
  problem.start = study.config.actuator;
  problem.fitted = spec.parameters;
  for (HydraulicParameter p : spec.parameters) {
    const double start = ParameterValue(problem.start, p);
    const KeySpec* key = FindKey(std::string("actuator.") + HydraulicParameterName(p));
    problem.lower.push_back(start * spec.lower_factor);
    problem.upper.push_back(std::min(start * spec.upper_factor, key ? key->upper : KeySpec::kInf));
  }
  FitTraces loaded = LoadFitTraces(study, spec);
  problem.traces = std::move(loaded.traces);
  problem.holdout = std::move(loaded.holdout);
  problem.substeps = spec.substeps;
  problem.loss = spec.loss;
  problem.loss_scale = spec.loss_scale;
  problem.jacobian = spec.jacobian;
  problem.max_iterations = spec.max_iterations;
  problem.num_threads = std::max(1, ctx.jobs);
  problem.stop = [&ctx] { return ctx.Interrupted(); };
  if (!ctx.quiet)
    problem.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };

  PrepareOutputDirectory(ctx.run_dir);
  const HydraulicFitResult result = FitHydraulics(problem);
  std::vector<std::string> warnings = loaded.warnings;
  warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());

  const bool plotted = WritePlot(study, spec, problem, result, ctx.run_dir);
  if (!plotted) warnings.push_back("no fit.png: gnuplot failed (the script fit.gp is kept)");
  WriteFileAtomically(ctx.run_dir / "fitted_actuator.toml",
                      FittedActuatorToml(study, spec, result));
  nlohmann::json summary = FitSummaryJson(study, spec, problem.start, result, warnings, plotted);
  summary["wall_time_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  // A fit folder is complete without `afcis run` (which rewrites both with the
  // common keys added; the report reads only the fit's own).
  const std::string summary_text = summary.dump(2) + "\n";
  WriteFileAtomically(ctx.run_dir / "summary.json", summary_text);
  WriteFileAtomically(ctx.run_dir / "report.md", FitReportMarkdown(nlohmann::json::parse(summary_text)));
  if (!ctx.quiet) LogResult(result, warnings);
  return summary;
}

}  // namespace afcis
