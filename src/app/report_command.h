// `afcis report RUN_DIR`: rebuild a finished run's report.md from its
// summary.json (report_markdown.h) and redraw its plots. A run folder holds the
// summary.json (with its kind, configuration and plots) and study.toml that
// `afcis run` wrote; anything else is refused (StudyError, exit 2). Nothing
// outside RUN_DIR is read, and nothing in it is run: each plot's script is
// built again from the plot object summary.json records (plot_manifest.h,
// plot_spec.h) and drawn in its own folder inside RUN_DIR, without a shell, its
// PNG written to a temporary file and renamed (a planted link is replaced).
#pragma once

#include <filesystem>

namespace afcis {

// Returns the exit status: 0 when every plot was drawn, 1 when one failed.
int RunReport(const std::filesystem::path& run_dir, bool quiet);

}  // namespace afcis
