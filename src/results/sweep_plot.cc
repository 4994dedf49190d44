#include "results/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "results/gnuplot.h"
#include "results/plot_spec.h"
#include "results/report_table.h"
#include "study/study_keys.h"

namespace afcis {
namespace {

using json = nlohmann::json;

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string Col(int c) { return "column(" + std::to_string(c) + ")"; }

// "set xrange [lower:upper]" and "set logscale x" for a numeric variable.
std::string AxisCommands(const SweepVariable& v, const std::string& axis) {
  std::string s;
  if (v.upper > v.lower) s += "set " + axis + "range [" + Num(v.lower) + ":" + Num(v.upper) + "]\n";
  s += v.log_scale ? "set logscale " + axis + "\n" : "unset logscale " + axis + "\n";
  return s;
}

}  // namespace

SweepFeasibility SweepFeasibilityOf(const SweepSpec& spec, const std::vector<EvaluationRow>& rows) {
  SweepFeasibility f;
  std::vector<double> lo(spec.variables.size(), INFINITY), hi(spec.variables.size(), -INFINITY);
  std::vector<std::set<std::string>> values(spec.variables.size());
  for (const EvaluationRow& r : rows) {
    if (r.feasible) {
      ++f.feasible;
      continue;
    }
    ++f.infeasible;
    const json p = json::parse(r.parameters);
    for (std::size_t i = 0; i < spec.variables.size(); ++i) {
      const json& x = p[spec.variables[i].path];
      if (x.is_string()) {
        values[i].insert(x.get<std::string>());
      } else if (x.is_number()) {
        lo[i] = std::min(lo[i], x.get<double>());
        hi[i] = std::max(hi[i], x.get<double>());
      }
    }
  }
  if (f.infeasible == 0) return f;
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const SweepVariable& v = spec.variables[i];
    if (!v.choices.empty()) {
      f.infeasible_ranges[v.path] = {{"values", std::vector<std::string>(values[i].begin(), values[i].end())}};
    } else {
      const KeySpec* key = FindKey(v.path);
      f.infeasible_ranges[v.path] = {{"min", lo[i]}, {"max", hi[i]},
                                     {"unit", key ? std::string(key->unit) : std::string()}};
    }
  }
  return f;
}

std::string AxisLabel(const std::string& path) {
  const KeySpec* key = FindKey(path);
  if (!key || key->unit.empty()) return path;
  return path + " (" + std::string(key->unit) + ")";
}

void PlotSweep(const std::filesystem::path& dir, const std::string& title, const SweepSpec& spec,
               const std::string& zname, const std::string& zunit) {
  json variables = json::array();
  for (const SweepVariable& v : spec.variables)
    variables.push_back({{"path", v.path}, {"lower", v.lower}, {"upper", v.upper}, {"log_scale", v.log_scale},
                         {"choices", v.choices}});
  DrawPlot(dir, {{"type", "sweep"}, {"name", "sweep"}, {"title", title}, {"zname", zname}, {"zunit", zunit},
                 {"metrics", spec.metrics.size()}, {"objective", spec.objective.has_value()},
                 {"variables", variables}});
}

