#include "results/tune_rows.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "base/json.h"
#include "objectives/metrics.h"
#include "results/exact_json.h"

namespace afcis {

using json = nlohmann::json;

EvaluationRow TuneRow(const std::vector<SearchVariable>& variables, const EvaluationRecord& e) {
  json parameters = json::object();
  for (std::size_t i = 0; i < variables.size(); ++i) parameters[variables[i].name] = ExactNumber(e.x.at(i));
  json metrics = json::object();
  for (std::size_t m = 0; m < kMetricTable.size(); ++m)
    metrics[std::string(kMetricTable[m].name)] = ExactNumber(e.value.extras.at(m));
  if (e.value.diverged) metrics["divergence_time_s"] = ExactNumber(e.value.extras.at(kMetricTable.size()));
  // Per-scenario metrics (history.csv's <scenario>.<metric> columns), in extras order.
  if (e.value.extras.size() > kMetricTable.size() + 1)
    metrics["scenario_extras"] = ExactNumbers(std::vector<double>(e.value.extras.begin() + kMetricTable.size() + 1,
                                                                  e.value.extras.end()));
  metrics["search"] = {{"objective", ExactNumber(e.value.objective)},
                       {"constraints", ExactNumbers(e.value.constraints)}};
  return {e.index, e.start, parameters.dump(), e.value.objective, e.feasible, e.value.diverged, metrics.dump()};
}

EvaluationRecord TuneEvaluationOf(const std::vector<SearchVariable>& variables, int constraint_count,
                                  const EvaluationRow& row) {
  const std::string where = "tuning evaluation " + std::to_string(row.idx) + " of start " + std::to_string(row.start);
  try {
    const json parameters = json::parse(row.parameters), metrics = json::parse(row.metrics);
    EvaluationRecord e;
    e.start = row.start;
    e.index = row.idx;
    for (const SearchVariable& v : variables) e.x.push_back(ExactNumberOf(parameters.at(v.name)));
    if (parameters.size() != variables.size()) throw std::runtime_error("other variables than this study's");
    for (const MetricInfo& m : kMetricTable) e.value.extras.push_back(ExactNumberOf(metrics.at(std::string(m.name))));
    e.value.extras.push_back(metrics.contains("divergence_time_s") ? ExactNumberOf(metrics["divergence_time_s"])
                                                                   : std::numeric_limits<double>::quiet_NaN());
    if (metrics.contains("scenario_extras"))
      for (double x : ExactNumbersOf(metrics["scenario_extras"])) e.value.extras.push_back(x);
    const json& search = metrics.at("search");
    e.value.objective = ExactNumberOf(search.at("objective"));
    e.value.constraints = ExactNumbersOf(search.at("constraints"));
    if (static_cast<int>(e.value.constraints.size()) != constraint_count)
      throw std::runtime_error(std::to_string(e.value.constraints.size()) + " constraints, the study has " +
                               std::to_string(constraint_count));
    e.value.diverged = row.diverged;
    return e;
  } catch (const std::exception& error) {
    throw std::runtime_error("results catalogue: " + where + " is not one of this study's: " + error.what());
  }
}

}  // namespace afcis
