// front.png of a Pareto run, in objective space: every evaluation grey
// (infeasible ones lighter), the front coloured, the knee, the passive car and
// the hypervolume reference point marked; 3 objectives as the three pairwise
// panels. The axes span the front points inside the reference box (all of the
// front if none is), the knee, the passive car and the reference point; points
// outside are clipped (front.csv has them all).
#pragma once

#include <filesystem>

#include "results/gnuplot.h"
#include "results/pareto_report.h"

namespace afcis {

// Draws DIR/front.png (script DIR/front.gp: plot_spec.h) from DIR/history.csv and DIR/front.csv.
void PlotParetoFront(const std::filesystem::path& dir, const ParetoReportInputs& in);

// The script of a "pareto_front" plot object (what PlotParetoFront draws, as JSON).
std::string ParetoFrontScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files);

}  // namespace afcis
