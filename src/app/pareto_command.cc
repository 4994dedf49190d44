#include "app/pareto_command.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>

#include "engine/pareto_problem.h"
#include "base/parallel_for.h"
#include "parallel/mpi_farm.h"
#include "parallel/pareto_wire.h"
#include "parallel/wire_format.h"
#include "results/atomic_file.h"
#include "results/pareto_plot.h"
#include "results/pareto_report.h"
#include "results/pareto_rows.h"
#include "study/resolved_study.h"
#include "results/progress.h"
#include "tuners/pareto_front.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

long UnitOf(const ParetoTask& task) {
  return std::visit([](const auto& t) { return t.unit; }, task);
}

MooUnit RunTask(const ParetoSpec& spec, const MooProblem& problem, const ParetoTask& task, int jobs,
                const std::atomic<bool>* interrupted) {
  if (const auto* e = std::get_if<EpsilonTask>(&task))
    return RunEpsilonTask(problem, spec.tune.variables, spec.tune.search, *e, interrupted);
  return RunIslandTask(problem, spec.tune.variables, spec.population, std::get<IslandTask>(task), jobs, interrupted);
}

std::vector<EvaluationRow> UnitRows(const ParetoSpec& spec, const MooUnit& unit) {
  std::vector<EvaluationRow> rows;
  for (std::size_t i = 0; i < unit.evaluations.size(); ++i)
    rows.push_back(ParetoRow(spec.tune.variables, unit.unit, static_cast<long>(i), unit.evaluations[i]));
  return rows;
}

// Where a wave of units runs: a unit already in the catalogue is replayed from
// it, the others are computed on threads here or on the other ranks, and each
// finished one is committed as one transaction.
class UnitScheduler {
 public:
  UnitScheduler(const ParetoProblem& pp, const RunContext& ctx, Catalog& catalog, long run, Progress& progress)
      : pp_(pp), ctx_(ctx), catalog_(catalog), run_(run), progress_(progress) {
    for (const EvaluationRow& row : catalog.Evaluations(run))
      stored_[row.start].push_back(ParetoEvaluationOf(pp.spec.tune.variables, row));
  }

  std::vector<MooUnit> Run(const std::vector<ParetoTask>& tasks) {
    std::vector<MooUnit> units(tasks.size());
    std::vector<std::size_t> missing;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const auto stored = stored_.find(UnitOf(tasks[i]));
      if (stored != stored_.end()) {
        units[i] = Replayed(tasks[i], std::move(stored->second));
        stored_.erase(stored);
      } else {
        missing.push_back(i);
      }
    }
    if (ctx_.Interrupted()) {
      for (std::size_t i : missing) units[i].unit = UnitOf(tasks[i]), units[i].interrupted = true;
    } else if (ctx_.farm) {
      RunOnRanks(tasks, missing, units);
    } else {
      const int jobs = std::max(1, ctx_.jobs / std::max<int>(1, static_cast<int>(missing.size())));
      ParallelFor(static_cast<long>(missing.size()), ctx_.jobs, [&](long m) {
        const std::size_t i = missing[m];
        MooUnit unit = RunTask(pp_.spec, pp_.problem, tasks[i], jobs, ctx_.interrupted);
        if (!unit.interrupted) Commit(UnitRows(pp_.spec, unit));
        units[i] = std::move(unit);
      });
    }
    count_ += static_cast<long>(tasks.size());
    return units;
  }

  long units() const { return count_; }

 private:
  // The unit rebuilt from its evaluations: the task run again against them.
  MooUnit Replayed(const ParetoTask& task, std::vector<MooEvaluation> evaluations) const {
    const Replay replay(pp_.problem, std::move(evaluations));
    MooUnit unit = RunTask(pp_.spec, replay.problem(), task, 1, nullptr);
    if (unit.interrupted || !replay.Complete())
      throw std::runtime_error("resume: unit " + std::to_string(UnitOf(task)) +
                               " in the catalogue is not this study's unit (its evaluations do not replay)");
    return unit;
  }

  void RunOnRanks(const std::vector<ParetoTask>& tasks, const std::vector<std::size_t>& missing,
                  std::vector<MooUnit>& units) {
    std::vector<std::vector<long>> items;
    std::map<long, std::size_t> index;
    for (std::size_t i : missing) {
      items.push_back(EncodeParetoTask(tasks[i]));
      index[UnitOf(tasks[i])] = i;
    }
    ctx_.farm(items, [&](const std::string& reply) {
      const std::vector<EvaluationRow> rows = DecodeRows(reply);
      if (rows.empty()) throw std::runtime_error("pareto: a worker rank sent a unit without evaluations");
      const std::size_t i = index.at(rows.front().start);
      Commit(rows);
      std::vector<MooEvaluation> evaluations;
      for (const EvaluationRow& row : rows) evaluations.push_back(ParetoEvaluationOf(pp_.spec.tune.variables, row));
      units[i] = Replayed(tasks[i], std::move(evaluations));
    });
  }

  void Commit(const std::vector<EvaluationRow>& rows) {
    catalog_.AddEvaluations(run_, rows);
    std::lock_guard lock(mutex_);
    done_ += static_cast<long>(rows.size());
    progress_.Update(done_);
  }

  const ParetoProblem& pp_;
  const RunContext& ctx_;
  Catalog& catalog_;
  long run_;
  Progress& progress_;
  std::map<long, std::vector<MooEvaluation>> stored_;
  std::mutex mutex_;
  long done_ = 0;
  long count_ = 0;
};

