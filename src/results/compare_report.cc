#include "results/compare_report.h"

#include <sstream>

#include "objectives/metrics.h"
#include "results/report_table.h"
#include "results/run_warnings.h"
#include "results/summary_json.h"

namespace afcis {

using json = nlohmann::json;

std::string CompareReportMarkdown(const json& summary) {
  const json& config = summary["configuration"];
  const json& study = config["study"];
  const json& band = config["metrics"];
  const std::string baseline = summary.value("baseline", "");
  std::ostringstream md;
  md << "# " << study.value("name", "") << ": comparison\n\n";
  md << DescriptionMarkdown(summary);
  md << "Variants on the same road (" << config["road"].value("type", "")
     << "), baseline for the PSD reduction: **" << baseline << "**. PSD of `" << summary.value("psd_signal", "")
     << "`, peak in " << Sig(JsonNumber(band, "psd_band_low")) << "-" << Sig(JsonNumber(band, "psd_band_high"))
     << " Hz (the passive car's PSD peaks there at " << Sig(JsonNumber(summary, "first_mode_hz"), 3)
     << " Hz, its first mode to the Welch resolution of " << Sig(JsonNumber(summary, "psd_resolution_hz"), 3)
     << " Hz; a peak at a band edge is the edge, not a mode).\n\n";
  MarkdownTable t({"variant", "RMS acc (m/s^2)", "peak acc (m/s^2)", "ISO 2631 Wk RMS (m/s^2)",
                   "comfort", "max susp defl (m)", "RMS tyre defl (m)", "settling (s)",
                   "PSD at mode (dB)", "reduction vs " + baseline + " (dB)"});
  for (const json& v : summary["variants"]) {
    const Metrics m = MetricsFromJson(v["metrics"]);
    const bool diverged = v["outcome"].value("diverged", false);
    t.Row({v.value("name", "") + (diverged ? " (diverged)" : ""), Sig(m.rms_body_acc), Sig(m.peak_body_acc),
           Sig(m.iso2631_wk_rms), v.value("comfort", ""),
           Sig(m.max_susp_defl) + (m.max_susp_defl > JsonNumber(v, "deflection_limit_m") ? " > limit" : ""),
           Sig(m.rms_tyre_defl), Sig(m.settling_time), Sig(m.mode_psd_db),
           Sig(JsonNumber(v, "mode_psd_reduction_db"), 3)});
  }
  md << t.Render() << "\n";
  const json& constraints = summary["constraints"];
  if (!constraints.empty()) {
    std::vector<std::string> header{"variant"};
    for (const json& c : constraints) header.push_back("`" + c.value("label", "") + "`");
    MarkdownTable verdicts(header);
    for (const json& v : summary["variants"]) {
      std::vector<std::string> row{v.value("name", "")};
      for (const json& c : constraints)
        row.push_back(Sig(JsonNumber(v["metrics"], c.value("metric", "").c_str()), 6) + ": " +
                      v["constraints"].value(c.value("label", ""), ""));
      verdicts.Row(row);
    }
    md << "Constraints, per variant (value: verdict):\n\n" << verdicts.Render() << "\n";
  }
  md << WarningsMarkdown(summary["warnings"]);
  md << "![four signals](signals.png)\n\n![PSD around the first mode](psd.png)\n";
  return md.str();
}

}  // namespace afcis
