#include "results/pareto_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/number_text.h"
#include "results/atomic_file.h"
#include "results/gnuplot.h"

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

// A datablock of one point per line (comma-separated, as the data files).
void Block(std::ostringstream& gp, const std::string& name, const std::vector<std::vector<double>>& points) {
  gp << "$" << name << " << EOD\n";
  for (const std::vector<double>& p : points) {
    for (std::size_t j = 0; j < p.size(); ++j) gp << (j ? "," : "") << ExactText(p[j]);
    gp << "\n";
  }
  gp << "EOD\n";
}

}  // namespace

void PlotParetoFront(const std::filesystem::path& dir, const ParetoReportInputs& in) {
  const std::size_t k = in.spec.objectives.size(), nv = in.spec.tune.variables.size();
  // 1-based columns: history.csv evaluation, unit, index, variables, objectives,
  // feasible; front.csv point, evaluation, variables, objectives.
  const std::size_t history_objective = 4 + nv, feasible = history_objective + k, front_objective = 3 + nv;
  std::ostringstream gp;
  gp << "# Pareto front: redraw with `gnuplot front.gp`\n"
     << "set terminal pngcairo size " << (k == 2 ? "1000,750" : "1800,620") << " font ',10' noenhanced\n"
     << "set output 'front.png'\nset datafile separator ','\nset grid\nset key below horizontal\n";
  std::vector<std::vector<double>> knee;
  if (in.knee) knee.push_back(in.records[in.front[*in.knee]].evaluation.value.objectives);
  Block(gp, "passive", {in.passive});
  Block(gp, "reference", {in.reference});
  Block(gp, "knee", knee.empty() ? std::vector<std::vector<double>>{std::vector<double>(k, NAN)} : knee);
  const std::string title = in.study.meta.name + ": Pareto front, " + std::to_string(in.front.size()) + " of " +
                            std::to_string(in.records.size()) + " evaluations, hypervolume " +
                            SignificantText(in.hypervolume, 5);
  std::vector<std::pair<std::size_t, std::size_t>> panels{{0, 1}};
  if (k == 3) {
    panels = {{0, 1}, {0, 2}, {1, 2}};
    gp << "set multiplot layout 1,3 title " << GnuplotQuote(title) << "\n";
  } else {
    gp << "set title " << GnuplotQuote(title) << "\n";
  }
  for (const auto& [a, b] : panels) {
    const auto [xlo, xhi] = Range(in, a);
    const auto [ylo, yhi] = Range(in, b);
    auto col = [](std::size_t c) { return "column(" + std::to_string(c) + ")"; };
    const std::string hx = col(history_objective + a), hy = col(history_objective + b);
    gp << "set xlabel " << GnuplotQuote(Label(in, a)) << "\nset ylabel " << GnuplotQuote(Label(in, b)) << "\n"
       << "set xrange [" << ExactText(xlo) << ":" << ExactText(xhi) << "]\nset yrange [" << ExactText(ylo) << ":"
       << ExactText(yhi) << "]\n"
       << "plot 'history.csv' skip 1 using (" << col(feasible) << " == 0 ? " << hx << " : NaN):(" << hy
       << ") with points pt 7 ps 0.35 lc rgb '#e0e0e0' title 'infeasible', \\\n"
       << "     'history.csv' skip 1 using (" << col(feasible) << " == 1 ? " << hx << " : NaN):(" << hy
       << ") with points pt 7 ps 0.35 lc rgb '#a0a0a0' title 'evaluations', \\\n"
       << "     'front.csv' skip 1 using " << front_objective + a << ":" << front_objective + b << " with "
       << (k == 2 ? "linespoints" : "points") << " pt 7 ps 0.7 lw 1.5 lc rgb '#1f77b4' title 'front', \\\n"
       << "     $knee using " << a + 1 << ":" << b + 1 << " with points pt 6 ps 3 lw 2 lc rgb '#d62728' title 'knee', \\\n"
       << "     $passive using " << a + 1 << ":" << b + 1
       << " with points pt 5 ps 1.5 lc rgb 'black' title 'passive', \\\n"
       << "     $reference using " << a + 1 << ":" << b + 1
       << " with points pt 3 ps 2.5 lw 2 lc rgb '#2ca02c' title 'hypervolume reference'\n";
  }
  if (k == 3) gp << "unset multiplot\n";
  WriteFileAtomically(dir / "front.gp", gp.str());
  RunGnuplot(dir, "front.gp");
}

}  // namespace afcis