long Budget(const ParetoSpec& spec) {
  if (spec.method != ParetoMethod::kEpsilon)
    return static_cast<long>(spec.population.islands) * spec.population.population * (spec.population.generations + 1);
  return EpsilonEvaluationBound(static_cast<int>(spec.objectives.size()), spec.points, spec.tune.search);
}

// Runs the method; true if it was interrupted.
bool RunMethod(const ParetoProblem& pp, UnitScheduler& scheduler) {
  const ParetoSpec& spec = pp.spec;
  if (spec.method == ParetoMethod::kEpsilon) {
    return RunEpsilonConstraint(pp.problem, spec.tune.search, spec.points, [&](const std::vector<EpsilonTask>& tasks) {
             return scheduler.Run(std::vector<ParetoTask>(tasks.begin(), tasks.end()));
           }).interrupted;
  }
  return RunIslands(pp.problem, spec.population, [&](const std::vector<IslandTask>& tasks) {
           return scheduler.Run(std::vector<ParetoTask>(tasks.begin(), tasks.end()));
         }).interrupted;
}

// The front: non-dominated feasible records, by the first objective (then the others, then the record).
std::vector<std::size_t> FrontOf(const std::vector<ParetoRecord>& records) {
  std::vector<std::size_t> feasible;
  std::vector<std::vector<double>> points;
  for (std::size_t r = 0; r < records.size(); ++r) {
    if (!records[r].evaluation.value.Feasible()) continue;
    feasible.push_back(r);
    points.push_back(records[r].evaluation.value.objectives);
  }
  std::vector<std::size_t> front;
  for (std::size_t i : NonDominated(points)) front.push_back(feasible[i]);
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
    const auto& fa = records[a].evaluation.value.objectives;
    const auto& fb = records[b].evaluation.value.objectives;
    return fa != fb ? fa < fb : a < b;
  });
  return front;
}

void WriteFrontStudies(const fs::path& dir, const Study& study, const ParetoReportInputs& in, int jobs) {
  fs::remove_all(dir / "front");
  fs::create_directories(dir / "front");
  ParallelFor(static_cast<long>(in.front.size()), jobs, [&](long p) {
    WriteFileAtomically(dir / FrontPointFile(p, in.front.size()),
                        ResolvedStudyToml(ParetoPointStudy(study, in.spec, in.records[in.front[p]].evaluation.x)));
  });
  if (in.knee)
    WriteFileAtomically(dir / "knee.toml",
                        ResolvedStudyToml(ParetoPointStudy(study, in.spec, in.records[in.front[*in.knee]].evaluation.x)));
}

}  // namespace

json RunPareto(const Study& study, const RunContext& ctx, Catalog& catalog, long run) {
  const ParetoProblem pp(study, ctx.seed);
  Progress progress("pareto " + study.meta.name, Budget(pp.spec), ctx.quiet, ctx.interrupted);
  UnitScheduler scheduler(pp, ctx, catalog, run, progress);
  const auto start = std::chrono::steady_clock::now();
  const bool interrupted = RunMethod(pp, scheduler);
  progress.Finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Everything below reads the catalogue: a resumed run reports all its evaluations.
  ParetoReportInputs in{study, pp.spec, {}, {}, std::nullopt, pp.Reference(), pp.PassiveObjectives(), 0,
                        scheduler.units(), seconds, interrupted, pp.Warnings()};
  for (const EvaluationRow& row : catalog.Evaluations(run))
    in.records.push_back({row.start, row.idx, ParetoEvaluationOf(pp.spec.tune.variables, row)});
  in.front = FrontOf(in.records);
  std::vector<std::vector<double>> front_points;
  for (std::size_t r : in.front) front_points.push_back(in.records[r].evaluation.value.objectives);
  if (!front_points.empty()) in.knee = Knee(front_points);
  in.hypervolume = Hypervolume(front_points, in.reference);

  const fs::path dir = ctx.run_dir;
  WriteFileAtomically(dir / "history.csv", ParetoHistoryCsv(in));
  WriteFileAtomically(dir / "front.csv", ParetoFrontCsv(in));
  WriteFrontStudies(dir, study, in, ctx.jobs);
  PlotParetoFront(dir, in);
  return ParetoSummaryJson(in);
}

void RunParetoWorker(const Study& study, std::optional<std::uint64_t> seed) {
  const ParetoProblem pp(study, seed);
  ServeMpiFarm([&](const std::vector<long>& item) {
    const MooUnit unit = RunTask(pp.spec, pp.problem, DecodeParetoTask(item), 1, nullptr);
    return EncodeRows(UnitRows(pp.spec, unit));
  });
}

}  // namespace afcis
