#include "objectives/composite_objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "objectives/simulate_metrics.h"

namespace afcis {
namespace {

bool IsLevelDb(const MetricInfo& m) { return m.name == "mode_psd_db"; }

bool SharesScenarioRoad(const SimulationConfig& candidate, const SimulationConfig& scenario) {
  return candidate.road == scenario.road && StageGridOf(candidate) == StageGridOf(scenario) &&
         candidate.simulation.integrator == scenario.simulation.integrator;
}

bool UsesMetric(const ObjectiveSpec& spec, std::string_view name) {
  return std::any_of(spec.terms.begin(), spec.terms.end(), [&](const WeightedMetric& t) { return t.metric.name == name; }) ||
         std::any_of(spec.constraints.begin(), spec.constraints.end(),
                     [&](const MetricConstraint& c) { return c.metric.name == name; });
}

}  // namespace

CompositeObjective::CompositeObjective(ObjectiveSpec spec, std::vector<Scenario> scenarios,
                                       PsdOptions psd)
    : spec_(std::move(spec)), scenarios_(std::move(scenarios)), psd_(psd) {
  if (scenarios_.empty()) throw std::invalid_argument("objective: no scenario");
  for (const Scenario& s : scenarios_) {
    if (!IsTransientRoad(s.config.road.type) && UsesMetric(spec_, "settling_time"))
      throw std::invalid_argument(std::string("objective: settling_time is defined on transient roads only (bump, "
                                              "step, csv); scenario '") + s.name + "' runs on a " +
                                  RoadTypeName(s.config.road.type) + " road, which never settles");
    roads_.push_back(MakeSimulationRoad(s.config));
    SimulationConfig passive = s.config;
    passive.controller.type = ControllerType::kPassive;
    const ImpulseSequence none = DesignShaper(ShaperParams{});
    const MetricRun run = SimulateMetrics(passive, psd_, roads_.back(), none);
    passive_.push_back({run.metrics, run.outcome});
    if (!spec_.normalise) continue;
    for (const WeightedMetric& t : spec_.terms) {
      if (!IsLevelDb(t.metric) && run.metrics.*t.metric.member == 0.0)
        warnings_.push_back(std::string(t.metric.name) + " is 0 for the passive car in scenario '" +
                            s.name + "': taken raw there, not normalised");
    }
  }
}

double CompositeObjective::ScenarioObjective(std::size_t s, const Metrics& m) const {
  double j = 0;
  for (const WeightedMetric& t : spec_.terms) {
    const double value = m.*t.metric.member;
    const double base = passive_[s].metrics.*t.metric.member;
    double term = value;
    if (spec_.normalise) {
      if (IsLevelDb(t.metric)) {
        term = std::pow(10.0, (value - base) / 10.0);
      } else if (base != 0.0) {
        term = value / base;
      }
    }
    j += t.weight * term;
  }
  return j;
}

Evaluation CompositeObjective::Evaluate(const std::vector<SimulationConfig>& candidates) const {
  if (candidates.size() != scenarios_.size())
    throw std::invalid_argument("objective: one candidate configuration per scenario expected");
  std::vector<ScenarioOutcome> runs;
  for (std::size_t s = 0; s < candidates.size(); ++s) {
    const SimulationConfig& c = candidates[s];
    const ImpulseSequence shaper = DesignShaper(c.shaper);
    // A candidate whose road or stage grid is a variable runs on its own road.
    const MetricRun run = SharesScenarioRoad(c, scenarios_[s].config)
                              ? SimulateMetrics(c, psd_, roads_[s], shaper)
                              : SimulateMetrics(c, psd_, MakeSimulationRoad(c), shaper);
    runs.push_back({run.metrics, run.outcome});
  }
  return Score(std::move(runs));
}

Evaluation CompositeObjective::Score(std::vector<ScenarioOutcome> runs) const {
  if (runs.size() != scenarios_.size())
    throw std::invalid_argument("objective: one candidate run per scenario expected");
  Evaluation e;
  e.constraints.assign(spec_.constraints.size(), -std::numeric_limits<double>::infinity());
  double sum = 0, worst = -std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < runs.size(); ++s) {
    const ScenarioOutcome& run = runs[s];
    double j;
    if (run.outcome.diverged) {
      ++e.diverged_scenarios;
      j = spec_.divergence_penalty;
    } else {
      j = ScenarioObjective(s, run.metrics);
    }
    sum += j;
    worst = std::max(worst, j);
    for (std::size_t c = 0; c < spec_.constraints.size(); ++c) {
      const MetricConstraint& k = spec_.constraints[c];
      const double scale = k.max != 0.0 ? std::abs(k.max) : 1.0;
      const double g = run.outcome.diverged ? 1.0 : (run.metrics.*k.metric.member - k.max) / scale;
      e.constraints[c] = std::max(e.constraints[c], g);
    }
  }
  e.objective = spec_.aggregate == Aggregate::kMean ? sum / runs.size() : worst;
  e.feasible = e.diverged_scenarios == 0;
  for (double g : e.constraints) e.feasible = e.feasible && g <= 0.0;
  e.scenarios = std::move(runs);
  return e;
}

}  // namespace afcis
