#include "app/gnuplot.h"

#include <sys/wait.h>

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "app/atomic_file.h"

namespace afcis {

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void RunGnuplot(const std::filesystem::path& dir, const std::string& script_name) {
  const std::string command = "cd " + GnuplotQuote(dir.string()) + " && gnuplot " +
                              GnuplotQuote(script_name) + " 2>&1";
  // gnuplot quoting matches POSIX sh single quotes except for the '' escape,
  // which sh reads as two adjacent quoted strings: the same text.
  const int status = std::system(command.c_str());
  if (status != 0) {
    throw std::runtime_error("gnuplot failed on " + (dir / script_name).string() +
                             " (exit status " + std::to_string(WEXITSTATUS(status)) +
                             "); is gnuplot installed (Debian package gnuplot-nox)?");
  }
}

void PlotPaperSignals(const std::filesystem::path& dir, const std::string& name,
                      const std::string& title, const std::vector<TraceSeries>& series) {
  struct Panel {
    const char* column;
    const char* ylabel;
    double scale;
  };
  // Columns of the MODEL.md section 6 header, by name; displacements in mm.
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
      gp << GnuplotQuote(series[i].csv_file.string()) << " using 'time_s':(column('" << p.column
         << "')*" << p.scale << ") with lines lw 1.5 title " << GnuplotQuote(series[i].label);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  WriteFileAtomically(dir / (name + ".gp"), gp.str());
  RunGnuplot(dir, name + ".gp");
}

}  // namespace afcis
