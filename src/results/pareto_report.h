// What a Pareto run writes, from the evaluations in the catalogue:
//   history.csv   every evaluation: evaluation, unit, index, the variables, objective_<m>
//                 per objective, feasible, diverged, g_<constraint>..., every metric,
//                 divergence_time_s (17 significant digits)
//   front.csv     the front only (non-dominated feasible evaluations, by the first
//                 objective): point, evaluation, the variables, the objectives, every metric
//   front.png/.gp pareto_plot.h
//   summary.json  evaluations, front_size, hypervolume, reference_point, knee, ...
//   report.md     the method, the hypervolume, the knee and the front table
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/json.h"
#include "engine/pareto_spec.h"
#include "tuners/multi_objective.h"

namespace afcis {

struct ParetoRecord {
  long unit = 0;
  long index = 0;  // within the unit
  MooEvaluation evaluation;
};

struct ParetoReportInputs {
  const Study& study;
  const ParetoSpec& spec;
  std::vector<ParetoRecord> records;  // every evaluation, by unit then index
  std::vector<std::size_t> front;     // indices into records, by the first objective
  std::optional<std::size_t> knee;    // index into front
  std::vector<double> reference;
  std::vector<double> passive;  // the passive car's objective values
  double hypervolume = 0;
  long units = 0;
  double search_time_s = 0;
  bool interrupted = false;
  std::vector<std::string> warnings;
};

// "front/007.toml": the simulate study of front point `point` of `count`.
std::string FrontPointFile(std::size_t point, std::size_t count);

std::string ParetoHistoryCsv(const ParetoReportInputs& in);
std::string ParetoFrontCsv(const ParetoReportInputs& in);
nlohmann::json ParetoSummaryJson(const ParetoReportInputs& in);
// report.md from the run's whole summary.json alone (ParetoSummaryJson plus the
// common keys), so `afcis report` rebuilds it.
std::string ParetoReportMarkdown(const nlohmann::json& summary);

}  // namespace afcis
