#include "results/gnuplot.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "base/interrupted.h"
#include "results/atomic_file.h"
#include "results/child_process.h"

namespace afcis {

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\'') {
      out += "''";
    } else if (byte < 0x20 || byte == 0x7F) {
      out += '?';
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string GnuplotDataFile(const std::string& path) {
  const bool plain = !path.empty() && (path.front() == '/' || path.front() == '.');
  return GnuplotQuote(plain ? path : "./" + path);
}

namespace {

// A PNG ends with its IEND chunk: 0000 0000 "IEND" AE42 6082.
bool EndsLikeAPng(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char tail[8] = {};
  in.seekg(-8, std::ios::end);
  return in.read(tail, sizeof tail) && std::memcmp(tail, "IEND\xAE\x42\x60\x82", 8) == 0;
}

}  // namespace

bool RunGnuplot(const std::filesystem::path& dir, const std::string& script_name) {
  if (StopRequested().load()) {
    std::fprintf(stderr, "afcis: warning: interrupted: %s not drawn (`afcis report RUN_DIR` draws it)\n",
                 (dir / script_name).c_str());
    return false;
  }
  // No shell: gnuplot gets the script name as its one argument, in `dir`.
  const auto result = RunProgram({"gnuplot", script_name}, dir, /*capture_output=*/false);
  // gnuplot exits 0 with a cut PNG when the disk fills: remove what it wrote
  // (each script draws NAME.png), so no half-written file is left.
  const std::filesystem::path png = dir / std::filesystem::path(script_name).replace_extension(".png");
  std::error_code ec;
  if (result && result->exit_code == 0 && std::filesystem::exists(png, ec) && !EndsLikeAPng(png)) {
    std::filesystem::remove(png, ec);
    std::fprintf(stderr, "afcis: warning: gnuplot %s left %s incomplete (no space left on device?) and it was "
                 "removed; the plot can be drawn later with `gnuplot %s`\n",
                 (dir / script_name).c_str(), png.c_str(), script_name.c_str());
    return false;
  }
  if (result && result->exit_code == 0) return true;
  // The data is safe in the run's CSV files: a missing plot is a warning.
  std::fprintf(stderr,
               "afcis: warning: gnuplot %s on %s; the plot can be drawn later "
               "with `gnuplot %s` (Debian package gnuplot-nox)\n",
               result ? ("failed (exit status " + std::to_string(result->exit_code) + ")").c_str()
                      : "could not be started",
               (dir / script_name).c_str(), script_name.c_str());
  return false;
}

namespace {

std::string FormatHz(double hz) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g Hz", hz);
  return buf;
}

std::string Preamble(const std::string& name, const std::string& size) {
  return "set terminal pngcairo size " + size + " font ',10' noenhanced\n" +
         "set output " + GnuplotQuote(name + ".png") + "\n" +
         "set datafile separator ','\nset grid\nset key top right\n";
}

}  // namespace

void PlotPsd(const std::filesystem::path& dir, const std::string& name, const std::string& title,
             const std::string& csv_file, const std::vector<std::string>& labels,
             const std::string& ylabel, double band_low, double band_high, double mode_hz,
             double max_hz) {
  std::ostringstream gp;
  gp << "# Welch PSD around the first mode: redraw with `gnuplot " << name << ".gp`\n"
     << Preamble(name, "1100,700") << "set title " << GnuplotQuote(title) << "\n"
     << "set xlabel 'frequency (Hz)'\nset ylabel " << GnuplotQuote(ylabel) << "\n"
     << "set logscale y\nset format y '%.0e'\nset xrange [0:" << max_hz << "]\n"
     << "set obj 1 rect from " << band_low << ", graph 0 to " << band_high
     << ", graph 1 fc rgb '#eeeeee' behind\n"
     << "set arrow 1 from " << mode_hz << ", graph 0 to " << mode_hz
     << ", graph 1 nohead dt 2 lc rgb 'black'\n"
     << "set label 1 " << GnuplotQuote("first mode " + FormatHz(mode_hz))
     << " at " << mode_hz << ", graph 0.95 offset 1,0\n"
     << "plot ";
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (i) gp << ", \\\n     ";
    gp << GnuplotDataFile(csv_file) << " using 1:" << i + 2 << " with lines lw 1.5 title "
       << GnuplotQuote(labels[i]);
  }
  gp << "\n";
  WriteFileAtomically(dir / (name + ".gp"), gp.str());
  RunGnuplot(dir, name + ".gp");
}

void PlotHistory(const std::filesystem::path& dir, const std::string& name,
                 const std::string& title, const std::string& csv_file, const std::string& x,
                 const std::string& y) {
  std::ostringstream gp;
  gp << "# Objective history: redraw with `gnuplot " << name << ".gp`\n"
     << Preamble(name, "1100,600") << "set title " << GnuplotQuote(title) << "\n"
     << "set xlabel " << GnuplotQuote(x) << "\nset ylabel " << GnuplotQuote(y) << "\n"
     << "best = 1e300\nmin(a, b) = a < b ? a : b\n"
     << "plot " << GnuplotDataFile(csv_file) << " using (column(" << GnuplotQuote(x) << ")):(column("
     << GnuplotQuote(y) << ")) with points pt 7 ps 0.5 title 'evaluation', \\\n     "
     << GnuplotDataFile(csv_file) << " using (column(" << GnuplotQuote(x)
     << ")):(best = min(best, column(" << GnuplotQuote(y)
     << "))) with steps lw 2 title 'best so far'\n";
  WriteFileAtomically(dir / (name + ".gp"), gp.str());
  RunGnuplot(dir, name + ".gp");
}

void PlotPaperSignals(const std::filesystem::path& dir, const std::string& name,
                      const std::string& title, const std::vector<TraceSeries>& series) {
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
  std::ostringstream gp;
  gp << "# Four paper signals (Zain et al. 2008, Fig. 6): redraw with `gnuplot " << name
     << ".gp`\n"
     << "set terminal pngcairo size 1400,900 font ',10' noenhanced\n"
     << "set output " << GnuplotQuote(name + ".png") << "\n"
     << "set datafile separator ','\n"
     << "set key top right\nset grid\n"
     << "set multiplot layout 2,2 title " << GnuplotQuote(title) << "\n";
  for (const Panel& p : panels) {
    gp << "set xlabel 'time (s)'\nset ylabel " << GnuplotQuote(p.ylabel) << "\nplot ";
    for (std::size_t i = 0; i < series.size(); ++i) {
      if (i) gp << ", \\\n     ";
      gp << GnuplotDataFile(series[i].csv_file.string()) << " using 'time_s':(column('" << p.column
         << "')*" << p.scale << ") with lines lw 1.5 title " << GnuplotQuote(series[i].label);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  WriteFileAtomically(dir / (name + ".gp"), gp.str());
  RunGnuplot(dir, name + ".gp");
}

}  // namespace afcis
