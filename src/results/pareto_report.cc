#include "results/pareto_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "base/number_text.h"
#include "results/report_table.h"
#include "results/run_warnings.h"
#include "results/summary_json.h"

namespace afcis {
namespace {

// Diverged evaluations (as the tune kind warns), an empty front, a passive
// baseline that is no number, and the objectives' own warnings (a normalised
// term taken raw) as run warnings.
std::vector<RunWarning> ParetoWarnings(const ParetoReportInputs& in) {
  long diverged = 0;
  for (const ParetoRecord& r : in.records) diverged += r.evaluation.value.diverged;
  std::vector<RunWarning> w = DivergedWarnings(diverged, static_cast<long>(in.records.size()), "evaluations");
  if (in.front.empty() && !in.records.empty())
    w.push_back({"empty_front", "no evaluation is feasible: the front is empty and the hypervolume 0 means nothing"});
  if (std::any_of(in.passive.begin(), in.passive.end(), [](double v) { return !std::isfinite(v); }))
    w.push_back({"passive_diverged", "the passive car's objectives are not finite (its simulation diverged?): "
                                     "normalised objectives and the default reference point are not meaningful"});
  for (const std::string& text : in.warnings) w.push_back({"objective_term", text});
  return w;
}

using json = nlohmann::json;

constexpr std::size_t kFrontTableRows = 40;

const MooEvaluation& At(const ParetoReportInputs& in, std::size_t record) { return in.records.at(record).evaluation; }

json ParametersJson(const ParetoReportInputs& in, const std::vector<double>& x) {
  json j = json::object();
  for (std::size_t i = 0; i < x.size(); ++i) j[in.spec.tune.variables[i].name] = x[i];
  return j;
}

json ObjectivesJson(const ParetoReportInputs& in, const std::vector<double>& f) {
  json j = json::object();
  for (std::size_t i = 0; i < f.size(); ++i) j[std::string(in.spec.objectives[i].name)] = f[i];
  return j;
}

json VariableNamesJson(const ParetoReportInputs& in) {
  json names = json::array();
  for (const SearchVariable& v : in.spec.tune.variables) names.push_back(v.name);
  return names;
}

json ExtrasJson(const std::vector<double>& extras) {
  json j = json::object();
  for (std::size_t m = 0; m < kMetricTable.size(); ++m) j[std::string(kMetricTable[m].name)] = extras.at(m);
  return j;
}

// "rms_body_acc / passive" or "rms_body_acc (m/s^2)", from the summary.
std::string ObjectiveLabel(const json& summary, const std::string& name) {
  return name + (summary.value("normalise", false) ? " / passive"
                                                   : " (" + summary["metric_units"].value(name, "") + ")");
}

// Front points shown in the report: all of a short front, else evenly spaced
// ones with both ends and the knee.
std::vector<std::size_t> TablePoints(const ParetoReportInputs& in) {
  std::vector<std::size_t> points;
  const std::size_t n = in.front.size();
  for (std::size_t r = 0; r < std::min(n, kFrontTableRows); ++r)
    points.push_back(n <= kFrontTableRows ? r : r * (n - 1) / (kFrontTableRows - 1));
  if (in.knee && std::find(points.begin(), points.end(), *in.knee) == points.end()) {
    points.push_back(*in.knee);
    std::sort(points.begin(), points.end());
  }
  return points;
}

// The front points report.md shows, each {point, evaluation, parameters, objectives}.
json FrontTableJson(const ParetoReportInputs& in) {
  json rows = json::array();
  for (std::size_t p : TablePoints(in)) {
    const MooEvaluation& e = At(in, in.front[p]);
    rows.push_back({{"point", p},
                    {"evaluation", in.front[p]},
                    {"parameters", ParametersJson(in, e.x)},
                    {"objectives", ObjectivesJson(in, e.value.objectives)}});
  }
  return rows;
}

}  // namespace

std::string FrontPointFile(std::size_t point, std::size_t count) {
  const int width = std::max<int>(3, static_cast<int>(std::to_string(count > 0 ? count - 1 : 0).size()));
  char buf[32];
  std::snprintf(buf, sizeof buf, "front/%0*zu.toml", width, point);
  return buf;
}

std::string ParetoHistoryCsv(const ParetoReportInputs& in) {
  std::ostringstream csv;
  csv << "evaluation,unit,index";
  for (const SearchVariable& v : in.spec.tune.variables) csv << "," << v.name;
  for (const MetricInfo& m : in.spec.objectives) csv << ",objective_" << m.name;
  csv << ",feasible,diverged";
  for (const MetricConstraint& c : in.spec.tune.objective.constraints) csv << ",g_" << c.metric.name;
  for (const MetricInfo& m : kMetricTable) csv << "," << m.name;
  csv << ",divergence_time_s\n";
  for (std::size_t n = 0; n < in.records.size(); ++n) {
    const ParetoRecord& r = in.records[n];
    const MooValue& v = r.evaluation.value;
    csv << n << "," << r.unit << "," << r.index;
    for (double x : r.evaluation.x) csv << "," << ExactText(x);
    for (double f : v.objectives) csv << "," << ExactText(f);
    csv << "," << v.Feasible() << "," << v.diverged;
    for (double g : v.constraints) csv << "," << ExactText(g);
    for (double m : v.extras) csv << "," << ExactText(m);
    csv << "\n";
  }
  return csv.str();
}

std::string ParetoFrontCsv(const ParetoReportInputs& in) {
  std::ostringstream csv;
  csv << "point,evaluation";
  for (const SearchVariable& v : in.spec.tune.variables) csv << "," << v.name;
  for (const MetricInfo& m : in.spec.objectives) csv << ",objective_" << m.name;
  for (const MetricInfo& m : kMetricTable) csv << "," << m.name;
  csv << "\n";
  for (std::size_t p = 0; p < in.front.size(); ++p) {
    const MooEvaluation& e = At(in, in.front[p]);
    csv << p << "," << in.front[p];
    for (double x : e.x) csv << "," << ExactText(x);
    for (double f : e.value.objectives) csv << "," << ExactText(f);
    for (std::size_t m = 0; m < kMetricTable.size(); ++m) csv << "," << ExactText(e.value.extras[m]);
    csv << "\n";
  }
  return csv.str();
}

json ParetoSummaryJson(const ParetoReportInputs& in) {
  long feasible = 0, diverged = 0;
  for (const ParetoRecord& r : in.records) {
    feasible += r.evaluation.value.Feasible();
    diverged += r.evaluation.value.diverged;
  }
  json objectives = json::array();
  for (const MetricInfo& m : in.spec.objectives) objectives.push_back(m.name);
  json knee = nullptr;
  if (in.knee) {
    const MooEvaluation& e = At(in, in.front[*in.knee]);
    knee = {{"point", *in.knee},
            {"evaluation", in.front[*in.knee]},
            {"parameters", ParametersJson(in, e.x)},
            {"objectives", ObjectivesJson(in, e.value.objectives)},
            {"metrics", ExtrasJson(e.value.extras)},
            {"study", "knee.toml"}};
  }
  return json{{"kind", "pareto"},
              {"method", MethodName(in.spec.method)},
              {"algorithm", in.spec.method == ParetoMethod::kEpsilon ? in.spec.tune.search.algorithm
                                                                     : std::string(MethodName(in.spec.method))},
              {"objectives", objectives},
              {"normalise", in.spec.normalise},
              {"aggregate", in.spec.aggregate == Aggregate::kMax ? "max" : "mean"},
              {"evaluations", static_cast<long>(in.records.size())},
              {"feasible_evaluations", feasible},
              {"diverged_evaluations", diverged},
              {"units", in.units},
              {"front_size", static_cast<long>(in.front.size())},
              {"hypervolume", in.hypervolume},
              {"reference_point", in.reference},
              {"reference_is_passive", in.spec.reference.empty()},
              {"passive_objectives", in.passive},
              {"knee", knee},
              {"interrupted", in.interrupted},
              {"search_time_s", in.search_time_s},
              {"front", "front.csv"},
              {"front_table", FrontTableJson(in)},
              {"variables", VariableNamesJson(in)},
              {"reference_given", !in.spec.reference.empty()},
              {"warnings", WarningsJson(ParetoWarnings(in))},
              {"metric_units", MetricUnitsJson()}};
}

std::string ParetoReportMarkdown(const json& summary) {
  const json& study = summary["configuration"]["study"];
  std::vector<std::string> objectives;
  for (const json& o : summary["objectives"]) objectives.push_back(o.get<std::string>());
  const std::string method = summary.value("method", "");
  std::ostringstream md;
  md << "# " << study.value("name", "") << ": Pareto front\n\n";
  md << DescriptionMarkdown(summary);
  md << "Objectives (minimised" << (summary.value("normalise", false) ? ", each divided by the passive car's" : "")
     << "): ";
  for (std::size_t j = 0; j < objectives.size(); ++j) md << (j ? ", " : "") << "`" << objectives[j] << "`";
  md << ". Method `" << method << "`"
     << (method == "epsilon" ? " (NLopt `" + summary.value("algorithm", "") + "` per subproblem)" : "") << ": "
     << summary.value("evaluations", 0L) << " evaluations in " << summary.value("units", 0L) << " work units ("
     << Sig(JsonNumber(summary, "search_time_s"), 3) << " s of search in this invocation)"
     << (summary.value("interrupted", false) ? "; **interrupted**: `afcis run STUDY --resume` finishes it" : "")
     << ".\n\nThe front: " << summary.value("front_size", 0L)
     << " non-dominated feasible evaluations (`front.csv`). Hypervolume " << Sig(JsonNumber(summary, "hypervolume"), 6)
     << " against the reference point (";
  const json& reference = summary["reference_point"];
  for (std::size_t j = 0; j < reference.size(); ++j)
    md << (j ? ", " : "") << Sig(reference[j].is_number() ? reference[j].get<double>() : std::nan(""), 6);
  md << ")" << (summary.value("reference_given", false) ? "" : ", the passive car") << ".\n\n";
  const json& knee = summary["knee"];
  if (knee.is_object()) {
    md << "## Knee\n\nFront point " << knee.value("point", 0L) << " (evaluation " << knee.value("evaluation", 0L)
       << "): `afcis simulate knee.toml` reproduces it.\n\n";
    MarkdownTable t({"", "value"});
    for (const json& v : summary["variables"])
      t.Row({"`" + v.get<std::string>() + "`", Sig(JsonNumber(knee["parameters"], v.get<std::string>().c_str()), 6)});
    for (const std::string& o : objectives) t.Row({ObjectiveLabel(summary, o), Sig(JsonNumber(knee["objectives"], o.c_str()), 6)});
    md << t.Render() << "\n";
  }
  md << "## Front\n\n";
  std::vector<std::string> header{"point"};
  for (const json& v : summary["variables"]) header.push_back("`" + v.get<std::string>() + "`");
  for (const std::string& o : objectives) header.push_back(ObjectiveLabel(summary, o));
  MarkdownTable t(header);
  const long knee_point = knee.is_object() ? knee.value("point", -1L) : -1L;
  for (const json& r : summary["front_table"]) {
    const long p = r.value("point", 0L);
    std::vector<std::string> row{std::to_string(p) + (p == knee_point ? " (knee)" : "")};
    for (const json& v : summary["variables"]) row.push_back(Sig(JsonNumber(r["parameters"], v.get<std::string>().c_str()), 5));
    for (const std::string& o : objectives) row.push_back(Sig(JsonNumber(r["objectives"], o.c_str()), 5));
    t.Row(row);
  }
  md << t.Render() << "\n"
     << (summary.value("front_size", 0UL) > summary["front_table"].size()
             ? "Evenly spaced points of the front; all of them in `front.csv`. "
             : "")
     << "Each front point is a simulate study, `front/NNN.toml` (NNN = point); `afcis simulate` of it gives "
        "its metrics.\n\n![front](front.png)\n";
  md << WarningsMarkdown(summary["warnings"]);
  return md.str();
}

}  // namespace afcis
