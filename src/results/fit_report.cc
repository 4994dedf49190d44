#include "results/fit_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/join.h"
#include "base/number_text.h"
#include "results/gnuplot.h"
#include "results/report_table.h"
#include "results/summary_json.h"
#include "study/study_keys.h"
#include "study/toml_text.h"

namespace afcis {
namespace {

// {"code", "message"}: not_identifiable for the identifiability warnings, fit otherwise.
nlohmann::json FitWarningsJson(const std::vector<std::string>& warnings) {
  nlohmann::json j = nlohmann::json::array();
  for (const std::string& w : warnings)
    j.push_back({{"code", w.find("identifiable") != std::string::npos ? "not_identifiable" : "fit"},
                 {"message", w}});
  return j;
}

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json TraceFitsJson(const std::vector<TraceFit>& fits) {
  nlohmann::json out = nlohmann::json::array();
  for (const TraceFit& t : fits) {
    nlohmann::json signals = nlohmann::json::object();
    for (const SignalFit& s : t.signals)
      signals[std::string(TraceColumnName(s.column))] = {{"rms_error", Finite(s.rms_error)},
                                                         {"rms_measured", s.rms_measured},
                                                         {"relative", Finite(s.Relative())},
                                                         {"weight", s.weight}};
    out.push_back({{"path", t.label}, {"diverged", t.diverged}, {"signals", signals}});
  }
  return out;
}

}  // namespace

std::string FitPlotDataCsv(const ReferenceTrace& trace, const TraceFit& fit) {
  std::ostringstream out;
  out << "time_s";
  for (const MeasuredSignal& s : trace.signals) {
    const std::string name(TraceColumnName(s.column));
    out << "," << name << "_measured," << name << "_fitted";
  }
  out << "\n";
  for (std::size_t k = 0; k < trace.time.size(); ++k) {
    out << ShortestText(trace.time[k]);
    for (std::size_t s = 0; s < trace.signals.size(); ++s) {
      out << ',' << SignificantText(trace.signals[s].values[k], 10) << ','
          << (fit.diverged ? "NaN" : SignificantText(fit.signals[s].model[k], 10));
    }
    out << "\n";
  }
  return out.str();
}



nlohmann::json FitPlot(const std::string& title, const std::vector<FitPlotPanel>& panels) {
  nlohmann::json list = nlohmann::json::array();
  for (const FitPlotPanel& p : panels)
    list.push_back({{"csv", p.csv}, {"title", p.title}, {"signal", p.signal}, {"residual", p.residual}});
  return {{"type", "fit"}, {"name", "fit"}, {"title", title}, {"panels", list}};
}

std::string FitScript(const nlohmann::json& plot, const std::string& output, PlotDataFiles& files) {
  constexpr int kTitle = 40, kMain = 240, kStrip = 150;  // pixels
  std::vector<FitPlotPanel> panels;
  for (const nlohmann::json& p : plot.at("panels"))
    panels.push_back({p.at("csv").get<std::string>(), p.at("title").get<std::string>(),
                      p.at("signal").get<std::string>(), p.at("residual").get<bool>()});
  int total = kTitle;
  for (const FitPlotPanel& p : panels) total += kMain + (p.residual ? kStrip : 0);
  std::ostringstream gp;
  gp << "# Measured against fitted signals: redraw with `gnuplot fit.gp`\n"
     << "set terminal pngcairo size 1200," << total << " font ',10' noenhanced\n"
     << "set output " << GnuplotQuote(output) << "\n"
     << "set datafile separator ','\n"
     << "set datafile missing 'NaN'\n"
     << "set key top right\nset grid\nset xlabel 'time (s)'\n"
     << "set multiplot title " << GnuplotQuote(plot.at("title").get<std::string>()) << "\n";
  int top = kTitle;  // pixels from the top already used
  auto place = [&](int height) {
    gp << "set origin 0," << static_cast<double>(total - top - height) / total << "\nset size 1,"
       << static_cast<double>(height) / total << "\n";
    top += height;
  };
  for (const FitPlotPanel& p : panels) {
    const std::string measured = GnuplotQuote(p.signal + "_measured"), fitted = GnuplotQuote(p.signal + "_fitted");
    place(kMain);
    gp << "set title " << GnuplotQuote(p.title) << "\nset ylabel " << GnuplotQuote(p.signal)
       << "\nplot " << PlotDataFile(files, p.csv) << " using 'time_s':" << measured
       << " with lines lc rgb '#888888' lw 1 title 'measured', \\\n     "
       << PlotDataFile(files, p.csv) << " using 'time_s':" << fitted
       << " with lines lc rgb '#cc0000' lw 1.5 title 'fitted'\n";
    if (!p.residual) continue;
    place(kStrip);
    gp << "unset title\nset ylabel 'fitted - measured'\nplot " << PlotDataFile(files, p.csv)
       << " using 'time_s':(column(" << fitted << ") - column(" << measured
       << ")) with lines lc rgb '#3366cc' lw 0.5 notitle\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
}

std::string FittedActuatorToml(const Study& study, const FitSpec& spec,
                               const HydraulicFitResult& result) {
  std::ostringstream out;
  std::vector<std::string> traces;
  for (const FitTraceSource& t : spec.traces) traces.push_back(TomlCommentText(t.label));
  out << "# Hydraulic parameters fitted by afcis (" << FitModeName(spec.mode) << " mode) for study "
      << study.meta.name << " (" << TomlCommentText(study.source.string()) << ")\n"
      << "# to " << Join(traces) << "; RMS residual " << Sig(100 * result.rms_fit, 3)
      << " % of the signal RMS; Ceres: " << result.termination << ", " << result.iterations
      << " iterations.\n"
      << "# Copy the [actuator] section into your study (it overrides the vehicle.preset values).\n"
      << "# This file also parses as a study on its own, but then its car is the default preset's,\n"
      << "# not the one the traces were made with.\n\n[actuator]\n";
  const ActuatorParams<double>& a = result.fitted;
  auto line = [&](const std::string& key, double value, const std::string& note) {
    const KeySpec* k = FindKey("actuator." + key);
    std::string text = FormatNumber(value);
    if (text.find_first_of(".en") == std::string::npos) text += ".0";
    out << key << " = " << text << "  # " << (k ? std::string(k->unit) : "") << ", " << note
        << "\n";
  };
  for (HydraulicParameter p : kHydraulicParameters) {
    std::string note = "held at the study's value";
    for (const FittedParameter& fp : result.parameters) {
      if (fp.parameter != p) continue;
      note = fp.identifiable ? "fitted, 1-sigma " + Sig(fp.sigma, 3) + " (" +
                                   Sig(100 * fp.relative_sigma, 2) + " %)"
                             : "fitted, NOT identifiable from these traces (see the report)";
    }
    line(HydraulicParameterName(p), ParameterValue(a, p), note);
  }
  line("supply_pressure", a.supply_pressure, "from the study");
  line("area", a.area, "from the study");
  line("current_limit", a.current_limit, "from the study");
  return out.str();
}

std::string FitReportMarkdown(const nlohmann::json& summary) {
  using nlohmann::json;
  const json& study = summary["configuration"]["study"];
  const json& loss = summary["loss"];
  const json& ceres = summary["ceres"];
  const std::string mode = summary.value("mode", "");
  std::ostringstream md;
  md << "# Fit: " << study.value("name", "") << "\n\n";
  md << DescriptionMarkdown(summary);
  md << "Mode **" << mode << "**"
     << (mode == "actuator" ? " (pressure and spool equations driven by the measured current and piston velocity)"
                            : " (the closed loop re-simulated with RK4 from each trace's study)")
     << "; Jacobian " << summary.value("jacobian", "") << "; loss " << loss.value("type", "");
  if (loss.value("type", "") != "none") md << " (scale " << Sig(JsonNumber(loss, "scale")) << " of the signal RMS)";
  md << "; " << summary.value("residual_count", 0L) << " residuals.\n\n";
  MarkdownTable params({"parameter", "start", "fitted", "1-sigma", "1-sigma (%)", "bounds", "unit"});
  const json& order = summary["parameter_order"];
  for (const json& name : order) {
    const json& p = summary["parameters"][name.get<std::string>()];
    const bool identifiable = p.value("identifiable", false);
    params.Row({name.get<std::string>(), Sig(JsonNumber(p, "start"), 6), Sig(JsonNumber(p, "value"), 8),
                identifiable ? Sig(JsonNumber(p, "sigma"), 3) : "not identifiable",
                identifiable ? Sig(100 * JsonNumber(p, "relative_sigma"), 3) : "-",
                "[" + Sig(JsonNumber(p, "lower"), 3) + ", " + Sig(JsonNumber(p, "upper"), 3) + "]" +
                    (p.value("at_bound", false) ? " AT BOUND" : ""),
                p.value("unit", "")});
  }
  md << params.Render() << "\n";
  if (order.size() > 1) {
    std::vector<std::string> header{"correlation"};
    for (const json& name : order) header.push_back(name.get<std::string>());
    MarkdownTable corr(header);
    const json& c = summary["correlation"];
    for (std::size_t a = 0; a < order.size(); ++a) {
      std::vector<std::string> row{order[a].get<std::string>()};
      for (std::size_t b = 0; b < order.size(); ++b)
        row.push_back(Sig(a < c.size() && b < c[a].size() && c[a][b].is_number() ? c[a][b].get<double>()
                                                                               : std::nan(""), 3));
      corr.Row(row);
    }
    md << corr.Render() << "\n";
  }
  const json& rms = summary["rms_residual"];
  MarkdownTable res({"set", "trace", "signal", "RMS error", "RMS measured", "relative (%)"});
  for (const auto& [set, key] : {std::pair{"fit", "fit_traces"}, std::pair{"holdout", "holdout_traces"}})
    for (const json& t : rms[key]) {
      const bool diverged = t.value("diverged", false);
      for (const auto& [signal, f] : t["signals"].items())
        res.Row({set, MarkdownText(t.value("path", "")), signal, diverged ? "diverged" : Sig(JsonNumber(f, "rms_error"), 4),
                 Sig(JsonNumber(f, "rms_measured"), 4), diverged ? "-" : Sig(100 * JsonNumber(f, "relative"), 3)});
    }
  md << "RMS residuals (pooled relative: fit " << Sig(100 * JsonNumber(rms, "fit"), 3) << " %"
     << (rms["holdout_traces"].empty() ? std::string() : ", holdout " + Sig(100 * JsonNumber(rms, "holdout"), 3) + " %")
     << "):\n\n"
     << res.Render() << "\n";
  if (!summary["warnings"].empty()) {
    md << "## Warnings\n\n";
    for (const json& w : summary["warnings"]) md << "- " << w.value("message", "") << "\n";
    md << "\n";
  }
  md << "Ceres: " << ceres.value("termination", "") << " after " << ceres.value("iterations", 0L)
     << " iterations in " << Sig(JsonNumber(ceres, "solve_time_s"), 3) << " s (covariance "
     << Sig(JsonNumber(ceres, "covariance_time_s"), 3) << " s).\n\n"
     << "```\n"
     << ceres.value("brief_report", "") << "\n```\n\n"
     << "The fitted parameters as a study section: `fitted_actuator.toml`.\n\n";
  if (!summary["files"].value("plot", "").empty()) md << "![measured vs fitted](fit.png)\n";
  return md.str();
}

nlohmann::json FitSummaryJson(const Study& study, const FitSpec& spec,
                              const ActuatorParams<double>& start, const HydraulicFitResult& result,
                              const std::vector<std::string>& warnings, bool plotted) {
  nlohmann::json parameters = nlohmann::json::object();
  nlohmann::json order = nlohmann::json::array();
  for (const FittedParameter& p : result.parameters) {
    const std::string name = HydraulicParameterName(p.parameter);
    order.push_back(name);
    parameters[name] = {{"start", p.start},
                        {"value", p.value},
                        {"sigma", Finite(p.sigma)},
                        {"relative_sigma", Finite(p.relative_sigma)},
                        {"lower", p.lower},
                        {"upper", p.upper},
                        {"at_bound", p.at_bound},
                        {"identifiable", p.identifiable},
                        {"unit", HydraulicParameterUnit(p.parameter)}};
  }
  nlohmann::json correlation = nlohmann::json::array();
  for (Eigen::Index a = 0; a < result.correlation.rows(); ++a) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index b = 0; b < result.correlation.cols(); ++b)
      row.push_back(Finite(result.correlation(a, b)));
    correlation.push_back(row);
  }
  nlohmann::json held = nlohmann::json::object();
  for (HydraulicParameter p : kHydraulicParameters)
    if (std::find(spec.parameters.begin(), spec.parameters.end(), p) == spec.parameters.end())
      held[HydraulicParameterName(p)] = ParameterValue(start, p);
  auto sources = [](const std::vector<FitTraceSource>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const FitTraceSource& s : list) {
      nlohmann::json j{{"path", s.label}, {"file", s.file.string()}};
      if (s.study) j["study"] = s.study->string();
      out.push_back(j);
    }
    return out;
  };
  nlohmann::json signals = nlohmann::json::array();
  for (const auto& [column, weight] : spec.signals)
    signals.push_back({{"name", std::string(TraceColumnName(column))}, {"weight", weight}});

  return nlohmann::json{
      {"study", study.meta.name},
      {"kind", "fit"},
      {"source", study.source.string()},
      {"version", VersionJson()},
      {"mode", FitModeName(spec.mode)},
      {"jacobian", FitJacobianName(spec.jacobian)},
      {"loss", {{"type", FitLossName(spec.loss)}, {"scale", spec.loss_scale}}},
      {"traces", sources(spec.traces)},
      {"holdout", sources(spec.holdout)},
      {"signals", signals},
      {"parameter_order", order},
      {"parameters", parameters},
      {"held", held},
      {"correlation", correlation},
      {"covariance_ok", result.covariance_ok},
      {"rank_deficient", result.rank_deficient},
      {"residual_sigma", Finite(result.residual_sigma)},
      {"residual_count", result.residual_count},
      {"rms_residual",
       {{"fit", result.rms_fit},
        {"holdout", result.holdout_traces.empty() ? nlohmann::json() : Finite(result.rms_holdout)},
        {"fit_traces", TraceFitsJson(result.fit_traces)},
        {"holdout_traces", TraceFitsJson(result.holdout_traces)}}},
      {"ceres",
       {{"brief_report", result.brief_report},
        {"termination", result.termination},
        {"message", result.message},
        {"iterations", result.iterations},
        {"successful_steps", result.successful_steps},
        {"unsuccessful_steps", result.unsuccessful_steps},
        {"residual_evaluations", result.residual_evaluations},
        {"jacobian_evaluations", result.jacobian_evaluations},
        {"initial_cost", result.initial_cost},
        {"final_cost", result.final_cost},
        {"solve_time_s", result.solve_time_s},
        {"covariance_time_s", result.covariance_time_s}}},
      {"iterations", result.iterations},
      {"time_s", result.solve_time_s},
      {"converged", result.converged},
      {"interrupted", result.interrupted},
      {"warnings", FitWarningsJson(warnings)},
      {"files",
       {{"plot", plotted ? "fit.png" : ""},
        {"plot_script", "fit.gp"},
        {"fitted_actuator", "fitted_actuator.toml"},
        {"report", "report.md"}}},
      {"configuration", ConfigurationJson(study)}};
}

}  // namespace afcis
