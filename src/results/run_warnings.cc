#include "results/run_warnings.h"

#include <cmath>
#include <sstream>

#include "results/report_table.h"
#include "road/road.h"

namespace afcis {

namespace {

constexpr double kBoundFraction = 1e-3;  // of the variable's range

// Distance from x to `bound` as a fraction of the range, on the variable's own scale.
double RangeFraction(const SearchVariable& v, double x, double bound) {
  if (v.log_scale && v.lower > 0 && x > 0)
    return std::abs(std::log(x) - std::log(bound)) / (std::log(v.upper) - std::log(v.lower));
  return std::abs(x - bound) / (v.upper - v.lower);
}

}  // namespace

std::vector<RunWarning> BoundWarnings(const std::vector<SearchVariable>& variables,
                                      const std::vector<double>& x) {
  std::vector<RunWarning> out;
  for (std::size_t i = 0; i < variables.size() && i < x.size(); ++i) {
    const SearchVariable& v = variables[i];
    if (!(v.upper > v.lower)) continue;
    for (const auto& [name, bound] : {std::pair{"lower", v.lower}, std::pair{"upper", v.upper}}) {
      if (!(RangeFraction(v, x[i], bound) <= kBoundFraction)) continue;
      out.push_back({"at_bound", "`" + v.name + "` = " + Sig(x[i], 6) + " is at its " + name +
                                     " bound " + Sig(bound, 6) +
                                     " (within 0.1 % of its range): the optimum may lie beyond "
                                     "it, widen the range"});
    }
  }
  return out;
}

std::vector<RunWarning> FrontBoundWarnings(const std::vector<SearchVariable>& variables,
                                           const std::vector<std::vector<double>>& front_x) {
  std::vector<RunWarning> out;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const SearchVariable& v = variables[i];
    if (!(v.upper > v.lower)) continue;
    for (const auto& [name, bound] : {std::pair{"lower", v.lower}, std::pair{"upper", v.upper}}) {
      long at = 0;
      for (const std::vector<double>& x : front_x) at += i < x.size() && RangeFraction(v, x[i], bound) <= kBoundFraction;
      if (at == 0) continue;
      out.push_back({"at_bound", "`" + v.name + "`: " + std::to_string(at) + " of " + std::to_string(front_x.size()) +
                                     " front points at its " + name + " bound " + Sig(bound, 6) +
                                     " (within 0.1 % of its range): the front may extend beyond it, widen the range"});
    }
  }
  return out;
}

std::vector<RunWarning> MetricWarnings(const std::string& where, const Metrics& m,
                                       const SimulationConfig& config, const Metrics* initial) {
  std::vector<RunWarning> out;
  const double duration = config.simulation.duration;
  if (IsTransientRoad(config.road.type) && m.settling_time >= duration - 0.5 / config.controller.rate)
    out.push_back({"never_settled", where + ": settling_time " + Sig(m.settling_time, 6) +
                                        " s equals the duration " + Sig(duration, 6) +
                                        " s: the body never settled within 2 %; a longer "
                                        "simulation.duration measures it"});
  if (config.vehicle.tyre_contact == TyreContact::kBilateral && m.max_tyre_load_ratio >= 1)
    out.push_back({"tyre_lift_off", where + ": max_tyre_load_ratio " + Sig(m.max_tyre_load_ratio, 4) +
                                        " >= 1 with a bilateral tyre: a real tyre would lift off "
                                        "the road here; set vehicle.tyre_contact = \"unilateral\""});
  // A unilateral tyre that leaves the road is modelled; the warning is for a
  // tuning that made it leave more often than the design it started from.
  if (config.vehicle.tyre_contact == TyreContact::kUnilateral && initial &&
      m.contact_loss_time > initial->contact_loss_time) {
    const std::string times = initial->contact_loss_time > 0
                                  ? Sig(m.contact_loss_time / initial->contact_loss_time, 3) + " times as often as"
                                  : "where it never did in";
    out.push_back({"tyre_lift_off", where + ": the tyre leaves the road " + times + " the initial design " +
                                        "(contact_loss_time " + Sig(m.contact_loss_time, 4) + " against " +
                                        Sig(initial->contact_loss_time, 4) + " of the run; peak tyre load ratio " +
                                        Sig(m.max_tyre_load_ratio, 4) + " against " +
                                        Sig(initial->max_tyre_load_ratio, 4) +
                                        "): the tuning traded grip for its objective; a "
                                        "[[constraints]] on contact_loss_time keeps it"});
  }
  return out;
}

std::vector<RunWarning> DivergedWarnings(long diverged, long total, const std::string& what) {
  if (diverged <= 0) return {};
  return {{"diverged", std::to_string(diverged) + " of " + std::to_string(total) + " " + what +
                           " diverged or had no valid design at their point (counted infeasible; "
                           "a diverged run's metrics are those up to the divergence; a point whose "
                           "derived shaper damping is 1 or more is not simulated)"}};
}

nlohmann::json WarningsJson(const std::vector<RunWarning>& warnings) {
  nlohmann::json j = nlohmann::json::array();
  for (const RunWarning& w : warnings) j.push_back({{"code", w.code}, {"message", w.message}});
  return j;
}

std::string WarningsMarkdown(const nlohmann::json& warnings) {
  if (!warnings.is_array() || warnings.empty()) return "";
  std::ostringstream md;
  md << "## Warnings\n\n";
  for (const nlohmann::json& w : warnings)
    md << "- **" << w.value("code", "") << "**: " << w.value("message", "") << "\n";
  md << "\n";
  return md.str();
}

}  // namespace afcis
