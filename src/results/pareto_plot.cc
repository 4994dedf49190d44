#include "results/pareto_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "base/number_text.h"
#include "results/gnuplot.h"
#include "results/plot_spec.h"

namespace afcis {
namespace {

std::string Label(const ParetoReportInputs& in, std::size_t j) {
  const MetricInfo& m = in.spec.objectives[j];
  return std::string(m.name) + (in.spec.normalise ? " / passive" : " (" + std::string(m.unit) + ")");
}

// The plotted range of objective j, with a margin: every front point (the
// front is what the plot is for, also beyond the reference box), the passive
// car and the reference point. Other evaluations outside are clipped.
std::pair<double, double> Range(const ParetoReportInputs& in, std::size_t j) {
  double lo = std::min(in.passive[j], in.reference[j]), hi = std::max(in.passive[j], in.reference[j]);
  for (std::size_t r : in.front) {
    const std::vector<double>& f = in.records[r].evaluation.value.objectives;
    lo = std::min(lo, f[j]);
    hi = std::max(hi, f[j]);
  }
  const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(std::abs(lo) * 0.1, 1e-12);
  return {lo - pad, hi + pad};
}

// A datablock of one point (comma-separated, as the data files; NaN for null).
void Block(std::ostringstream& gp, const std::string& name, const nlohmann::json& point, std::size_t k) {
  gp << "$" << name << " << EOD\n";
  for (std::size_t j = 0; j < k; ++j) gp << (j ? "," : "") << ExactText(point.is_null() ? NAN : PlotNumber(point.at(j)));
  gp << "\nEOD\n";
}

}  // namespace

void PlotParetoFront(const std::filesystem::path& dir, const ParetoReportInputs& in) {
  nlohmann::json labels = nlohmann::json::array(), ranges = nlohmann::json::array();
  for (std::size_t j = 0; j < in.spec.objectives.size(); ++j) {
    labels.push_back(Label(in, j));
    const auto [lo, hi] = Range(in, j);
    ranges.push_back({lo, hi});
  }
  const std::string title = in.study.meta.name + ": Pareto front, " + std::to_string(in.front.size()) + " of " +
                            std::to_string(in.records.size()) + " evaluations, hypervolume " +
                            SignificantText(in.hypervolume, 5);
  DrawPlot(dir, {{"type", "pareto_front"}, {"name", "front"}, {"title", title}, {"labels", labels},
                 {"ranges", ranges}, {"variables", in.spec.tune.variables.size()}, {"passive", in.passive},
                 {"reference", in.reference},
                 {"knee", in.knee ? nlohmann::json(in.records[in.front[*in.knee]].evaluation.value.objectives)
                                  : nlohmann::json()}});
}

std::string ParetoFrontScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files) {
  const nlohmann::json& labels = plot.at("labels");
  const std::size_t k = labels.size(), nv = plot.at("variables").get<std::size_t>();
  if (k != 2 && k != 3) throw std::runtime_error("a Pareto front plot has 2 or 3 objectives");
  // 1-based columns: history.csv evaluation, unit, index, variables, objectives,
  // feasible; front.csv point, evaluation, variables, objectives.
  const std::size_t history_objective = 4 + nv, feasible = history_objective + k, front_objective = 3 + nv;
  const std::string history = PlotDataFile(files, "history.csv"), front = PlotDataFile(files, "front.csv");
  const std::string title = plot.at("title").get<std::string>();
  std::ostringstream gp;
  gp << "# Pareto front: redraw with `gnuplot front.gp`\n"
     << "set terminal pngcairo size " << (k == 2 ? "1000,750" : "1800,620") << " font ',10' noenhanced\n"
     << "set output " << GnuplotQuote(output) << "\nset datafile separator ','\nset grid\nset key below horizontal\n";
  Block(gp, "passive", plot.at("passive"), k);
  Block(gp, "reference", plot.at("reference"), k);
  Block(gp, "knee", plot.at("knee"), k);
  std::vector<std::pair<std::size_t, std::size_t>> panels{{0, 1}};
  if (k == 3) {
    panels = {{0, 1}, {0, 2}, {1, 2}};
    gp << "set multiplot layout 1,3 title " << GnuplotQuote(title) << "\n";
  } else {
    gp << "set title " << GnuplotQuote(title) << "\n";
  }
  for (const auto& [a, b] : panels) {
    const double xlo = PlotNumber(plot.at("ranges").at(a).at(0)), xhi = PlotNumber(plot.at("ranges").at(a).at(1));
    const double ylo = PlotNumber(plot.at("ranges").at(b).at(0)), yhi = PlotNumber(plot.at("ranges").at(b).at(1));
    auto col = [](std::size_t c) { return "column(" + std::to_string(c) + ")"; };
    const std::string hx = col(history_objective + a), hy = col(history_objective + b);
    gp << "set xlabel " << GnuplotQuote(labels.at(a).get<std::string>()) << "\nset ylabel "
       << GnuplotQuote(labels.at(b).get<std::string>()) << "\n"
       << "set xrange [" << ExactText(xlo) << ":" << ExactText(xhi) << "]\nset yrange [" << ExactText(ylo) << ":"
       << ExactText(yhi) << "]\n"
       << "plot " << history << " skip 1 using (" << col(feasible) << " == 0 ? " << hx << " : NaN):(" << hy
       << ") with points pt 7 ps 0.35 lc rgb '#e0e0e0' title 'infeasible', \\\n"
       << "     " << history << " skip 1 using (" << col(feasible) << " == 1 ? " << hx << " : NaN):(" << hy
       << ") with points pt 7 ps 0.35 lc rgb '#a0a0a0' title 'evaluations', \\\n"
       << "     " << front << " skip 1 using " << front_objective + a << ":" << front_objective + b << " with "
       << (k == 2 ? "linespoints" : "points") << " pt 7 ps 0.7 lw 1.5 lc rgb '#1f77b4' title 'front', \\\n"
       << "     $knee using " << a + 1 << ":" << b + 1 << " with points pt 6 ps 3 lw 2 lc rgb '#d62728' title 'knee', \\\n"
       << "     $passive using " << a + 1 << ":" << b + 1
       << " with points pt 5 ps 1.5 lc rgb 'black' title 'passive', \\\n"
       << "     $reference using " << a + 1 << ":" << b + 1
       << " with points pt 3 ps 2.5 lw 2 lc rgb '#2ca02c' title 'hypervolume reference'\n";
  }
  if (k == 3) gp << "unset multiplot\n";
  return gp.str();
}

}  // namespace afcis
