#include "app/report_markdown.h"

#include "app/paper/paper_reproduction.h"
#include "base/number_text.h"
#include "results/compare_report.h"
#include "results/fit_report.h"
#include "results/frequency_report.h"
#include "results/pareto_report.h"
#include "results/report_table.h"
#include "results/run_warnings.h"
#include "results/summary_json.h"
#include "results/sweep_report.h"
#include "results/tune_report.h"

namespace afcis {
namespace {

using json = nlohmann::json;

std::string Title(const json& summary) {
  const json& study = summary["configuration"]["study"];
  std::string md = "# " + study.value("name", "") + "\n\n";
  return md + DescriptionMarkdown(summary);
}

// One simulation: its outcome; the metrics are in summary.json.
std::string SimulateReportMarkdown(const json& summary) {
  std::string md = Title(summary);
  const json& outcome = summary["outcome"];
  if (outcome.value("diverged", false))
    md += "**Diverged** at t = " + SignificantText(JsonNumber(outcome, "divergence_time_s"), 6) + " s (" +
          outcome.value("reason", "") + "): the simulation stopped there; the metrics in `summary.json` are over the " +
          std::to_string(outcome.value("rows", 0L)) + " samples before it, not a result of the whole run.\n\n";
  return md + WarningsMarkdown(summary["warnings"]) +
         "One simulation: see `summary.json` for every metric.\n\n![four signals](signals.png)\n";
}

// A CSV road anywhere in the study (its own or a variant's) is a file outside RUN_DIR.
bool NamesACsvRoad(const json& configuration) {
  if (configuration["road"].value("type", "") == "csv") return true;
  for (const json& v : configuration.value("variants", json::array()))
    if (v.value("road.type", "") == "csv" || v.contains("road.path")) return true;
  return false;
}

std::optional<std::string> PaperReport(const json& summary, const std::filesystem::path& run_dir) {
  if (NamesACsvRoad(summary["configuration"])) return std::nullopt;
  return PaperReportMarkdown(LoadStudy(run_dir / "study.toml"), summary);
}

}  // namespace

std::optional<std::string> ReportMarkdownOf(const json& summary, const std::filesystem::path& run_dir) {
  // Stopped before there was anything to keep (run_command.cc).
  if (summary.value("interrupted", json()).is_string())
    return Title(summary) + "**Interrupted** before there was anything to keep: " +
           summary["interrupted"].get<std::string>() + ".\n";
  const std::string kind = summary.value("kind", "");
  if (kind == "simulate") return SimulateReportMarkdown(summary);
  if (kind == "compare") {
    if (summary.contains("reproduction")) return PaperReport(summary, run_dir);
    return CompareReportMarkdown(summary);
  }
  if (kind == "tune") return TuneReportMarkdown(summary);
  if (kind == "sweep") return SweepReportMarkdown(summary);
  if (kind == "fit") return FitReportMarkdown(summary);
  if (kind == "frequency") return FrequencyReportMarkdown(summary);
  if (kind == "pareto") return ParetoReportMarkdown(summary);
  return std::nullopt;
}

}  // namespace afcis
