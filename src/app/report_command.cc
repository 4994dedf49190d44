#include "app/report_command.h"

#include <cstdio>

#include "app/report_markdown.h"
#include "base/bounded_input.h"
#include "base/json.h"
#include "results/atomic_file.h"
#include "results/plot_manifest.h"
#include "results/plot_spec.h"
#include "study/study_error.h"

namespace afcis {

namespace fs = std::filesystem;

namespace {

// A regular file of RUN_DIR itself: not a link to a file elsewhere.
bool OwnFile(const fs::path& run_dir, const char* name) {
  std::error_code ec;
  const fs::path file = fs::canonical(run_dir / name, ec);
  return !ec && fs::is_regular_file(file) && file.parent_path() == fs::canonical(run_dir, ec) && !ec;
}

}  // namespace

int RunReport(const fs::path& run_dir, bool quiet) {
  const fs::path summary_file = run_dir / "summary.json";
  nlohmann::json summary;
  if (OwnFile(run_dir, "summary.json")) {
    try {
      summary = ParseBoundedJson(ReadRegularFile(summary_file, kMaxSummaryBytes));
    } catch (const std::runtime_error& e) {
      throw StudyError(std::string(e.what()) + ": not rebuilt");
    }
  }
  if (!summary.is_object() || !summary.contains("kind") ||
      !(summary.contains("plots") || summary.contains("plot_scripts")) ||
      !summary.contains("configuration") || !OwnFile(run_dir, "study.toml"))
    throw StudyError(run_dir.string() +
                     ": not a run folder (a run folder holds the summary.json and study.toml "
                     "that `afcis run` wrote, as files of that folder, not links to files elsewhere)");
  std::optional<std::string> md;
  try {
    md = ReportMarkdownOf(summary, run_dir);
  } catch (const std::exception& e) {
    throw StudyError(summary_file.string() + ": not a summary.json that `afcis run` wrote (" + e.what() +
                     "): nothing rebuilt");
  }
  if (md) WriteFileAtomically(run_dir / "report.md", *md);
  int drawn = 0, failed = 0;
  // An earlier afcis recorded its plots as scripts to run: none is run now.
  if (!summary.contains("plots")) {
    std::fprintf(stderr, "afcis: warning: %s records its plots as scripts (an earlier afcis): not drawn, "
                 "`afcis run` the study again to draw them\n", summary_file.c_str());
    ++failed;
  }
  for (const ManifestPlot& p : CheckPlotManifest(summary.value("plots", nlohmann::json()), run_dir)) {
    std::string problem = p.problem;
    if (problem.empty()) {
      try {
        (DrawPlot(p.script.parent_path(), p.plot, run_dir) ? drawn : failed)++;
        continue;
      } catch (const std::exception& e) {
        problem = std::string("not a plot afcis draws (") + e.what() + ")";
      }
    }
    std::fprintf(stderr, "afcis: warning: %s: %s: not drawn\n", p.script.c_str(), problem.c_str());
    ++failed;
  }
  if (!quiet)
    std::printf("%s: report.md %s, %d plot(s) redrawn%s; read %s\n", run_dir.c_str(),
                md ? "rebuilt from the run's own files" : "kept (a paper study with CSV roads: they live outside the run folder)",
                drawn, failed ? (", " + std::to_string(failed) + " not drawn").c_str() : "",
                (run_dir / "report.md").c_str());
  return failed ? 1 : 0;
}

}  // namespace afcis
