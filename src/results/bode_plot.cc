#include "results/bode_plot.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <tuple>

#include "results/gnuplot.h"
#include "results/plot_spec.h"

namespace afcis {
namespace {

// A multiple of 90 degrees giving at most about 12 tics over `span`.
int PhaseTic(double span) {
  const double turns = std::isfinite(span) ? std::ceil(span / (90.0 * 12.0)) : 1.0;
  return 90 * static_cast<int>(std::max(1.0, turns));
}

}  // namespace

void PlotBode(const std::filesystem::path& dir, const std::string& name, const std::string& title,
              const std::string& csv_file, const std::vector<BodeVariant>& variants,
              const std::array<double, 4>& phase_span_deg) {
  nlohmann::json list = nlohmann::json::array();
  for (const BodeVariant& v : variants)
    list.push_back({{"name", v.name}, {"linear_points", v.linear_points}, {"sine_points", v.sine_points}});
  DrawPlot(dir, {{"type", "bode"}, {"name", name}, {"title", title}, {"csv", csv_file}, {"variants", list},
                 {"phase_span_deg", phase_span_deg}});
}

std::string BodeScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files) {
  constexpr int kOutputs = 4;
  std::vector<BodeVariant> variants;
  for (const nlohmann::json& v : plot.at("variants"))
    variants.push_back({v.at("name").get<std::string>(), v.at("linear_points").get<int>(),
                        v.at("sine_points").get<int>()});
  std::array<double, kOutputs> phase_span_deg;
  for (int o = 0; o < kOutputs; ++o) phase_span_deg[o] = PlotNumber(plot.at("phase_span_deg").at(o));
  const std::string csv_file = plot.at("csv").get<std::string>();
  struct Panel {
    const char* output;  // frequency.csv's output name
    const char* label;
  };
  const Panel panels[kOutputs] = {{"body_disp", "body displacement"},
                                  {"body_acc", "body acceleration ((m/s^2)/m)"},
                                  {"susp_defl", "suspension deflection"},
                                  {"tyre_defl", "tyre deflection"}};
  // Distinct on white, the passive car black; cycled beyond eight variants.
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                           "#9467bd", "#17becf", "#8c564b", "#e377c2"};
  bool both = false;
  for (const BodeVariant& v : variants) both = both || (v.linear_points > 0 && v.sine_points > 0);
  std::ostringstream gp;
  gp << "# Bode plots of the frequency response: redraw with `gnuplot "
     << GnuplotQuote(plot.at("name").get<std::string>() + ".gp") << "`\n"
     << "set terminal pngcairo size 1500,1800 font ',10' noenhanced\n"
     << "set output " << GnuplotQuote(output) << "\n"
     << "set datafile separator ','\nset grid\nset logscale x\nset key bottom left opaque\n"
     << "set xlabel 'frequency (Hz)'\n"
     // column(c) of the rows of one variant, method and output; NaN elsewhere
     // (a guard: `every` already selects the series' rows).
     << "sel(v, m, o, c) = (strcol(1) eq v && strcol(2) eq m && strcol(3) eq o) ? column(c) : NaN\n"
     << "set multiplot layout 4,2 title " << GnuplotQuote(plot.at("title").get<std::string>()) << "\n";
  bool first_panel = true;
  for (int o = 0; o < kOutputs; ++o) {
    const Panel& p = panels[o];
    for (const auto& [column, axis] : {std::pair{6, "gain (dB)"}, std::pair{7, "phase (deg)"}}) {
      gp << "set ylabel " << GnuplotQuote(std::string(p.label) + " " + axis) << "\n"
         << (column == 7 ? "set ytics " + std::to_string(PhaseTic(phase_span_deg[o])) + "\n"
                         : std::string("set ytics autofreq\n"))
         << "plot ";
      bool first_clause = true;
      long row = 0;  // the variant's first data row (0 = the line after the header)
      for (std::size_t i = 0; i < variants.size(); ++i) {
        const BodeVariant& v = variants[i];
        const std::string colour = v.name == "passive" ? "black" : colours[i % std::size(colours)];
        const std::string style = std::string(v.name == "passive" ? " dt 2" : "") + " lc rgb '" + colour + "'";
        const long sine_start = row + static_cast<long>(kOutputs) * v.linear_points;
        const std::tuple<const char*, const char*, int, long> methods[] = {
            {"linear", "lines lw 1.8", v.linear_points, row + static_cast<long>(o) * v.linear_points},
            {"sine", "points pt 7 ps 0.45", v.sine_points, sine_start + static_cast<long>(o) * v.sine_points}};
        for (const auto& [method, with, points, first] : methods) {
          if (points == 0) continue;
          const std::string label = both ? v.name + " (" + method + ")" : v.name;
          gp << (first_clause ? "" : ", \\\n     ") << PlotDataFile(files, csv_file) << " skip 1 every ::" << first
             << "::" << first + points - 1 << " using 4:(sel(" << GnuplotQuote(v.name) << ", "
             << GnuplotQuote(method) << ", " << GnuplotQuote(p.output) << ", " << column << ")) with " << with
             << style << (first_panel ? " title " + GnuplotQuote(label) : std::string(" notitle"));
          first_clause = false;
        }
        row = sine_start + static_cast<long>(kOutputs) * v.sine_points;
      }
      gp << "\n";
      first_panel = false;
    }
  }
  gp << "unset multiplot\n";
  return gp.str();
}

}  // namespace afcis
