// A plot as data (results/gnuplot.h): {"type": "signals" | "psd" | "history" |
// "sensitivity" | "bode" | "sweep" | "pareto_front" | "fit", "name": NAME, then
// the type's fields}. DrawPlot builds the script from the object alone, writes
// it as DIR/NAME.gp (its first line "#afcis-plot " and the object, so that the
// run's summary.json can record it: plot_manifest.h) and draws DIR/NAME.png.
// gnuplot runs a copy of the script made for the occasion (in a private
// temporary file), never the file in DIR, and writes a temporary PNG that is
// renamed into place: a NAME.png that is a link is replaced, never written
// through. The data files the script reads are checked first: a file that
// exists must be a regular file inside `root` (a FIFO would hang gnuplot; a link
// out of the folder would draw a file elsewhere).
#pragma once

#include <filesystem>
#include <string>

#include "base/json.h"
#include "results/gnuplot.h"

namespace afcis {

// The script of `plot` writing `output`; throws on an unknown type or a
// missing or mistyped field (std::exception).
std::string PlotScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files);

// The first line of DIR/NAME.gp before the plot's JSON object.
inline constexpr std::string_view kPlotLinePrefix = "#afcis-plot ";

// Writes DIR/NAME.gp and draws DIR/NAME.png (root: DIR when empty). When the
// plot cannot be drawn (gnuplot missing or failing, a data file refused, an
// interrupt), prints a warning and returns false: the script and its data
// stay, so the plot can be drawn later; the run is not lost for a picture.
// Throws (std::exception) on a plot object it cannot build a script from.
bool DrawPlot(const std::filesystem::path& dir, const nlohmann::json& plot,
              const std::filesystem::path& root = {});

}  // namespace afcis
