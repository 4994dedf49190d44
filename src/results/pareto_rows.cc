#include "results/pareto_rows.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "base/json.h"
#include "objectives/metrics.h"

namespace afcis {
namespace {

using json = nlohmann::json;

json Number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double NumberOf(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  throw std::runtime_error("pareto row: \"" + s + "\" is not a number");
}

json Numbers(const std::vector<double>& values) {
  json a = json::array();
  for (double v : values) a.push_back(Number(v));
  return a;
}

std::vector<double> NumbersOf(const json& a) {
  std::vector<double> values;
  for (const json& v : a) values.push_back(NumberOf(v));
  return values;
}

}  // namespace

EvaluationRow ParetoRow(const std::vector<SearchVariable>& variables, long unit, long index,
                        const MooEvaluation& e) {
  json parameters = json::object();
  for (std::size_t i = 0; i < variables.size(); ++i) parameters[variables[i].name] = e.x.at(i);
  json metrics = json::object();
  for (std::size_t m = 0; m < kMetricTable.size(); ++m)
    metrics[std::string(kMetricTable[m].name)] = Number(e.value.extras.at(m));
  const double diverged_at = e.value.extras.at(kMetricTable.size());
  if (!std::isnan(diverged_at)) metrics["divergence_time_s"] = Number(diverged_at);
  metrics["pareto"] = {{"objectives", Numbers(e.value.objectives)}, {"constraints", Numbers(e.value.constraints)}};
  return {index, static_cast<int>(unit), parameters.dump(), e.value.objectives.at(0), e.value.Feasible(),
          e.value.diverged, metrics.dump()};
}

MooEvaluation ParetoEvaluationOf(const std::vector<SearchVariable>& variables, const EvaluationRow& row) {
  try {
    const json parameters = json::parse(row.parameters), metrics = json::parse(row.metrics);
    MooEvaluation e;
    for (const SearchVariable& v : variables) e.x.push_back(parameters.at(v.name).get<double>());
    for (const MetricInfo& m : kMetricTable) e.value.extras.push_back(NumberOf(metrics.at(std::string(m.name))));
    e.value.extras.push_back(metrics.contains("divergence_time_s") ? NumberOf(metrics["divergence_time_s"])
                                                                   : std::numeric_limits<double>::quiet_NaN());
    e.value.objectives = NumbersOf(metrics.at("pareto").at("objectives"));
    e.value.constraints = NumbersOf(metrics.at("pareto").at("constraints"));
    e.value.diverged = row.diverged;
    return e;
  } catch (const json::exception& error) {
    throw std::runtime_error("pareto row (unit " + std::to_string(row.start) + ", evaluation " +
                             std::to_string(row.idx) + "): " + error.what());
  }
}

}  // namespace afcis
