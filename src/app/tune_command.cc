#include "app/tune_command.h"

#include "engine/tune_problem.h"
#include "app/tune_resume.h"

#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>
#include <tuple>
#include <sstream>

#include "results/atomic_file.h"
#include "study/resolved_study.h"
#include "results/gnuplot.h"
#include "parallel/mpi_farm.h"
#include "results/progress.h"
#include "results/report_table.h"
#include "app/simulate_command.h"
#include "study/study_keys.h"
#include "results/summary_json.h"
#include "engine/tune_spec.h"
#include "results/tune_report.h"
#include "results/controller_json.h"
#include "results/run_warnings.h"
#include "results/tune_rows.h"
#include "parallel/wire_format.h"

namespace afcis {

namespace fs = std::filesystem;

namespace {

// Every scenario as two simulate studies, scenarios/<name>/initial.toml and
// tuned.toml, and their outputs beside them: the numbers the report gives.
std::vector<ScenarioResult> SimulateScenarios(const Study& study, const TuneSpec& spec,
                                              const std::vector<double>& best,
                                              const std::vector<double>& initial, const fs::path& dir) {
  std::vector<ScenarioResult> out;
  std::set<std::string> used;
  for (std::size_t i = 0; i < spec.scenarios.size(); ++i) {
    const NamedStudy& s = spec.scenarios[i];
    std::string sub = ScenarioDir(s.name);
    if (!used.insert(sub).second) used.insert(sub += "-" + std::to_string(i));
    fs::create_directories(dir / sub);
    ScenarioResult r{s.name, s.overrides, sub, RoadTypeName(s.study.config.road.type), {}, {}};
    for (const auto& [label, x, metrics] :
         {std::tuple{"initial", &initial, &r.initial}, std::tuple{"tuned", &best, &r.tuned}}) {
      const Study one = TunedStudy(study, spec, *x, &s.study);
      WriteFileAtomically(dir / sub / (std::string(label) + ".toml"), ResolvedStudyToml(one));
      *metrics = RunSimulate(one, dir / sub / label).metrics;
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<RunWarning> TuneWarnings(const Study& study, const TuneReportInputs& in,
                                     std::size_t evaluations) {
  std::vector<RunWarning> w = BoundWarnings(in.spec.variables, in.result.best_x);
  for (std::size_t i = 0; i < in.scenarios.size(); ++i) {
    const Study one = TunedStudy(study, in.spec, in.result.best_x, &in.spec.scenarios[i].study);
    for (RunWarning& m : MetricWarnings("tuned, scenario `" + in.scenarios[i].name + "`", in.scenarios[i].tuned,
                                        one.config))
      w.push_back(std::move(m));
  }
  for (RunWarning& d : DivergedWarnings(in.diverged, static_cast<long>(evaluations), "evaluations"))
    w.push_back(std::move(d));
  for (const std::string& text : in.objective.warnings()) w.push_back({"objective_term", text});
  return w;
}

}  // namespace

void RunTuneWorker(const Study& study, std::optional<std::uint64_t> seed) {
  const TuneProblem tune(study, seed, 1);
  ServeMpiFarm([&](const std::vector<long>& item) {
    return EncodeStartRun(RunStart(tune.problem, tune.spec.variables, tune.spec.search,
                                   static_cast<int>(item.at(0))));
  });
}

nlohmann::json RunTune(const Study& study, const RunContext& ctx, Catalog& catalog, long run) {
  const TuneProblem tune(study, ctx.seed, ctx.jobs);
  const TuneSpec& spec = tune.spec;
  const CompositeObjective& objective = tune.objective;

  // The budget still open: a start that ends before max_evals gives back the rest (the ETA's total).
  long budget = spec.search.max_evals * spec.search.starts;
  Progress progress("tune " + study.meta.name, budget, ctx.quiet, ctx.interrupted);
  // A resumed run: the starts retrace their stored evaluations (tune_resume.h).
  const TuneRecall recall(spec.variables, tune.problem.constraint_count, catalog.Evaluations(run));
  const SearchProblem problem = recall.Recalling(tune.problem);
  std::mutex mutex;
  std::vector<EvaluationRow> pending;
  long done = 0, diverged = 0;
  double best = std::nan("");
  auto flush = [&] {
    catalog.AddEvaluations(run, pending);
    pending.clear();
  };
  auto on_evaluation = [&](const EvaluationRecord& e) {
    std::lock_guard lock(mutex);
    ++done;
    diverged += e.value.diverged;
    if (e.feasible && !(e.value.objective >= best)) best = e.value.objective;
    // Stored ones are not stored again (those an MPI worker made again included).
    if (!e.recalled && e.index >= recall.Stored(e.start)) pending.push_back(TuneRow(spec.variables, e));
    if (pending.size() >= 64) flush();
    progress.Update(done, best);
  };
  auto on_start_done = [&](const StartRun& r) {
    std::lock_guard lock(mutex);
    // A start stopped by Ctrl-C gives back nothing: the last line says how far it got.
    if (!ctx.Interrupted()) budget -= std::max(0L, spec.search.max_evals - static_cast<long>(r.history.size()));
    progress.Update(done, best, budget);
  };
  const auto start = std::chrono::steady_clock::now();
  StartRunner runner;
  if (ctx.farm) {
    // Other ranks run the starts; their evaluations reach the catalogue here.
    // A resumed run rebuilds its finished starts here and hands out the others
    // (which a worker runs whole again: it has no catalogue to recall from).
    runner = [&](int starts) {
      std::vector<std::vector<long>> items;
      std::vector<StartRun> runs;
      for (int s = 0; s < starts; ++s) {
        if (std::optional<StartRun> replayed = ReplayStart(tune.problem, spec.variables, spec.search, s, recall)) {
          runs.push_back(std::move(*replayed));
          for (const EvaluationRecord& e : runs.back().history) on_evaluation(e);
          on_start_done(runs.back());
        } else {
          items.push_back({s});
        }
      }
      if (items.empty()) return runs;
      ctx.farm(items, [&](const std::string& reply) {
        runs.push_back(DecodeStartRun(reply));
        for (const EvaluationRecord& e : runs.back().history) on_evaluation(e);
        on_start_done(runs.back());
      });
      return runs;
    };
  }
  const SearchResult result =
      Search(problem, spec.variables, spec.search, ctx.interrupted, on_evaluation, runner, on_start_done);
  flush();
  progress.Finish();
  const double search_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const fs::path dir = ctx.run_dir;
  WriteFileAtomically(dir / "history.csv", TuneHistoryCsv(spec, result));
  PlotHistory(dir, "history", study.meta.name + ": objective per evaluation", "history.csv",
              "evaluation", "objective");

  std::vector<double> x_initial;
  for (const SearchVariable& v : spec.variables) x_initial.push_back(v.initial);
  const Study tuned = TunedStudy(study, spec, result.best_x);
  const Study initial = TunedStudy(study, spec, x_initial);
  WriteFileAtomically(dir / "tuned.toml", ResolvedStudyToml(tuned));
  const SimulateResult tuned_run = RunSimulate(tuned, dir / "tuned");
  const SimulateResult initial_run = RunSimulate(initial, dir / "initial");
  const nlohmann::json controller_tuned = ControllerJson(tuned.config);
  WriteFileAtomically(dir / "tuned" / "controller.json", controller_tuned.dump(2) + "\n");

  TuneReportInputs report{spec, result, objective, search_time, diverged, initial_run.metrics, tuned_run.metrics};
  report.restored = recall.Total();
  report.study_road = RoadTypeName(study.config.road.type);
  report.scenarios_given = static_cast<bool>(study.document.at_path("objective.scenarios"));
  report.scenarios = SimulateScenarios(study, spec, result.best_x, x_initial, dir);
  report.controller_initial = ControllerJson(initial.config);
  report.controller_tuned = controller_tuned;
  report.warnings = TuneWarnings(study, report, result.history.size());
  return TuneSummaryJson(report);
}

}  // namespace afcis
