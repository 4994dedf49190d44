#include "results/tune_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "base/number_text.h"
#include "results/report_table.h"
#include "results/summary_json.h"

namespace afcis {
namespace {

using json = nlohmann::json;

std::string Change(const MetricInfo& m, double a, double b) {
  return a != 0 && m.name != "mode_psd_db" ? Sig(100 * (b / a - 1), 3) + " %" : Sig(b - a, 3);
}

std::string MetricsTable(const Metrics& initial, const Metrics& tuned) {
  MarkdownTable t({"metric", "unit", "initial", "tuned", "change"});
  for (const MetricInfo& m : kMetricTable) {
    const double a = initial.*m.member, b = tuned.*m.member;
    t.Row({std::string(m.name), std::string(m.unit), Sig(a), Sig(b), Change(m, a, b)});
  }
  return t.Render();
}

// Within this fraction of the limit a constraint holds "at the limit".
constexpr double kAtLimit = 1e-6;

std::string ConstraintVerdict(const json& c) {
  if (!c.value("holds", false)) return "**no**";
  return c.value("at_limit", false) ? "yes, at the limit (within 1e-6 of max)" : "yes";
}

// Per constraint: the tuned value in every scenario, the worst and where.
json ConstraintsJson(const TuneReportInputs& in) {
  json constraints = json::array();
  for (std::size_t c = 0; c < in.spec.objective.constraints.size(); ++c) {
    const MetricConstraint& k = in.spec.objective.constraints[c];
    json per = json::object();
    const ScenarioResult* worst = nullptr;
    for (const ScenarioResult& s : in.scenarios) {
      per[s.name] = s.tuned.*k.metric.member;
      if (!worst || s.tuned.*k.metric.member > worst->tuned.*k.metric.member) worst = &s;
    }
    const double value = worst ? worst->tuned.*k.metric.member : in.tuned.*k.metric.member;
    // One verdict: the search's own g of the best point (g <= 0 holds: the same
    // numbers as `value`, re-simulated bit for bit), which best.feasible also uses.
    const double g = in.result.best.value.constraints[c];
    constraints.push_back({{"metric", k.metric.name},
                           {"max", k.max},
                           {"tuned_value", value},
                           {"worst_scenario", worst ? json(worst->name) : json(nullptr)},
                           {"holds", g <= 0.0},
                           {"at_limit", g <= 0.0 && g > -kAtLimit},
                           {"per_scenario", per},
                           {"study_road_value", in.tuned.*k.metric.member},
                           {"g_scaled", in.result.best.value.constraints[c]}});
  }
  return constraints;
}

json ScenariosJson(const TuneReportInputs& in) {
  json list = json::array();
  for (std::size_t i = 0; i < in.scenarios.size(); ++i) {
    const ScenarioResult& s = in.scenarios[i];
    list.push_back({{"name", s.name},
                    {"overrides", s.overrides},
                    {"road", s.road},
                    {"passive", MetricsJson(in.objective.passive()[i].metrics)},
                    {"initial", MetricsJson(s.initial)},
                    {"tuned", MetricsJson(s.tuned)},
                    {"objective_initial", in.objective.ScenarioObjective(i, s.initial)},
                    {"objective", in.objective.ScenarioObjective(i, s.tuned)},
                    {"initial_study", s.dir + "/initial.toml"},
                    {"tuned_study", s.dir + "/tuned.toml"}});
  }
  return list;
}

// The scenario whose tuned term is largest: with aggregate "max" the one that sets J.
json BindingScenario(const json& scenarios) {
  const json* binding = nullptr;
  for (const json& s : scenarios)
    if (binding == nullptr || JsonNumber(s, "objective") > JsonNumber(*binding, "objective")) binding = &s;
  return binding != nullptr ? json((*binding)["name"]) : json(nullptr);
}

// Per start: its evaluations, its best objective (feasible first, as the search ranks) and why it stopped.
json StartsJson(const TuneReportInputs& in) {
  json starts = json::array();
  for (const StartOutcome& s : in.result.starts) {
    const EvaluationRecord* best = nullptr;
    for (const EvaluationRecord& e : in.result.history)
      if (e.start == s.start && (best == nullptr || (e.feasible && !best->feasible) ||
                                 (e.feasible == best->feasible && e.merit < best->merit)))
        best = &e;
    starts.push_back({{"start", s.start},
                      {"x0", TuneParametersJson(in.spec, s.x0)},
                      {"nlopt_code", s.nlopt_code},
                      {"message", s.message},
                      {"evaluations", s.evaluations},
                      {"best_objective", best ? json(best->value.objective) : json(nullptr)},
                      {"best_feasible", best != nullptr && best->feasible}});
  }
  return starts;
}

std::string OverridesText(const json& overrides) {
  std::string text;
  for (const auto& [key, value] : overrides.items())
    text += (text.empty() ? "" : ", ") + ("`" + key + " = " + value.dump() + "`");
  return text.empty() ? "none" : text;
}

std::string MetricsTable(const json& initial, const json& tuned) {
  return MetricsTable(MetricsFromJson(initial), MetricsFromJson(tuned));
}

// The per-scenario tables and the constraint values per scenario, from the
// summary's "scenarios" and "constraints".
std::string ScenarioSections(const json& summary) {
  std::ostringstream md;
  md << "## Per scenario\n\nThe objective (" << summary.value("aggregate", "mean")
     << " over the scenarios) and the constraints (max over the scenarios) were measured on these roads. "
     << "`afcis simulate scenarios/<name>/initial.toml` and `scenarios/<name>/tuned.toml` reproduce each table.\n\n";
  const json& scenarios = summary["scenarios"];
  for (const json& s : scenarios) {
    const std::string dir = s.value("tuned_study", "");
    md << "### Scenario `" << s.value("name", "") << "` (road " << s.value("road", "") << "; overrides "
       << OverridesText(s["overrides"]) << "; `" << dir.substr(0, dir.rfind('/')) << "/`)\n\n"
       << MetricsTable(s["initial"], s["tuned"]) << "\n";
  }
  if (summary["constraints"].empty()) return md.str();
  std::vector<std::string> header{"constraint"};
  for (const json& s : scenarios) header.push_back(s.value("name", ""));
  header.insert(header.end(), {"worst (scenario)", "holds"});
  MarkdownTable t(header);
  for (const json& c : summary["constraints"]) {
    std::vector<std::string> row{"`" + c.value("metric", "") + " <= " + Sig(JsonNumber(c, "max")) + "`"};
    for (const json& s : scenarios) row.push_back(Sig(JsonNumber(c["per_scenario"], s.value("name", "").c_str()), 6));
    row.push_back(c["worst_scenario"].is_string()
                      ? Sig(JsonNumber(c, "tuned_value"), 6) + " (" + c.value("worst_scenario", "") + ")"
                      : "-");
    row.push_back(ConstraintVerdict(c));
    t.Row(row);
  }
  md << "Constraints, tuned value per scenario:\n\n" << t.Render() << "\n";
  return md.str();
}

// Each scenario's term J_s of the objective, its passive baseline, and which scenario binds.
std::string ScenarioObjectiveTable(const json& summary) {
  const json& scenarios = summary["scenarios"];
  if (scenarios.empty() || !scenarios[0].contains("passive")) return "";  // a summary of an older run
  std::ostringstream md;
  std::vector<std::string> header{"scenario", "J_s initial", "J_s tuned"};
  std::vector<std::string> metrics;
  for (const auto& [name, unused] : summary["scenarios"].at(0)["passive"].items())
    if (name == "rms_body_acc" || name == "max_susp_defl") metrics.push_back(name);
  for (const std::string& m : metrics) {
    const std::string unit = " (" + std::string(FindMetric(m)->unit) + ")";
    header.insert(header.end(), {m + " passive" + unit, m + " tuned" + unit});
  }
  MarkdownTable t(header);
  for (const json& s : summary["scenarios"]) {
    std::vector<std::string> row{"`" + s.value("name", "") + "`", Sig(JsonNumber(s, "objective_initial"), 6),
                                 Sig(JsonNumber(s, "objective"), 6)};
    for (const std::string& m : metrics)
      row.insert(row.end(), {Sig(JsonNumber(s["passive"], m.c_str()), 6), Sig(JsonNumber(s["tuned"], m.c_str()), 6)});
    t.Row(row);
  }
  const bool max = summary.value("aggregate", "mean") == "max";
  md << "Each scenario's term of the objective (J_s: the weighted metrics over the passive car's on that "
        "scenario's road; 1 = passive) and its passive baseline. Scenario `"
     << summary.value("binding_scenario", "") << "` "
     << (max ? "sets the objective (aggregate max)" : "has the largest term (aggregate mean)") << ".\n\n"
     << t.Render() << "\n";
  return md.str();
}

// One row per start: where it began, what it cost, what it reached, why it stopped.
std::string StartsTable(const json& summary) {
  MarkdownTable t({"start", "evaluations", "best J", "feasible", "stop reason"});
  for (const json& s : summary["starts"])
    t.Row({std::to_string(s.value("start", 0)), std::to_string(s.value("evaluations", 0L)),
           s["best_objective"].is_number() ? Sig(JsonNumber(s, "best_objective"), 6) : "-",
           s.value("best_feasible", false) ? "yes" : "no", s.value("message", "")});
  return "Per start:\n\n" + t.Render() + "\n";
}

json VariablesJson(const TuneReportInputs& in) {
  json list = json::array();
  for (std::size_t i = 0; i < in.spec.variables.size(); ++i) {
    const SearchVariable& v = in.spec.variables[i];
    list.push_back({{"path", v.name},
                    {"initial", v.initial},
                    {"lower", v.lower},
                    {"upper", v.upper},
                    {"scale", v.log_scale ? "log" : "linear"},
                    {"tuned", in.result.best_x[i]}});
  }
  return list;
}

}  // namespace

json TuneParametersJson(const TuneSpec& spec, const std::vector<double>& x) {
  json j = json::object();
  for (std::size_t i = 0; i < x.size(); ++i) j[spec.variables[i].name] = x[i];
  return j;
}

std::string ScenarioDir(const std::string& name) {
  std::string slug;
  for (char c : name) slug += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return "scenarios/" + (slug.empty() ? std::string("_") : slug);
}

std::string TuneHistoryCsv(const TuneSpec& spec, const SearchResult& r) {
  const std::vector<MetricInfo> per = ScenarioHistoryMetrics(spec.objective);
  std::ostringstream csv;
  csv << "evaluation,start,index";
  for (const SearchVariable& v : spec.variables) csv << "," << v.name;
  csv << ",objective,merit,feasible,diverged";
  for (const MetricConstraint& c : spec.objective.constraints) csv << ",g_" << c.metric.name;
  for (const MetricInfo& m : kMetricTable) csv << ",mean." << m.name;
  for (const NamedStudy& s : spec.scenarios)
    for (const MetricInfo& m : per) csv << "," << s.name << "." << m.name;
  csv << ",divergence_time_s\n";
  const std::size_t means = kMetricTable.size();
  long n = 0;
  for (const EvaluationRecord& e : r.history) {
    csv << n++ << "," << e.start << "," << e.index;
    for (double x : e.x) csv << "," << ExactText(x);
    csv << "," << ExactText(e.value.objective) << "," << ExactText(e.merit) << "," << e.feasible << ","
        << e.value.diverged;
    for (double g : e.value.constraints) csv << "," << ExactText(g);
    const std::vector<double>& x = e.value.extras;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (k != means) csv << "," << ExactText(x[k]);
    csv << "," << ExactText(x.size() > means ? x[means] : std::nan("")) << "\n";
  }
  return csv.str();
}

json TuneHistoryColumnsJson(const TuneSpec& spec) {
  const char* aggregate = spec.objective.aggregate == Aggregate::kMax ? "max" : "mean";
  json j{{"objective", std::string("J: the ") + aggregate + " over the scenarios of each scenario's objective"},
         {"merit", "the objective plus the constraint penalty the search minimised"},
         {"g_<metric>", "(max over the scenarios of the metric - max) / |max|: <= 0 holds"},
         {"mean.<metric>", "the mean over the scenarios of the metric"},
         {"<scenario>.<metric>", "the metric in that scenario alone (objective and constraint metrics)"},
         {"divergence_time_s", "time of the first divergence in any scenario, empty/NaN if none"}};
  return j;
}

json TuneSummaryJson(const TuneReportInputs& in) {
  const json scenarios = ScenariosJson(in);
  json passive = json::object();
  for (std::size_t s = 0; s < in.objective.passive().size(); ++s)
    passive[in.objective.scenarios()[s].name] = MetricsJson(in.objective.passive()[s].metrics);
  const double rms_change = in.tuned.rms_body_acc / in.initial.rms_body_acc - 1;

  return json{
      {"kind", "tune"},
      {"algorithm", in.spec.search.algorithm},
      {"native_constraints", in.result.native_constraints},
      {"interrupted", in.result.interrupted},
      {"evaluations", static_cast<long>(in.result.history.size())},
      {"starts_requested", in.spec.search.starts},
      {"evaluations_restored", in.restored},
      {"variables", VariablesJson(in)},
      {"aggregate", in.spec.objective.aggregate == Aggregate::kMax ? "max" : "mean"},
      {"scenarios_given", in.scenarios_given},
      {"diverged_evaluations", in.diverged},
      {"search_time_s", in.search_time_s},
      {"best",
       {{"parameters", TuneParametersJson(in.spec, in.result.best_x)},
        {"objective", in.result.best.value.objective},
        {"feasible", in.result.best.feasible},
        {"start", in.result.best.start},
        {"index", in.result.best.index}}},
      {"constraints", ConstraintsJson(in)},
      {"scenarios", scenarios},
      {"binding_scenario", BindingScenario(scenarios)},
      {"study_road", in.study_road},
      {"tuned_metrics", MetricsJson(in.tuned)},
      {"initial_metrics", MetricsJson(in.initial)},
      {"metrics_road", "the study's own road (" + in.study_road + "): tuned_metrics, initial_metrics, "
                       "rms_body_acc_change; per scenario: scenarios"},
      {"rms_body_acc_change", rms_change},
      {"passive_metrics", passive},
      {"starts", StartsJson(in)},
      {"warnings", WarningsJson(in.warnings)},
      {"history_columns", TuneHistoryColumnsJson(in.spec)},
      {"controller", {{"initial", in.controller_initial}, {"tuned", in.controller_tuned}}},
      {"tuned_controller", "tuned/controller.json"},
      {"tuned_study", "tuned.toml"},
      {"metric_units", MetricUnitsJson()}};
}

std::string TuneReportMarkdown(const json& summary) {
  const json& study = summary["configuration"]["study"];
  const json& best = summary["best"];
  std::ostringstream md;
  md << "# " << study.value("name", "") << ": tuning\n\n";
  md << DescriptionMarkdown(summary);
  const long restored = summary.value("evaluations_restored", 0L);
  md << "NLopt `" << summary.value("algorithm", "") << "`, " << summary.value("evaluations", 0L)
     << " evaluations over " << summary.value("starts_requested", 0L) << " start(s) ("
     << (restored > 0 ? std::to_string(restored) + " of them restored from the catalogue by --resume; " : "")
     << "search time of this invocation " << Sig(JsonNumber(summary, "search_time_s"), 3) << " s, ";
  md << (summary.value("native_constraints", false) ? "native constraints" : "constraints as a penalty") << ")"
     << (summary.value("interrupted", false) ? ", **interrupted**: best so far" : "") << ". Best point "
     << (best.value("feasible", false) ? "feasible (every constraint holds in every scenario)" : "**infeasible**")
     << ", objective "
     << Sig(JsonNumber(best, "objective"), 6) << " over " << summary["scenarios"].size() << " scenario(s).\n\n";
  md << WarningsMarkdown(summary["warnings"]);
  MarkdownTable vars({"variable", "initial", "lower", "upper", "tuned"});
  for (const json& v : summary["variables"])
    vars.Row({"`" + v.value("path", "") + "`", Sig(JsonNumber(v, "initial"), 6), Sig(JsonNumber(v, "lower")),
              Sig(JsonNumber(v, "upper")), Sig(JsonNumber(v, "tuned"), 6)});
  md << vars.Render() << "\n" << StartsTable(summary);
  const std::string road = summary.value("study_road", "");
  if (summary.value("scenarios_given", false)) {
    md << ScenarioObjectiveTable(summary) << ScenarioSections(summary);
    md << "## On the study's own road\n\nRoad " << road
       << " as the study file gives it, without any scenario's overrides (`tuned.toml`, `initial/`, `tuned/`):\n\n"
       << MetricsTable(summary["initial_metrics"], summary["tuned_metrics"]) << "\n";
  } else {
    md << "On the study's own road (" << road << "), the only scenario:\n\n"
       << MetricsTable(summary["initial_metrics"], summary["tuned_metrics"]) << "\n";
    for (const json& c : summary["constraints"])
      md << "Constraint `" << c.value("metric", "") << " <= " << Sig(JsonNumber(c, "max"))
         << "`: tuned value " << Sig(JsonNumber(c, "tuned_value"), 6) << ".\n";
  }
  md << "\nRun `afcis simulate tuned.toml` to reproduce the metrics on the study's own road. The tuned "
        "controller (gains, shaper impulses, residual vibration and 5 % insensitivity band): "
        "`tuned/controller.json`. Columns of `history.csv`: `summary.json` `history_columns`.\n\n"
     << "![objective history](history.png)\n\n![tuned signals](tuned/signals.png)\n";
  return md.str();
}

}  // namespace afcis
