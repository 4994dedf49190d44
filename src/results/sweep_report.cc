#include "results/sweep_report.h"

#include <sstream>

#include "results/report_table.h"
#include "results/summary_json.h"

namespace afcis {
namespace {

using json = nlohmann::json;

std::string WithUnit(const std::string& name, const std::string& unit) {
  return unit.empty() || unit == "-" ? name : name + " (" + unit + ")";
}

std::string ValueText(const json& x) {
  if (x.is_string()) return x.get<std::string>();
  return x.is_number() ? Sig(x.get<double>(), 6) : std::string("-");
}

std::string FeasibilityMarkdown(const json& summary) {
  const long feasible = summary.value("feasible_points", 0L), infeasible = summary.value("infeasible_points", 0L);
  std::ostringstream md;
  md << "## Feasibility\n\n" << feasible << " of " << feasible + infeasible << " points feasible ("
     << summary.value("feasible_rule", "") << "); " << infeasible << " infeasible"
     << (infeasible ? ", drawn as red crosses in `sweep.png`." : ".") << "\n\n";
  if (infeasible == 0) return md.str();
  MarkdownTable t({"variable", "infeasible points span"});
  for (const json& v : summary["variables"]) {
    const std::string path = v.value("path", "");
    const json& r = summary["infeasible_ranges"][path];
    std::string span;
    if (r.contains("values")) {
      for (const auto& x : r["values"]) span += (span.empty() ? "" : ", ") + ValueText(x);
    } else {
      const std::string unit = v.value("unit", "");
      span = Sig(JsonNumber(r, "min"), 6) + " to " + Sig(JsonNumber(r, "max"), 6) +
             (unit.empty() || unit == "-" ? "" : " " + unit);
    }
    t.Row({"`" + path + "`", span});
  }
  md << t.Render() << "\n";
  return md.str();
}

}  // namespace

std::string SweepReportMarkdown(const json& summary) {
  const json& study = summary["configuration"]["study"];
  const std::string ranked = summary.value("ranked_by", "");
  const bool complete = summary.value("complete", false);
  std::ostringstream md;
  md << "# " << study.value("name", "") << ": sweep\n\n" << DescriptionMarkdown(summary)
     << summary.value("method", "") << " design, " << summary.value("points", 0L) << " points ("
     << summary.value("points_stored", 0L) << " stored, " << summary.value("points_this_run", 0L)
     << " computed by this invocation in " << Sig(JsonNumber(summary, "sweep_time_s"), 3) << " s, "
     << summary.value("diverged_points", 0L) << " diverged)"
     << (complete ? "" : "; **incomplete**: `afcis run STUDY --resume` finishes it") << ". Ranked by `" << ranked
     << "` (lower is better). " << summary.value("road", "") << "\n\n";
  std::vector<std::string> header{"", "point"};
  for (const json& v : summary["variables"]) header.push_back(WithUnit(v.value("path", ""), v.value("unit", "")));
  header.push_back(WithUnit(ranked, summary.value("ranked_unit", "")));
  MarkdownTable t(header);
  for (const char* label : {"best", "worst"}) {
    const json& p = summary[label];
    if (!p.is_object()) continue;
    std::vector<std::string> row{label, std::to_string(p.value("point", 0L))};
    for (const json& v : summary["variables"]) row.push_back(ValueText(p["parameters"][v.value("path", "")]));
    row.push_back(Sig(ranked == "objective" ? JsonNumber(p, "objective") : JsonNumber(p["metrics"], ranked.c_str()), 6));
    t.Row(row);
  }
  md << t.Render() << "\n" << FeasibilityMarkdown(summary) << "All points: `points.csv`.\n\n"
     << (complete ? "![sweep](sweep.png)\n" : "");
  return md.str();
}

}  // namespace afcis