std::string SweepScript(const json& plot, const std::string& output, PlotDataFiles& files) {
  std::vector<SweepVariable> variables;
  for (const json& v : plot.at("variables")) {
    SweepVariable s;
    s.path = v.at("path").get<std::string>();
    s.lower = PlotNumber(v.at("lower"));
    s.upper = PlotNumber(v.at("upper"));
    s.log_scale = v.at("log_scale").get<bool>();
    s.choices = v.at("choices").get<std::vector<std::string>>();
    variables.push_back(std::move(s));
  }
  const std::string title = plot.at("title").get<std::string>(), zname = plot.at("zname").get<std::string>(),
                    zunit = plot.at("zunit").get<std::string>();
  const bool objective = plot.at("objective").get<bool>();
  const std::string points = PlotDataFile(files, "points.csv");
  std::vector<int> numeric, categorical;  // points.csv columns (1-based) of the variables
  for (std::size_t i = 0; i < variables.size(); ++i)
    (variables[i].choices.empty() ? numeric : categorical).push_back(static_cast<int>(i) + 2);
  const int nv = static_cast<int>(variables.size()), nm = plot.at("metrics").get<int>();
  const int z = nv + 2 + (objective ? nm : 0);
  const int feasible = nv + 2 + nm + (objective ? 1 : 0);
  const std::string zlabel = zname + (zunit.empty() ? "" : " (" + zunit + ")");
  auto var = [&](int column) -> const SweepVariable& { return variables[column - 2]; };
  auto only = [&](bool ok, const std::string& expr) {
    return "(" + Col(feasible) + (ok ? " == 1" : " == 0") + " ? " + expr + " : NaN)";
  };
  std::ostringstream gp;
  gp << "# Sweep plot: redraw with `gnuplot sweep.gp`; infeasible points: red crosses (red lines on parallel axes)\n"
     << "set terminal pngcairo size 1200,800 font ',10' noenhanced\nset output " << GnuplotQuote(output) << "\n"
     << "set datafile separator ','\nset grid\nset key outside right\n"
     << "set title " << GnuplotQuote(title + ": " + zname) << "\n";
  // One series per value of the first categorical variable (all points if none).
  std::vector<std::string> groups{""};
  if (!categorical.empty()) groups = variables[categorical[0] - 2].choices;
  auto select = [&](const std::string& g, const std::string& expr) {
    if (g.empty()) return "(" + expr + ")";
    return "(strcol(" + std::to_string(categorical[0]) + ") eq " + GnuplotQuote(g) + " ? " + expr + " : NaN)";
  };
  const std::string cross = " with points pt 2 ps 2 lw 2 lc rgb '#d00000' title 'infeasible'";
  if (numeric.size() == 1) {
    gp << AxisCommands(var(numeric[0]), "x") << "set xlabel " << GnuplotQuote(AxisLabel(var(numeric[0]).path))
       << "\nset ylabel " << GnuplotQuote(zlabel) << "\nplot ";
    for (std::size_t g = 0; g < groups.size(); ++g)
      gp << (g ? ", " : "") << points << " using " << numeric[0] << ":"
         << select(groups[g], only(true, Col(z))) << " with linespoints title "
         << GnuplotQuote(groups[g].empty() ? zname : groups[g]);
    gp << ", " << points << " using " << numeric[0] << ":" << only(false, Col(z)) << cross << "\n";
  } else if (numeric.size() == 2) {
    const int rows = static_cast<int>(std::ceil(groups.size() / 2.0));
    gp << "set multiplot layout " << rows << "," << std::min<std::size_t>(2, groups.size()) << "\n"
       << "set palette rgbformulae 33,13,10\n" << AxisCommands(var(numeric[0]), "x")
       << AxisCommands(var(numeric[1]), "y") << "set xlabel " << GnuplotQuote(AxisLabel(var(numeric[0]).path))
       << "\nset ylabel " << GnuplotQuote(AxisLabel(var(numeric[1]).path)) << "\nset cblabel "
       << GnuplotQuote(zlabel) << "\n";
    for (const std::string& g : groups)
      gp << "set title " << GnuplotQuote(g.empty() ? zname : g) << "\nplot " << points << " using " << numeric[0]
         << ":" << select(g, only(true, Col(numeric[1]))) << ":" << z
         << " with points pt 5 ps 2 palette notitle, " << points << " using " << numeric[0] << ":"
         << select(g, only(false, Col(numeric[1]))) << cross << "\n";
    gp << "unset multiplot\n";
  } else {
    // Parallel coordinates over the numeric variables and the ranked quantity;
    // gnuplot has no log parallel axis, so a log-scaled variable is drawn as log10.
    // gnuplot 5.4: one plot clause per axis, its title the axis label; red lines infeasible.
    gp << "set style data parallelaxes\nunset ytics\nset key off\nset title "
       << GnuplotQuote(title + ": " + zname + " (infeasible points red)") << "\n";
    std::vector<int> axes = numeric;
    axes.push_back(z);
    auto log_axis = [&](std::size_t a) { return a + 1 < axes.size() && var(axes[a]).log_scale; };
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const SweepVariable* v = a + 1 == axes.size() ? nullptr : &var(axes[a]);
      std::string range = "[*:*]";
      if (v && v->upper > v->lower)
        range = log_axis(a) ? "[" + Num(std::log10(v->lower)) + ":" + Num(std::log10(v->upper)) + "]"
                            : "[" + Num(v->lower) + ":" + Num(v->upper) + "]";
      gp << "set paxis " << a + 1 << " range " << range << "\nset paxis " << a + 1 << " tics\n";
    }
    const std::string colour = "(" + Col(feasible) + " == 1 ? 0x204080 : 0xd00000)";
    gp << "plot ";
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const std::string label = a + 1 == axes.size() ? zlabel : AxisLabel(var(axes[a]).path);
      gp << (a ? ", " : "") << points << " using "
         << (log_axis(a) ? "(log10(" + Col(axes[a]) + "))" : std::to_string(axes[a])) << ":" << colour
         << " lc rgb variable title " << GnuplotQuote(log_axis(a) ? "log10 " + label : label);
    }
    gp << "\n";
  }
  return gp.str();
}

}  // namespace afcis
