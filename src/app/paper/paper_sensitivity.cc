#include "app/paper/paper_sensitivity.h"

#include <numbers>
#include <sstream>

#include "base/number_text.h"
#include "base/parallel_for.h"
#include "control/input_shaper.h"
#include "control/shaper_sensitivity.h"
#include "results/atomic_file.h"
#include "results/plot_spec.h"
#include "results/report_table.h"

namespace afcis {
namespace {

using json = nlohmann::json;

const std::vector<std::string> kTypes{"zv", "zvd", "zvdd", "ei"};

// V(r) of each type at the design mode, r = f / f_design from 0.5 to 1.5.
std::string SensitivityCsv(const ShaperMode& design) {
  std::ostringstream sens;
  sens << "frequency_ratio";
  for (const std::string& t : kTypes) sens << "," << t;
  sens << "\n";
  for (int i = 0; i <= 200; ++i) {
    const double ratio = 0.5 + i * 0.005;
    sens << ratio;
    for (const std::string& t : kTypes) {
      ShaperMode m = design;
      m.type = *ShaperTypeFromName(t);
      sens << "," << ResidualVibration(DesignShaper(m), 2 * std::numbers::pi * ratio * design.frequency,
                                       design.damping);
    }
    sens << "\n";
  }
  return sens.str();
}

}  // namespace

json RunShaperSensitivity(const PaperRun& run) {
  const std::filesystem::path& dir = run.ctx.run_dir;
  const std::vector<double>& errors = run.spec.frequency_errors;
  const ShaperMode design = run.study.config.shaper.primary;
  WriteFileAtomically(dir / "sensitivity.csv", SensitivityCsv(design));
  std::vector<double> closed(errors.size() * kTypes.size());
  ParallelFor(static_cast<long>(closed.size()), run.ctx.jobs, [&](long k) {
    const double err = errors[k / kTypes.size()];
    const std::string& t = kTypes[k % kTypes.size()];
    const Study s = WithOverrides(run.study, {"shaper.type=\"" + t + "\"",
                                              "shaper.frequency=" + FormatNumber(design.frequency * (1 + err))});
    closed[k] = SimulateTraceMetrics(s).rms_body_acc;
  });
  std::ostringstream cl;
  cl << "frequency_error";
  for (const std::string& t : kTypes) cl << "," << t;
  cl << "\n";
  json closed_json = json::object();
  for (std::size_t e = 0; e < errors.size(); ++e) {
    cl << errors[e];
    for (std::size_t t = 0; t < kTypes.size(); ++t) {
      cl << "," << FormatNumber(closed[e * kTypes.size() + t]);
      closed_json[kTypes[t]].push_back(closed[e * kTypes.size() + t]);
    }
    cl << "\n";
  }
  WriteFileAtomically(dir / "closed_loop.csv", cl.str());
  DrawPlot(dir, {{"type", "sensitivity"}, {"name", "sensitivity"}, {"types", kTypes}});
  return {{"closed_loop_rms_body_acc", closed_json}, {"frequency_errors", errors}};
}

void WriteSensitivitySection(std::ostream& md, const PaperRun& run, const json& result) {
  const ShaperMode& design = run.study.config.shaper.primary;
  const std::vector<double>& errors = run.spec.frequency_errors;
  md << "### Shaper sensitivity\n\nLeft: residual vibration V of each sequence "
        "designed at " << Sig(design.frequency, 3) << " Hz, damping " << Sig(design.damping, 3)
     << ", against the mode's frequency ratio (5 % line dashed). Right: the closed loop on the nonlinear plant, "
        "RMS body acceleration against the shaper's design-frequency error.\n\n![sensitivity](sensitivity.png)\n\n";
  std::vector<std::string> header{"frequency error"};
  for (const std::string& ty : kTypes) header.push_back(ty + " RMS acc (m/s^2)");
  MarkdownTable table(header);
  const json& closed = result["closed_loop_rms_body_acc"];
  for (std::size_t e = 0; e < errors.size(); ++e) {
    std::vector<std::string> row{Sig(100 * errors[e], 3) + " %"};
    for (const std::string& ty : kTypes) row.push_back(Sig(closed.at(ty).at(e).get<double>()));
    table.Row(row);
  }
  md << table.Render();
}

}  // namespace afcis
