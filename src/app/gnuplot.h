// Plots are gnuplot scripts written beside their PNG, so a reader can restyle
// and redraw them (`gnuplot NAME.gp`). Data stays in the run's CSV files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace afcis {

struct TraceSeries {
  std::string label;               // legend entry
  std::filesystem::path csv_file;  // a traces.csv (MODEL.md section 6), relative to the plot dir
};

// Writes DIR/NAME.gp drawing the four paper signals (body displacement, body
// acceleration, suspension deflection, tyre deflection) of every series
// overlaid, 2 x 2 panels, and runs gnuplot to make DIR/NAME.png.
void PlotPaperSignals(const std::filesystem::path& dir, const std::string& name,
                      const std::string& title, const std::vector<TraceSeries>& series);

// Runs `gnuplot NAME.gp` in `dir`. Throws std::runtime_error when gnuplot is
// missing or fails (the script stays, so the plot can be drawn later).
void RunGnuplot(const std::filesystem::path& dir, const std::string& script_name);

// Quotes a string for a gnuplot script (single quotes, no escapes inside).
std::string GnuplotQuote(const std::string& text);

}  // namespace afcis
