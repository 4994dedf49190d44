// Composite objective over a scenario set (docs/model.md section 7):
//   J_s = sum_m w_m * metric_m(s) / metric_m(passive, s)     (normalise = true)
//   J_s = sum_m w_m * metric_m(s)                            (normalise = false)
//   J   = mean_s J_s  or  max_s J_s
// The passive baseline of each scenario is simulated once, at construction.
// mode_psd_db is a level in dB: it is normalised as the power ratio
// 10^((L - L_passive)/10), and summed raw as the level itself. A passive
// metric of 0 cannot normalise: the term is then taken raw (reported).
// Constraints metric <= max hold in every scenario: the constraint value is
//   g = (max_s metric(s) - max) / |max|   (<= 0 feasible; scaled by |max| when max != 0).
// A diverged simulation gives J = divergence_penalty and g = +1 (infeasible).
#pragma once

#include <string>
#include <vector>

#include "objectives/metrics.h"
#include "sim/simulator.h"

namespace afcis {

struct WeightedMetric {
  MetricInfo metric;
  double weight;
};

struct MetricConstraint {
  MetricInfo metric;
  double max;
};

enum class Aggregate { kMean, kMax };

struct ObjectiveSpec {
  std::vector<WeightedMetric> terms;
  bool normalise = true;
  Aggregate aggregate = Aggregate::kMean;
  std::vector<MetricConstraint> constraints;
  double divergence_penalty = 1e3;  // J of a diverged run, > 0
};

struct Scenario {
  std::string name;
  SimulationConfig config;  // the study with this scenario's overrides
};

struct ScenarioOutcome {
  Metrics metrics;
  SimulationOutcome outcome;
};

struct Evaluation {
  double objective = 0;
  std::vector<double> constraints;  // g, <= 0 when satisfied, in spec order
  std::vector<ScenarioOutcome> scenarios;
  int diverged_scenarios = 0;
  bool feasible = true;
};

class CompositeObjective {
 public:
  CompositeObjective(ObjectiveSpec spec, std::vector<Scenario> scenarios, PsdOptions psd);

  // candidates[s]: scenario s's configuration with the candidate parameters.
  Evaluation Evaluate(const std::vector<SimulationConfig>& candidates) const;
  // The same from runs made elsewhere (runs[s]: scenario s's candidate on
  // scenarios()[s]'s road), e.g. by the batched kernel.
  Evaluation Score(std::vector<ScenarioOutcome> runs) const;

  const ObjectiveSpec& spec() const { return spec_; }
  const std::vector<Scenario>& scenarios() const { return scenarios_; }
  const std::vector<ScenarioOutcome>& passive() const { return passive_; }
  // Terms whose passive value is 0 in some scenario, taken raw there.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // J_s: scenario s's term of the objective for metrics m (a run that did not diverge).
  double ScenarioObjective(std::size_t s, const Metrics& m) const;

 private:
  ObjectiveSpec spec_;
  std::vector<Scenario> scenarios_;
  PsdOptions psd_;
  std::vector<Road> roads_;  // built once per scenario (MakeSimulationRoad), shared by candidates
                             // with the scenario's road and stage grid
  std::vector<ScenarioOutcome> passive_;
  std::vector<std::string> warnings_;
};

}  // namespace afcis
