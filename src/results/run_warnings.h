// The warnings a run's summary.json ("warnings": [{"code", "message"}]) and
// report.md ("Warnings" section) carry: results that are true but mislead a
// reader who does not look twice.
//   at_bound        a tuned variable within 0.1 % of its range from a bound:
//                   |x - bound| <= 0.001 (upper - lower), on the log range for
//                   a log-scaled variable (the optimum may lie beyond it); for
//                   a Pareto front, the front points so close to a bound
//   never_settled   settling_time within half a sample of the duration (on a
//                   transient road only: a sine or ISO road never settles)
//   tyre_lift_off   max_tyre_load_ratio >= 1 with a bilateral tyre: the tyre
//                   pulls the wheel down, a real one would leave the road;
//                   with a unilateral tyre (lift-off modelled), a tuned design
//                   whose contact_loss_time is above its initial design's
//   diverged        evaluations whose simulation diverged
//   objective_term  a normalised term taken raw (its passive value is 0)
//   not_identifiable  a fitted parameter the traces do not determine
#pragma once

#include <string>
#include <vector>

#include "base/json.h"
#include "objectives/metrics.h"
#include "sim/simulation_config.h"
#include "tuners/nlopt_search.h"

namespace afcis {

struct RunWarning {
  std::string code;
  std::string message;
};

// The variables of `x` within 0.1 % of their range from a bound.
std::vector<RunWarning> BoundWarnings(const std::vector<SearchVariable>& variables,
                                      const std::vector<double>& x);

// One at_bound per variable and bound that front points (their variables
// `front_x`) lie at: the front may extend beyond the bound.
std::vector<RunWarning> FrontBoundWarnings(const std::vector<SearchVariable>& variables,
                                           const std::vector<std::vector<double>>& front_x);

// never_settled and tyre_lift_off for one simulated run; `where` names it
// ("tuned, scenario step"), `config` is the configuration that produced `m`;
// `initial` the metrics of the design it was tuned from, if any.
std::vector<RunWarning> MetricWarnings(const std::string& where, const Metrics& m,
                                       const SimulationConfig& config, const Metrics* initial = nullptr);

// One diverged warning when `diverged` > 0 of `total` evaluations diverged.
std::vector<RunWarning> DivergedWarnings(long diverged, long total, const std::string& what);

nlohmann::json WarningsJson(const std::vector<RunWarning>& warnings);
// "## Warnings" and one bullet per warning of a summary.json "warnings" list;
// "" when there is none.
std::string WarningsMarkdown(const nlohmann::json& warnings);

}  // namespace afcis
