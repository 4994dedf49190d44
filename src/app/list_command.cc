#include "app/list_command.h"

#include <fnmatch.h>

#include <cmath>
#include <cstdio>

#include "app/run_command.h"
#include "base/bounded_input.h"
#include "base/json.h"
#include "base/number_text.h"
#include "results/catalog.h"
#include "results/run_folder.h"
#include "study/study_error.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

std::string StatusNow(const RunRow& r, const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "missing";
  const LockState lock = ReadRunLock(dir);
  if (r.status == "running" && (lock == LockState::kNone || lock == LockState::kDead)) return "killed";
  return r.status;
}

std::string EvaluationsText(const RunRow& r, const fs::path& dir) {
  if (r.kind != "fit") return std::to_string(r.evaluations);
  nlohmann::json summary;
  try {
    summary = ParseBoundedJson(ReadRegularFile(dir / "summary.json", kMaxSummaryBytes));
  } catch (const std::runtime_error&) {
    return "-";  // not a file afcis wrote (a FIFO is not read)
  }
  if (summary.is_object() && summary.contains("iterations") && summary["iterations"].is_number())
    return std::to_string(summary["iterations"].get<long>()) + " it";
  return "-";
}

}  // namespace

int RunList(const fs::path& results_root, const std::string& study_glob) {
  const fs::path file = results_root / "catalog.sqlite";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw StudyError("--results " + results_root.string() + ": " +
                     (fs::is_directory(results_root, ec) ? "holds no catalog.sqlite (no run was made there)"
                                                         : "no such folder"));
  const Catalog catalog(file, CatalogAccess::kReadOnly);
  std::printf("%-34s %-28s %-9s %-12s %8s %12s %-21s %s\n", "run", "study", "kind", "status", "evals", "best J",
              "started (UTC)", "directory");
  for (const RunRow& r : catalog.ListRuns()) {
    if (!study_glob.empty() && ::fnmatch(study_glob.c_str(), r.study.c_str(), 0) != 0) continue;
    const fs::path dir = RunDirOf(results_root, r.run_dir);
    // The objective J of a tune or a sweep with [objective]; the other kinds
    // store a metric there (compare: RMS acceleration), not an objective.
    const bool has_objective = r.kind == "tune" || r.kind == "sweep";
    const std::string best =
        !has_objective || std::isnan(r.best_objective) ? "-" : SignificantText(r.best_objective, 6);
    std::printf("%-34s %-28s %-9s %-12s %8s %12s %-21s %s\n", r.run_id.c_str(), r.study.c_str(), r.kind.c_str(),
                StatusNow(r, dir).c_str(), EvaluationsText(r, dir).c_str(), best.c_str(), r.started.c_str(),
                dir.c_str());
  }
  return 0;
}

}  // namespace afcis
