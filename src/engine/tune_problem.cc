#include "engine/tune_problem.h"

#include <cmath>

#include "base/number_text.h"
#include "engine/study_point.h"
#include <algorithm>

namespace afcis {
namespace {

// History columns per evaluation: the mean over scenarios of every metric, in
// kMetricTable order, the time of the first divergence (NaN if none), then per
// scenario the metrics of ScenarioHistoryMetrics.
std::vector<double> HistoryExtras(const Evaluation& e, const std::vector<MetricInfo>& per_scenario) {
  std::vector<double> extras(kMetricTable.size(), 0.0);
  double diverged_at = std::nan("");
  for (const ScenarioOutcome& s : e.scenarios) {
    for (std::size_t m = 0; m < kMetricTable.size(); ++m)
      extras[m] += s.metrics.*kMetricTable[m].member / e.scenarios.size();
    if (s.outcome.diverged && std::isnan(diverged_at)) diverged_at = s.outcome.divergence_time;
  }
  extras.push_back(diverged_at);
  for (const ScenarioOutcome& s : e.scenarios)
    for (const MetricInfo& m : per_scenario) extras.push_back(s.metrics.*m.member);
  return extras;
}

TuneSpec SpecWith(const Study& study, std::optional<std::uint64_t> seed, int jobs) {
  TuneSpec spec = ReadTuneSpec(study);
  spec.search.jobs = jobs;
  if (seed) spec.search.seed = *seed;
  return spec;
}

std::vector<Scenario> ScenariosOf(const TuneSpec& spec) {
  std::vector<Scenario> scenarios;
  for (const NamedStudy& s : spec.scenarios) scenarios.push_back({s.name, s.study.config});
  return scenarios;
}

}  // namespace

std::vector<MetricInfo> ScenarioHistoryMetrics(const ObjectiveSpec& objective) {
  std::vector<MetricInfo> out;
  auto add = [&](const MetricInfo& m) {
    if (std::none_of(out.begin(), out.end(), [&](const MetricInfo& o) { return o.name == m.name; }))
      out.push_back(m);
  };
  for (const WeightedMetric& w : objective.terms) add(w.metric);
  for (const MetricConstraint& c : objective.constraints) add(c.metric);
  return out;
}

TuneProblem::TuneProblem(const Study& base, std::optional<std::uint64_t> seed, int jobs)
    : study(base), spec(SpecWith(study, seed, jobs)), objective(spec.objective, ScenariosOf(spec), study.psd) {
  problem.constraint_count = static_cast<int>(spec.objective.constraints.size());
  problem.evaluate = [this, per = ScenarioHistoryMetrics(spec.objective)](std::span<const double> x) {
    const Evaluation e = EvaluateAtPoint(study, spec, objective, x);
    return ProblemValue{e.objective, e.constraints, e.diverged_scenarios > 0, HistoryExtras(e, per)};
  };
}

Study TunedStudy(const Study& study, const TuneSpec& spec, const std::vector<double>& x,
                 const Study* scenario) {
  return StudyAtPoint(study, SearchPoint(spec.variables, x), scenario);
}

Evaluation EvaluateAtPoint(const Study& study, const TuneSpec& spec, const CompositeObjective& objective,
                           std::span<const double> x) {
  std::vector<SimulationConfig> configs;
  try {
    configs = ScenarioConfigsAtPoint(study, spec.scenarios, SearchPoint(spec.variables, x));
  } catch (const DesignError&) {
    return objective.Score(std::vector<ScenarioOutcome>(spec.scenarios.size(), {{}, NoDesignOutcome()}));
  }
  return objective.Evaluate(configs);
}

}  // namespace afcis
