// What a sweep run writes about where it fails, and its plot:
//   - the feasible count and, per variable, the range of the infeasible points
//     (numeric: min and max of the values; categorical: the values);
//   - sweep.gp / sweep.png from points.csv: one numeric variable as x against
//     the ranked quantity, two as a coloured map, more as parallel axes;
//     infeasible points drawn as red crosses, every axis spanning the sampled
//     range [lower, upper] with the key's unit, log axes for log-scaled variables.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "base/json.h"
#include "results/catalog.h"
#include "results/gnuplot.h"
#include "engine/sweep_spec.h"

namespace afcis {

struct SweepFeasibility {
  long feasible = 0;
  long infeasible = 0;
  nlohmann::json infeasible_ranges = nlohmann::json::object();  // {path: {min, max} | {values}}
};

SweepFeasibility SweepFeasibilityOf(const SweepSpec& spec, const std::vector<EvaluationRow>& rows);

// "controller.kp (N/m)": the path and the unit of its study key.
std::string AxisLabel(const std::string& path);

// Draws DIR/sweep.png (script DIR/sweep.gp: plot_spec.h) (points.csv in DIR, columns:
// point, the variables, spec.metrics, [objective], feasible, diverged).
void PlotSweep(const std::filesystem::path& dir, const std::string& title, const SweepSpec& spec,
               const std::string& ranked_name, const std::string& ranked_unit);

// The script of a "sweep" plot object (PlotSweep's arguments as JSON: plot_spec.h).
std::string SweepScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files);

}  // namespace afcis
