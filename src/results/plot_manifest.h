// The plots a run drew, recorded in its summary.json ("plots": [{"script":
// "variants/AFC/signals.gp", "plot": {...}}], plot_spec.h) so that `afcis
// report` redraws exactly those from the recorded objects: it builds each
// script again and runs no file it finds in the folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "base/json.h"

namespace afcis {

// Every DrawPlot script under run_dir (paths relative to it, sorted) with the
// plot object its first line records. Reads only that line of regular files.
nlohmann::json PlotManifest(const std::filesystem::path& run_dir);

struct ManifestPlot {
  std::filesystem::path script;  // inside run_dir
  nlohmann::json plot;           // its "name" the script's
  std::string problem;           // empty: the plot can be drawn
};

// The plots a manifest lists, each checked: a relative path without "..", its
// folder a folder inside run_dir (no link out of it), the script's name a plain
// name, a plot object. A plot that fails a check says why in `problem`.
std::vector<ManifestPlot> CheckPlotManifest(const nlohmann::json& manifest, const std::filesystem::path& run_dir);

}  // namespace afcis
