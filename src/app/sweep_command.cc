#include "app/sweep_command.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "engine/study_point.h"
#include "results/atomic_file.h"
#include "road/road.h"
#include "results/gnuplot.h"
#include "parallel/mpi_farm.h"
#include "results/progress.h"
#include "results/report_table.h"
#include "study/study_error.h"
#include "study/study_keys.h"
#include "results/summary_json.h"
#include "results/run_warnings.h"
#include "results/sweep_plot.h"
#include "parallel/wire_format.h"
#include "objectives/simulate_metrics.h"
#include "base/bounded_input.h"
#include "base/parallel_for.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A work item names its points as runs of consecutive indices, [b0, e0, b1, e1,
// ...] (half-open): a few longs per chunk whatever its size; the rank that
// computes it generates the coordinates (DesignGenerator, the same on every rank).
SweepChunk ChunkOf(const DesignGenerator& design, const std::vector<long>& item) {
  SweepChunk chunk;
  for (std::size_t k = 0; k + 1 < item.size(); k += 2)
    design.ForEach(item[k], item[k + 1], [&](long i, const std::vector<double>& u) {
      chunk.index.push_back(i);
      chunk.u.push_back(u);
    });
  return chunk;
}

// The points a run has still to compute and its work items, never listed one by
// one: the gaps between the stored points as index runs, and per run the number
// of missing points before it. Item c holds missing points c * chunk .. (c + 1) *
// chunk - 1 in index order, so a fresh run's items are [c * chunk, (c + 1) * chunk).
class MissingPoints {
 public:
  MissingPoints(long n, const std::vector<long>& stored, long chunk) : chunk_(chunk) {
    long next = 0;  // first index not yet placed in a run or known stored
    for (long s : stored) {  // ascending (Catalog::PointIndices)
      if (s < next || s >= n) continue;
      if (s > next) AddRun(next, s);
      next = s + 1;
    }
    if (next < n) AddRun(next, n);
  }
  long count() const { return missing_; }
  long chunks() const { return (missing_ + chunk_ - 1) / chunk_; }

  std::vector<long> Item(long c) const {
    long first = c * chunk_;  // rank among the missing points
    const long last = std::min(missing_, first + chunk_);
    auto r = std::upper_bound(before_.begin(), before_.end(), first) - before_.begin() - 1;
    std::vector<long> item;
    for (; first < last; ++r) {
      const long begin = runs_[r].first + (first - before_[r]);
      const long end = std::min(runs_[r].second, begin + (last - first));
      item.insert(item.end(), {begin, end});
      first += end - begin;
    }
    return item;
  }

 private:
  void AddRun(long begin, long end) {
    runs_.emplace_back(begin, end);
    before_.push_back(missing_);
    missing_ += end - begin;
  }
  long chunk_;
  long missing_ = 0;
  std::vector<std::pair<long, long>> runs_;
  std::vector<long> before_;
};

// Items per call of an MPI farm: the farm takes a list, the sweep hands it out
// in waves so that the list stays small (~1 MB) and Ctrl-C is seen between waves.
constexpr long kFarmWave = 16384;

void RunChunks(const RunContext& ctx, const MissingPoints& missing,
               const std::function<std::vector<EvaluationRow>(const std::vector<long>&)>& compute,
               const std::function<void(std::vector<EvaluationRow>)>& store) {
  if (ctx.farm) {
    for (long first = 0; first < missing.chunks() && !ctx.Interrupted(); first += kFarmWave) {
      std::vector<std::vector<long>> items;
      for (long c = first; c < std::min(missing.chunks(), first + kFarmWave); ++c) items.push_back(missing.Item(c));
      ctx.farm(items, [&](const std::string& reply) { store(DecodeRows(reply)); });
    }
    return;
  }
  std::mutex mutex;
  ParallelFor(missing.chunks(), ctx.jobs, [&](long c) {
    if (ctx.Interrupted()) return;
    std::vector<EvaluationRow> rows = compute(missing.Item(c));
    std::lock_guard lock(mutex);
    store(std::move(rows));
  });
}

