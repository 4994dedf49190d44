// Bode plots of a frequency run: per output (rows: body displacement, body
// acceleration, suspension deflection, tyre deflection) the gain in dB and the
// phase in degrees (columns) against log frequency, every variant overlaid in its
// own colour, the passive car dashed; "linear" as lines, "sine" as points. Drawn
// from the long-form frequency.csv (results/frequency_report.h) by a gnuplot
// script written beside the PNG.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "results/gnuplot.h"

namespace afcis {

// The variants in the order of frequency.csv, whose rows are grouped by variant,
// then method (linear, sine), then output (kResponseOutputList order): the script
// reads each series by its row range (`every`), so gnuplot reads the file once
// per series only up to that series' end instead of filtering all of it.
struct BodeVariant {
  std::string name;   // "passive" is drawn dashed
  int linear_points;  // 0 without the linear method
  int sine_points;    // 0 without the sine method
};

// Writes DIR/NAME.gp (reading `csv_file`, relative to DIR) and runs gnuplot to
// make DIR/NAME.png; a missing gnuplot is a warning (DrawPlot). phase_span_deg:
// per output, the extent of the plotted phases, for tics at a multiple of 90 degrees.
void PlotBode(const std::filesystem::path& dir, const std::string& name, const std::string& title,
              const std::string& csv_file, const std::vector<BodeVariant>& variants,
              const std::array<double, 4>& phase_span_deg);

// The script of a "bode" plot object (PlotBode's arguments as JSON: plot_spec.h).
std::string BodeScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files);

}  // namespace afcis
