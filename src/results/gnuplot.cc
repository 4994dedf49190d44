#include "results/gnuplot.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "results/plot_spec.h"

namespace afcis {

using json = nlohmann::json;

namespace {

// The text between the quotes as gnuplot reads it back: control characters as
// '?', and a quote gnuplot cannot read in a single-quoted string as '?' too.
// gnuplot 5.4 takes '' as a quote only after a character that is not a quote:
// a quote first in the string ends it, and of four quotes after a letter the
// third ends it (and the fourth starts another string).
std::string AsGnuplotReadsIt(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    const bool unreadable_quote = c == '\'' && (out.empty() || out.back() == '\'');
    out += byte < 0x20 || byte == 0x7F || unreadable_quote ? '?' : c;
  }
  return out;
}

std::string SafeDataPath(const std::string& path) {
  const bool plain = !path.empty() && (path.front() == '/' || path.front() == '.');
  return plain ? path : "./" + path;
}

}  // namespace

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : AsGnuplotReadsIt(text)) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string GnuplotDataFile(const std::string& path) { return GnuplotQuote(SafeDataPath(path)); }

std::string PlotDataFile(PlotDataFiles& files, const std::string& path) {
  files.push_back(AsGnuplotReadsIt(SafeDataPath(path)));
  return GnuplotDataFile(path);
}

double PlotNumber(const json& value) { return value.is_null() ? NAN : value.get<double>(); }

namespace {

std::string FormatHz(double hz) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g Hz", hz);
  return buf;
}

std::string Preamble(const std::string& output, const std::string& size) {
  return "set terminal pngcairo size " + size + " font ',10' noenhanced\n" +
         "set output " + GnuplotQuote(output) + "\n" +
         "set datafile separator ','\nset grid\nset key top right\n";
}

std::string Text(const json& plot, const char* key) { return plot.at(key).get<std::string>(); }

}  // namespace

std::string PsdScript(const json& plot, const std::string& output, PlotDataFiles& files) {
  const std::string name = Text(plot, "name"), csv = Text(plot, "csv");
  const double mode_hz = PlotNumber(plot.at("mode_hz"));
  std::ostringstream gp;
  gp << "# Welch PSD around the first mode: redraw with `gnuplot " << GnuplotQuote(name + ".gp") << "`\n"
     << Preamble(output, "1100,700") << "set title " << GnuplotQuote(Text(plot, "title")) << "\n"
     << "set xlabel 'frequency (Hz)'\nset ylabel " << GnuplotQuote(Text(plot, "ylabel")) << "\n"
     << "set logscale y\nset format y '%.0e'\nset xrange [0:" << PlotNumber(plot.at("max_hz")) << "]\n"
     << "set obj 1 rect from " << PlotNumber(plot.at("band_low")) << ", graph 0 to "
     << PlotNumber(plot.at("band_high")) << ", graph 1 fc rgb '#eeeeee' behind\n"
     << "set arrow 1 from " << mode_hz << ", graph 0 to " << mode_hz
     << ", graph 1 nohead dt 2 lc rgb 'black'\n"
     << "set label 1 " << GnuplotQuote("first mode " + FormatHz(mode_hz))
     << " at " << mode_hz << ", graph 0.95 offset 1,0\n"
     << "plot ";
  const json& labels = plot.at("labels");
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (i) gp << ", \\\n     ";
    gp << PlotDataFile(files, csv) << " using 1:" << i + 2 << " with lines lw 1.5 title "
       << GnuplotQuote(labels.at(i).get<std::string>());
  }
  gp << "\n";
  return gp.str();
}

void PlotPsd(const std::filesystem::path& dir, const std::string& name, const std::string& title,
             const std::string& csv_file, const std::vector<std::string>& labels,
             const std::string& ylabel, double band_low, double band_high, double mode_hz,
             double max_hz) {
  DrawPlot(dir, {{"type", "psd"}, {"name", name}, {"title", title}, {"csv", csv_file}, {"labels", labels},
                 {"ylabel", ylabel}, {"band_low", band_low}, {"band_high", band_high}, {"mode_hz", mode_hz},
                 {"max_hz", max_hz}});
}