std::string Csv(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The quantity the summary ranks and the plots colour: the objective if one is
// configured, else the first recorded metric.
std::string RankedName(const SweepSpec& spec) {
  return spec.objective ? "objective" : std::string(spec.metrics.front().name);
}

double Ranked(const SweepSpec& spec, const EvaluationRow& row) {
  if (spec.objective) return row.objective;
  const json m = json::parse(row.metrics);
  return m.value(std::string(spec.metrics.front().name), std::nan(""));
}

// The unit of the ranked quantity: the objective is a number, a metric has its own.
std::string RankedUnit(const SweepSpec& spec) {
  return spec.objective ? "-" : std::string(spec.metrics.front().unit);
}

EvaluationRow RowOf(const SweepSpec& spec, const std::vector<double>& u, long index, const Metrics& metrics,
                    const SimulationOutcome& outcome, double objective, bool feasible) {
  json m = json::object();
  for (const MetricInfo& info : spec.metrics) m[std::string(info.name)] = metrics.*info.member;
  if (outcome.diverged) {
    m["divergence_time_s"] = outcome.divergence_time;
    m["divergence_reason"] = FaultName(outcome.fault);
  }
  return {index, 0, PointParametersJson(spec.variables, u), objective, feasible, outcome.diverged, m.dump()};
}

// Whether the sweep leaves every point's passive baseline as the study's: the
// passive car runs without controller and shaper (composite_objective.cc), so
// gains, M', force gain, controller type and shaper keys do not reach it.
bool PassiveBaselineShared(const SweepSpec& spec) {
  return std::all_of(spec.variables.begin(), spec.variables.end(), [](const SweepVariable& v) {
    return v.path.rfind("shaper.", 0) == 0 || v.path == "controller.kp" || v.path == "controller.kd" ||
           v.path == "controller.mass_estimate" || v.path == "controller.force_gain" ||
           v.path == "controller.type";
  });
}

// [{path, unit}] in the study's order, for the report's columns.
json VariablesJson(const SweepSpec& spec) {
  json list = json::array();
  for (const SweepVariable& v : spec.variables) {
    const KeySpec* key = FindKey(v.path);
    list.push_back({{"path", v.path}, {"unit", v.choices.empty() && key ? std::string(key->unit) : std::string()}});
  }
  return list;
}

bool RoadVaries(const SweepSpec& spec) {
  return std::any_of(spec.variables.begin(), spec.variables.end(),
                     [](const SweepVariable& v) { return KeyChangesSimulationRoad(v.path); });
}

// What is wrong with the configuration of the point u, if anything: a relation
// between keys, or a derived design value out of range at the point.
std::optional<std::string> PointProblem(const Study& study, const SweepSpec& spec, const std::vector<double>& u) {
  try {
    const auto conflict =
        FindKeyConflict(ConfigAtPoint(study, SweepPoint(spec.variables, u, study.config.road.type)), study.psd);
    if (!conflict) return std::nullopt;
    return conflict->key + " = " + FormatNumber(conflict->value) + ": " + conflict->requirement;
  } catch (const DesignError& e) {
    return std::string(e.what());
  }
}

// Refuses bad points before running any (Nyquist, bands): bad input, not a
// failed run. Walks the design in blocks on the run's threads without keeping
// its points (~1.2 us a point on one thread, most of it the key
// lookups) and names the lowest bad index, whatever the thread count. Ctrl-C
// stops the walk: the run then computes nothing and ends interrupted.
void CheckSweepPoints(const Study& study, const SweepSpec& spec, const DesignGenerator& design,
                      const RunContext& ctx) {
  constexpr long kBlock = 65536;
  const long n = design.size();
  std::atomic<long> first_bad{n};
  ParallelFor((n + kBlock - 1) / kBlock, ctx.jobs, [&](long b) {
    if (ctx.Interrupted() || b * kBlock > first_bad.load()) return;
    bool found = false;
    design.ForEach(b * kBlock, std::min(n, (b + 1) * kBlock), [&](long i, const std::vector<double>& u) {
      if (found || !PointProblem(study, spec, u)) return;
      found = true;
      for (long seen = first_bad.load(); i < seen && !first_bad.compare_exchange_weak(seen, i);) {}
    });
  });
  if (first_bad.load() == n) return;
  const long i = first_bad.load();
  const std::vector<double> u = design.Point(i);
  throw StudyError(study.source.string() + ": sweep point " + std::to_string(i) + " " +
                   PointParametersJson(spec.variables, u) + ": " + *PointProblem(study, spec, u));
}

}  // namespace

