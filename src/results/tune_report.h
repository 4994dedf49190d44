// What a tune run writes: history.csv (one row per evaluation), summary.json
// and report.md (the tuned variables; per scenario the metrics before and
// after and the constraint values, the worst named; the study's own road
// labelled as such; the warnings; the controller to take to a car).
#pragma once

#include "engine/tune_problem.h"

#include <string>
#include <vector>

#include "base/json.h"
#include "objectives/composite_objective.h"
#include "objectives/metrics.h"
#include "results/run_warnings.h"
#include "engine/tune_spec.h"
#include "tuners/nlopt_search.h"

namespace afcis {

// One scenario simulated with the initial and the tuned values
// (scenarios/<dir>/initial.toml and tuned.toml reproduce these numbers).
struct ScenarioResult {
  std::string name;
  nlohmann::json overrides;
  std::string dir;   // relative to the run directory: scenarios/<slug>
  std::string road;  // its road type
  Metrics initial;
  Metrics tuned;
};

struct TuneReportInputs {
  const TuneSpec& spec;
  const SearchResult& result;
  const CompositeObjective& objective;
  double search_time_s = 0;
  long diverged = 0;  // diverged evaluations
  Metrics initial;    // the study's own values, simulated on the study's own road
  Metrics tuned;      // the best point, simulated on the study's own road
  std::string study_road;        // the study's own road type
  bool scenarios_given = false;  // [[objective.scenarios]] present (else one: the study)
  std::vector<ScenarioResult> scenarios;
  std::vector<RunWarning> warnings;
  nlohmann::json controller_initial;  // ControllerJson
  nlohmann::json controller_tuned;
  long restored = 0;  // evaluations a --resume took from the catalogue (not simulated again)
};

// {path: value} of the tuning variables at x.
nlohmann::json TuneParametersJson(const TuneSpec& spec, const std::vector<double>& x);


// evaluation, start, index, the variables, objective, merit, feasible, diverged,
// g_<constraint>..., mean.<metric> for every metric, <scenario>.<metric> for
// ScenarioHistoryMetrics, divergence_time_s: 17 significant digits. The record's
// extras are the means, the divergence time, then the scenario columns.
std::string TuneHistoryCsv(const TuneSpec& spec, const SearchResult& result);
// What each history.csv column is and how the aggregates aggregate.
nlohmann::json TuneHistoryColumnsJson(const TuneSpec& spec);

// "scenarios/<slug>": letters, digits, '-' and '_' kept, anything else '_'.
std::string ScenarioDir(const std::string& name);

nlohmann::json TuneSummaryJson(const TuneReportInputs& in);
// report.md from the run's whole summary.json alone (TuneSummaryJson plus the
// fields every run adds: configuration), so `afcis report` rebuilds it.
std::string TuneReportMarkdown(const nlohmann::json& summary);

}  // namespace afcis