std::string HistoryScript(const json& plot, const std::string& output, PlotDataFiles& files) {
  const std::string name = Text(plot, "name"), csv = Text(plot, "csv"), x = Text(plot, "x"),
                    y = Text(plot, "y");
  std::ostringstream gp;
  gp << "# Objective history: redraw with `gnuplot " << GnuplotQuote(name + ".gp") << "`\n"
     << Preamble(output, "1100,600") << "set title " << GnuplotQuote(Text(plot, "title")) << "\n"
     << "set xlabel " << GnuplotQuote(x) << "\nset ylabel " << GnuplotQuote(y) << "\n"
     << "best = 1e300\nmin(a, b) = a < b ? a : b\n"
     << "plot " << PlotDataFile(files, csv) << " using (column(" << GnuplotQuote(x) << ")):(column("
     << GnuplotQuote(y) << ")) with points pt 7 ps 0.5 title 'evaluation', \\\n     "
     << PlotDataFile(files, csv) << " using (column(" << GnuplotQuote(x)
     << ")):(best = min(best, column(" << GnuplotQuote(y)
     << "))) with steps lw 2 title 'best so far'\n";
  return gp.str();
}

void PlotHistory(const std::filesystem::path& dir, const std::string& name,
                 const std::string& title, const std::string& csv_file, const std::string& x,
                 const std::string& y) {
  DrawPlot(dir, {{"type", "history"}, {"name", name}, {"title", title}, {"csv", csv_file}, {"x", x}, {"y", y}});
}

std::string SignalsScript(const json& plot, const std::string& output, PlotDataFiles& files) {
  struct Panel {
    const char* column;
    const char* ylabel;
    double scale;
  };
  // Columns of the docs/model.md section 6 header, by name; displacements in mm.
  const Panel panels[] = {{"body_disp_m", "body displacement (mm)", 1e3},
                          {"body_acc_mps2", "body acceleration (m/s^2)", 1.0},
                          {"susp_defl_m", "suspension deflection (mm)", 1e3},
                          {"tyre_defl_m", "tyre deflection (mm)", 1e3}};
  const json& series = plot.at("series");
  std::ostringstream gp;
  gp << "# Four paper signals (Zain et al. 2008, Fig. 6): redraw with `gnuplot "
     << GnuplotQuote(Text(plot, "name") + ".gp") << "`\n"
     << "set terminal pngcairo size 1400,900 font ',10' noenhanced\n"
     << "set output " << GnuplotQuote(output) << "\n"
     << "set datafile separator ','\n"
     << "set key top right\nset grid\n"
     << "set multiplot layout 2,2 title " << GnuplotQuote(Text(plot, "title")) << "\n";
  for (const Panel& p : panels) {
    gp << "set xlabel 'time (s)'\nset ylabel " << GnuplotQuote(p.ylabel) << "\nplot ";
    for (std::size_t i = 0; i < series.size(); ++i) {
      if (i) gp << ", \\\n     ";
      gp << PlotDataFile(files, Text(series.at(i), "csv")) << " using 'time_s':(column('" << p.column
         << "')*" << p.scale << ") with lines lw 1.5 title " << GnuplotQuote(Text(series.at(i), "label"));
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
}

void PlotPaperSignals(const std::filesystem::path& dir, const std::string& name,
                      const std::string& title, const std::vector<TraceSeries>& series) {
  json list = json::array();
  for (const TraceSeries& s : series) list.push_back({{"label", s.label}, {"csv", s.csv_file.string()}});
  DrawPlot(dir, {{"type", "signals"}, {"name", name}, {"title", title}, {"series", list}});
}

std::string SensitivityScript(const json& plot, const std::string& output, PlotDataFiles& files) {
  const json& types = plot.at("types");
  std::ostringstream gp;
  gp << "# Shaper sensitivity: redraw with `gnuplot sensitivity.gp`\n"
     << "set terminal pngcairo size 1400,600 font ',10' noenhanced\n"
     << "set output " << GnuplotQuote(output) << "\nset datafile separator ','\nset grid\n"
     << "set multiplot layout 1,2\n"
     << "set title 'Residual vibration of the impulse sequence (docs/model.md section 3)'\n"
     << "set xlabel 'mode frequency / design frequency'\nset ylabel 'V (-)'\n"
     << "set arrow 1 from graph 0, first 0.05 to graph 1, first 0.05 nohead dt 2\nplot ";
  for (std::size_t i = 0; i < types.size(); ++i)
    gp << (i ? ", " : "") << PlotDataFile(files, "sensitivity.csv") << " using 1:" << i + 2
       << " with lines lw 2 title " << GnuplotQuote(types.at(i).get<std::string>());
  gp << "\nunset arrow 1\nset title 'Closed loop, nonlinear plant: RMS body acceleration'\n"
     << "set xlabel 'shaper frequency error (%)'\nset ylabel 'RMS body acceleration (m/s^2)'\nplot ";
  for (std::size_t i = 0; i < types.size(); ++i)
    gp << (i ? ", " : "") << PlotDataFile(files, "closed_loop.csv") << " using ($1*100):" << i + 2
       << " with linespoints lw 2 title " << GnuplotQuote(types.at(i).get<std::string>());
  gp << "\nunset multiplot\n";
  return gp.str();
}

}  // namespace afcis
