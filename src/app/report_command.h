// `afcis report RUN_DIR`: rebuild a finished run's report.md from its
// summary.json (report_markdown.h) and redraw its plots. A run folder holds the
// summary.json (with its kind, configuration and plot_scripts) and study.toml
// that `afcis run` wrote; anything else is refused (StudyError, exit 2).
// Nothing outside RUN_DIR is read or run: only the scripts the run wrote and
// recorded, each only if unchanged (plot_manifest.h), each in its own folder
// inside RUN_DIR, without a shell.
#pragma once

#include <filesystem>

namespace afcis {

// Returns the exit status: 0 when every plot was drawn, 1 when one failed.
int RunReport(const std::filesystem::path& run_dir, bool quiet);

}  // namespace afcis
