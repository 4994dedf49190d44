#include "engine/pareto_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/tune_problem.h"
#include "base/parallel_for.h"
#include "engine/study_point.h"
#include "objectives/simulate_metrics.h"
#include "sim/batch_simulator.h"

namespace afcis {
namespace {

ParetoSpec SpecWith(const Study& study, std::optional<std::uint64_t> seed) {
  ParetoSpec spec = ReadParetoSpec(study);
  if (seed) spec.tune.search.seed = spec.population.seed = *seed;
  return spec;
}

std::vector<CompositeObjective> ObjectivesOf(const ParetoSpec& spec, const PsdOptions& psd) {
  std::vector<Scenario> scenarios;
  for (const NamedStudy& s : spec.tune.scenarios) scenarios.push_back({s.name, s.study.config});
  std::vector<CompositeObjective> objectives;
  for (std::size_t j = 0; j < spec.objectives.size(); ++j) objectives.emplace_back(ObjectiveOf(spec, j), scenarios, psd);
  return objectives;
}

}  // namespace

ParetoProblem::ParetoProblem(const Study& base, std::optional<std::uint64_t> seed)
    : study(base), spec(SpecWith(study, seed)), objectives(ObjectivesOf(spec, study.psd)), psd_(study.psd) {
  for (const NamedStudy& s : spec.tune.scenarios) roads_.push_back(MakeSimulationRoad(s.study.config));
  road_varies_ = std::any_of(spec.tune.variables.begin(), spec.tune.variables.end(),
                             [](const SearchVariable& v) { return KeyChangesSimulationRoad(v.name); });
  problem.objective_count = static_cast<int>(spec.objectives.size());
  problem.constraint_count = static_cast<int>(spec.tune.objective.constraints.size());
  problem.evaluate = [this](const std::vector<std::vector<double>>& xs, int jobs) { return Evaluate(xs, jobs); };
}

std::vector<double> ParetoProblem::PassiveObjectives() const {
  std::vector<double> values;
  for (const CompositeObjective& o : objectives) values.push_back(o.Score(o.passive()).objective);
  return values;
}

std::vector<double> ParetoProblem::Reference() const {
  return spec.reference.empty() ? PassiveObjectives() : spec.reference;
}

std::vector<std::string> ParetoProblem::Warnings() const {
  std::vector<std::string> warnings;
  for (const CompositeObjective& o : objectives) warnings.insert(warnings.end(), o.warnings().begin(), o.warnings().end());
  return warnings;
}

MooValue ParetoProblem::ValueOf(const std::vector<ScenarioOutcome>& runs) const {
  MooValue v;
  for (std::size_t j = 0; j < objectives.size(); ++j) {
    const Evaluation e = objectives[j].Score(runs);
    v.objectives.push_back(e.objective);
    if (j == 0) {
      v.constraints = e.constraints;
      v.diverged = e.diverged_scenarios > 0;
    }
  }
  const bool max = spec.aggregate == Aggregate::kMax;
  v.extras.assign(kMetricTable.size(), max ? -std::numeric_limits<double>::infinity() : 0.0);
  double diverged_at = std::nan("");
  for (const ScenarioOutcome& s : runs) {
    for (std::size_t m = 0; m < kMetricTable.size(); ++m) {
      const double value = s.metrics.*kMetricTable[m].member;
      v.extras[m] = max ? std::max(v.extras[m], value) : v.extras[m] + value / runs.size();
    }
    if (s.outcome.diverged && std::isnan(diverged_at)) diverged_at = s.outcome.divergence_time;
  }
  v.extras.push_back(diverged_at);
  return v;
}

std::vector<MooValue> ParetoProblem::Evaluate(const std::vector<std::vector<double>>& xs, int jobs) const {
  const std::size_t n = xs.size(), scenarios = spec.tune.scenarios.size();
  // configs[s][i]: point i on scenario s.
  std::vector<std::vector<SimulationConfig>> configs(scenarios);
  // A point without a valid design runs the scenario's own configuration in its
  // lane (so the batches keep their shape) and is reported as not simulated.
  std::vector<bool> no_design(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<SimulationConfig> c;
    try {
      c = ScenarioConfigsAtPoint(study, spec.tune.scenarios, SearchPoint(spec.tune.variables, xs[i]));
    } catch (const DesignError&) {
      no_design[i] = true;
      for (const NamedStudy& s : spec.tune.scenarios) c.push_back(s.study.config);
    }
    for (std::size_t s = 0; s < scenarios; ++s) configs[s].push_back(std::move(c[s]));
  }
  std::vector<std::vector<ScenarioOutcome>> runs(n, std::vector<ScenarioOutcome>(scenarios));
  if (road_varies_) {
    ParallelFor(static_cast<long>(n * scenarios), jobs, [&](long item) {
      const std::size_t i = item / scenarios, s = item % scenarios;
      const MetricRun r = SimulateMetrics(configs[s][i], psd_);
      runs[i][s] = {r.metrics, r.outcome};
    });
  } else {
    const std::size_t chunks = (n + kBatchLanes8 - 1) / kBatchLanes8;
    ParallelFor(static_cast<long>(chunks * scenarios), jobs, [&](long item) {
      const std::size_t s = item / chunks, first = (item % chunks) * kBatchLanes8;
      const std::size_t count = std::min<std::size_t>(kBatchLanes8, n - first);
      const std::span<const SimulationConfig> lanes(configs[s].data() + first, count);
      std::vector<ImpulseSequence> shapers;
      for (const SimulationConfig& c : lanes) shapers.push_back(DesignShaper(c.shaper));
      const std::vector<MetricRun> r = SimulateMetricsBatched(lanes, psd_, roads_[s], shapers);
      for (std::size_t l = 0; l < count; ++l) runs[first + l][s] = {r[l].metrics, r[l].outcome};
    });
  }
  std::vector<MooValue> values;
  for (std::size_t i = 0; i < n; ++i) {
    if (no_design[i]) runs[i].assign(scenarios, {{}, NoDesignOutcome()});
    values.push_back(ValueOf(runs[i]));
  }
  return values;
}

Study ParetoPointStudy(const Study& study, const ParetoSpec& spec, const std::vector<double>& x) {
  return TunedStudy(study, spec.tune, x);
}

}  // namespace afcis
