// What a fit run writes: plot data and script, the fitted [actuator] section,
// report.md and summary.json (src/app/fit_command.h says where each goes).
#pragma once

#include <string>
#include <vector>

#include "base/json.h"
#include "results/gnuplot.h"
#include "engine/fit_spec.h"
#include "tuners/hydraulic_fit.h"

namespace afcis {

// fit_trace_<n>.csv / holdout_trace_<n>.csv: time_s, then <signal>_measured,
// <signal>_fitted per signal; the plot reads them.
std::string FitPlotDataCsv(const ReferenceTrace& trace, const TraceFit& fit);

struct FitPlotPanel {
  std::string csv, title, signal;
  bool residual = true;  // draw fitted - measured (not when it is below the CSV's precision)
};

// The "fit" plot object (plot_spec.h): one panel per trace and signal
// (measured grey, fitted red) with, below it, a strip of fitted - measured on
// its own scale; FitScript is its script.
nlohmann::json FitPlot(const std::string& title, const std::vector<FitPlotPanel>& panels);
std::string FitScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files);

// An [actuator] section with every hydraulic parameter, fitted or held, that LoadStudy reads.
std::string FittedActuatorToml(const Study& study, const FitSpec& spec,
                               const HydraulicFitResult& result);

// report.md from the run's whole summary.json alone (FitSummaryJson), so
// `afcis report` rebuilds it.
std::string FitReportMarkdown(const nlohmann::json& summary);

// summary.json of a fit run (without the wall time); `start` holds the values
// of the parameters that were not fitted.
nlohmann::json FitSummaryJson(const Study& study, const FitSpec& spec,
                              const ActuatorParams<double>& start, const HydraulicFitResult& result,
                              const std::vector<std::string>& warnings, bool plotted);

}  // namespace afcis
