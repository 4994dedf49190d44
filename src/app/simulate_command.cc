#include "app/simulate_command.h"

#include <chrono>
#include <sstream>

#include "results/atomic_file.h"
#include "results/controller_json.h"
#include "results/gnuplot.h"
#include "results/run_warnings.h"
#include "results/plot_manifest.h"
#include "study/resolved_study.h"
#include "sim/measurement_noise.h"
#include "results/summary_json.h"
#include "objectives/simulate_metrics.h"
#include "objectives/trace_metrics.h"

namespace afcis {

namespace {

std::vector<RunWarning> SimulateWarnings(const SimulateResult& r, const SimulationConfig& config) {
  std::vector<RunWarning> w = DivergedWarnings(r.outcome.diverged ? 1 : 0, 1, "simulations");
  if (!r.outcome.diverged)
    for (RunWarning& m : MetricWarnings("simulate", r.metrics, config)) w.push_back(std::move(m));
  return w;
}

}  // namespace

SimulateResult RunSimulate(const Study& study, const std::filesystem::path& out_dir,
                           const TraceNoise& noise) {
  PrepareOutputDirectory(out_dir);
  SimulationRun one = SimulateStudy(study);
  TraceResult& run = one.run;
  SimulateResult result;
  result.outcome = run.outcome;
  result.metrics = one.metrics;
  result.wall_time_s = one.wall_time_s;

  AddMeasurementNoise(run.trace, noise.fraction, noise.seed);
  std::ostringstream csv;
  WriteTraceCsv(run.trace, csv);
  WriteFileAtomically(out_dir / "traces.csv", csv.str());

  nlohmann::json summary{{"study", study.meta.name},
                         {"kind", "simulate"},
                         {"source", study.source.string()},
                         {"version", VersionJson()},
                         {"outcome", OutcomeJson(run.outcome)},
                         {"metrics", MetricsJson(result.metrics)},
                         {"metric_units", MetricUnitsJson()},
                         {"comfort", std::string(ComfortLabel(result.metrics.iso2631_wk_rms))},
                         {"wall_time_s", result.wall_time_s},
                         {"trace_noise", {{"fraction", noise.fraction}, {"seed", noise.seed}}},
                         {"controller", ControllerJson(study.config)},
                         {"warnings", WarningsJson(SimulateWarnings(result, study.config))},
                         {"configuration", ConfigurationJson(study)},
                         {"derived", study.derived}};
  WriteFileAtomically(out_dir / "study.toml", ResolvedStudyToml(study));
  PlotPaperSignals(out_dir, "signals", study.meta.name, {{study.meta.name, "traces.csv"}});
  summary["plots"] = PlotManifest(out_dir);
  WriteFileAtomically(out_dir / "summary.json", summary.dump(2) + "\n");
  result.summary = std::move(summary);
  return result;
}

}  // namespace afcis
