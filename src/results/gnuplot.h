// Plots are data: each is a JSON object {"type", "name", then the type's
// fields} (titles, labels, data file names, numbers), and its gnuplot script
// is built from that object alone (results/plot_spec.h), every string quoted
// (GnuplotQuote) and every data file name made safe (GnuplotDataFile). The
// script is written beside its PNG, so a reader can restyle and redraw it
// (`gnuplot NAME.gp`); `afcis report` redraws from the objects recorded in
// summary.json and never runs a script it finds in a folder. Data stays in
// the run's CSV files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "base/json.h"

namespace afcis {

struct TraceSeries {
  std::string label;               // legend entry
  std::filesystem::path csv_file;  // a traces.csv (docs/model.md section 6), relative to the plot dir
};

// Draws DIR/NAME.png (script DIR/NAME.gp) of the four paper signals (body
// displacement, body acceleration, suspension deflection, tyre deflection) of
// every series overlaid, 2 x 2 panels.
void PlotPaperSignals(const std::filesystem::path& dir, const std::string& name,
                      const std::string& title, const std::vector<TraceSeries>& series);

// The PSD columns of `csv_file` (frequency_hz, then one column per label) on a
// log scale up to `max_hz`, with the band [band_low, band_high] shaded and
// `mode_hz` marked.
void PlotPsd(const std::filesystem::path& dir, const std::string& name, const std::string& title,
             const std::string& csv_file, const std::vector<std::string>& labels,
             const std::string& ylabel, double band_low, double band_high, double mode_hz,
             double max_hz);

// Column `y` against column `x` of `csv_file` (points), with the running
// minimum of y as a line.
void PlotHistory(const std::filesystem::path& dir, const std::string& name,
                 const std::string& title, const std::string& csv_file, const std::string& x,
                 const std::string& y);

// The data files a script reads, as gnuplot opens them (relative to the plot's folder).
using PlotDataFiles = std::vector<std::string>;

// The scripts of the plot types above and of the paper's shaper sensitivity
// ({"types": [...]}, reading sensitivity.csv and closed_loop.csv), from their
// JSON objects; `output` is the PNG the script writes. Throw on a missing or
// mistyped field (std::exception).
std::string SignalsScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files);
std::string PsdScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files);
std::string HistoryScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files);
std::string SensitivityScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files);

// Quotes a string for a gnuplot script so that it cannot end the string or the
// command: single quotes with '' for a quote (gnuplot's only escape there), and
// every control character (newline, carriage return, NUL, ...) replaced by '?'
// (gnuplot ends a command at a line end, even inside an unterminated string),
// as is a quote gnuplot cannot read back there: the first character, or one
// right after another quote (gnuplot 5.4 reads a doubled quote as a quote only
// after another character; else the string ends, and a second one begins).
std::string GnuplotQuote(const std::string& text);

// A data file name for a plot command: quoted as above, and never starting with
// '<' or '|' (gnuplot would run the rest as a shell command): "./" is put before
// a relative name.
std::string GnuplotDataFile(const std::string& path);

// GnuplotDataFile(path), with the name gnuplot will open added to `files`.
std::string PlotDataFile(PlotDataFiles& files, const std::string& path);

// A JSON number as script text ("NaN" for null: JSON has no NaN).
double PlotNumber(const nlohmann::json& value);

}  // namespace afcis