std::vector<EvaluationRow> EvaluateSweepChunk(const Study& study, const SweepSpec& spec,
                                              const std::vector<std::vector<double>>& points,
                                              const std::vector<long>& chunk) {
  SweepChunk own{chunk, {}};
  for (long i : chunk) own.u.push_back(points.at(i));
  return EvaluateSweepChunk(study, spec, own);
}

std::vector<EvaluationRow> EvaluateSweepChunk(const Study& study, const SweepSpec& spec, const SweepChunk& points) {
  const std::vector<long>& chunk = points.index;
  std::vector<SimulationConfig> configs;
  for (const std::vector<double>& u : points.u)
    configs.push_back(ConfigAtPoint(study, SweepPoint(spec.variables, u, study.config.road.type)));
  std::vector<EvaluationRow> rows;
  // Points that leave the passive baseline alone share one objective (one passive
  // simulation per chunk); a point that changes it gets its own.
  std::optional<CompositeObjective> shared;
  if (spec.objective && PassiveBaselineShared(spec))
    shared.emplace(*spec.objective, std::vector<Scenario>{{"point", study.config}}, study.psd);
  if (spec.objective && !shared) {
    for (std::size_t k = 0; k < chunk.size(); ++k) {
      const CompositeObjective own(*spec.objective, {{"point", configs[k]}}, study.psd);
      const Evaluation e = own.Evaluate({configs[k]});
      rows.push_back(RowOf(spec, points.u[k], chunk[k], e.scenarios[0].metrics, e.scenarios[0].outcome,
                           e.objective, e.feasible));
    }
    return rows;
  }
  // On one road, neighbours advance together in the batched kernel.
  std::vector<MetricRun> runs;
  if (RoadVaries(spec)) {
    for (const SimulationConfig& c : configs) runs.push_back(SimulateMetrics(c, study.psd));
  } else {
    std::vector<ImpulseSequence> shapers;
    for (const SimulationConfig& c : configs) shapers.push_back(DesignShaper(c.shaper));
    runs = SimulateMetricsBatched(configs, study.psd, MakeSimulationRoad(study.config), shapers);
  }
  for (std::size_t k = 0; k < chunk.size(); ++k) {
    if (shared) {
      const Evaluation e = shared->Score({{runs[k].metrics, runs[k].outcome}});
      rows.push_back(RowOf(spec, points.u[k], chunk[k], runs[k].metrics, runs[k].outcome, e.objective,
                           e.feasible));
    } else {
      rows.push_back(RowOf(spec, points.u[k], chunk[k], runs[k].metrics, runs[k].outcome, std::nan(""),
                           !runs[k].outcome.diverged));
    }
  }
  return rows;
}

