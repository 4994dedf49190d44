// The gnuplot scripts a run wrote, recorded in its summary.json ("plot_scripts":
// [{"path": "variants/AFC/signals.gp", "fnv1a64": "..."}]) so that `afcis report`
// redraws exactly those, unchanged, and nothing else it finds in a folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "base/json.h"

namespace afcis {

// Every *.gp file under run_dir (paths relative to it, sorted) with its hash.
nlohmann::json PlotManifest(const std::filesystem::path& run_dir);

struct ManifestScript {
  std::filesystem::path file;  // inside run_dir
  std::string problem;         // empty: the script is as the run wrote it
};

// The scripts a manifest lists, each checked: a relative path without "..",
// inside run_dir once symbolic links are resolved, a regular file whose hash is
// the recorded one. A script that fails a check says why in `problem`.
std::vector<ManifestScript> CheckPlotManifest(const nlohmann::json& manifest,
                                              const std::filesystem::path& run_dir);

}  // namespace afcis