json RunSweep(const Study& study, const RunContext& ctx, Catalog& catalog, long run) {
  SweepSpec spec = ReadSweepSpec(study);
  if (ctx.seed) spec.design.seed = *ctx.seed;
  const DesignGenerator design(spec.design, spec.variables);
  const long n = design.size();
  CheckSweepPoints(study, spec, design, ctx);

  // The catalogue is data someone may have edited: a stored point outside the
  // design is refused, not adopted.
  const std::vector<long> stored = catalog.PointIndices(run);
  for (long idx : stored)
    if (idx < 0 || idx >= n)
      throw StudyError("--resume: results catalogue run #" + std::to_string(run) + " holds sweep point " +
                       std::to_string(idx) + ", outside the design's points 0 to " + std::to_string(n - 1) +
                       " (an edited catalogue?): not resumed");
  const MissingPoints missing(n, stored, spec.chunk);
  Progress progress("sweep " + study.meta.name, missing.count(), ctx.quiet, ctx.interrupted);
  long finished = 0;
  const auto start = std::chrono::steady_clock::now();
  auto compute = [&](const std::vector<long>& item) { return EvaluateSweepChunk(study, spec, ChunkOf(design, item)); };
  auto store = [&](std::vector<EvaluationRow> rows) {
    catalog.AddEvaluations(run, rows);
    finished += static_cast<long>(rows.size());
    progress.Update(finished);
  };
  RunChunks(ctx, missing, compute, store);
  progress.Finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Everything below reads the catalogue: a resumed run reports all its points.
  std::vector<EvaluationRow> rows = catalog.Evaluations(run);
  const fs::path dir = ctx.run_dir;
  std::ostringstream csv;
  csv << "point";
  for (const SweepVariable& v : spec.variables) csv << "," << v.path;
  for (const MetricInfo& m : spec.metrics) csv << "," << m.name;
  if (spec.objective) csv << ",objective";
  csv << ",feasible,diverged\n";
  long diverged = 0;
  const EvaluationRow* best = nullptr;
  const EvaluationRow* worst = nullptr;
  for (const EvaluationRow& r : rows) {
    const json p = ParseBoundedJson(r.parameters), m = ParseBoundedJson(r.metrics);
    if (!p.is_object() || !m.is_object())
      throw StudyError("results catalogue run #" + std::to_string(run) + ", sweep point " + std::to_string(r.idx) +
                       ": its parameters or metrics are not a JSON object (an edited or corrupt catalogue row)");
    csv << r.idx;
    for (const SweepVariable& v : spec.variables) {
      const json& x = p[v.path];
      csv << "," << (x.is_string() ? x.get<std::string>() : Csv(x.get<double>()));
    }
    for (const MetricInfo& info : spec.metrics) csv << "," << Csv(m.value(std::string(info.name), std::nan("")));
    if (spec.objective) csv << "," << Csv(r.objective);
    csv << "," << r.feasible << "," << r.diverged << "\n";
    diverged += r.diverged;
    const double q = Ranked(spec, r);
    if (!r.feasible || std::isnan(q)) continue;
    if (!best || q < Ranked(spec, *best)) best = &r;
    if (!worst || q > Ranked(spec, *worst)) worst = &r;
  }
  WriteFileAtomically(dir / "points.csv", csv.str());
  const bool complete = static_cast<long>(rows.size()) == n;
  if (complete && n > 0) PlotSweep(dir, study.meta.name, spec, RankedName(spec), RankedUnit(spec));
  const SweepFeasibility feasibility = SweepFeasibilityOf(spec, rows);

  auto point_json = [&](const EvaluationRow* r) -> json {
    if (!r) return nullptr;
    return {{"point", r->idx}, {"parameters", json::parse(r->parameters)}, {"metrics", json::parse(r->metrics)},
            {"objective", std::isnan(r->objective) ? json(nullptr) : json(r->objective)}};
  };
  const char* method_names[] = {"grid", "lhs", "sobol", "random"};
  json summary{{"kind", "sweep"},
               {"method", method_names[static_cast<int>(spec.design.method)]},
               {"points", n},
               {"points_stored", static_cast<long>(rows.size())},
               {"points_this_run", finished},
               {"diverged_points", diverged},
               {"feasible_points", feasibility.feasible},
               {"infeasible_points", feasibility.infeasible},
               {"infeasible_ranges", feasibility.infeasible_ranges},
               {"warnings", WarningsJson(DivergedWarnings(diverged, static_cast<long>(rows.size()), "points"))},
               {"complete", complete},
               {"ranked_by", RankedName(spec)},
               {"ranked_unit", RankedUnit(spec)},
               {"variables", VariablesJson(spec)},
               {"feasible_rule", spec.objective ? "every constraint holds, no divergence" : "no divergence"},
               {"road", RoadVaries(spec) ? std::string("The road varies with the points (see the parameters).")
                                         : "Every point on the study's road (" +
                                               std::string(RoadTypeName(study.config.road.type)) + ")."},
               {"best", point_json(best)},
               {"worst", point_json(worst)},
               {"sweep_time_s", seconds},
               {"points_per_second", seconds > 0 ? finished / seconds : 0.0},
               {"metric_units", MetricUnitsJson()}};

  return summary;
}

void RunSweepWorker(const Study& study, std::optional<std::uint64_t> seed) {
  SweepSpec spec = ReadSweepSpec(study);
  if (seed) spec.design.seed = *seed;
  const DesignGenerator design(spec.design, spec.variables);
  ServeMpiFarm([&](const std::vector<long>& item) {
    return EncodeRows(EvaluateSweepChunk(study, spec, ChunkOf(design, item)));
  });
}

}  // namespace afcis
