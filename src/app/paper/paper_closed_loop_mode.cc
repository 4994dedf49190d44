#include "app/paper/paper_closed_loop_mode.h"

#include "app/paper/paper_mass_error.h"
#include "results/report_table.h"
#include "results/summary_json.h"

namespace afcis {

using json = nlohmann::json;

json RunClosedLoopModeRow(const PaperRun& run) {
  const NamedStudy& most = MostImpulses(run);
  const Study s = WithOverrides(most.study, {"shaper.design=\"closed_loop\""});
  const Metrics m = SimulateTraceMetrics(s);
  const double baseline = VariantNamed(run.compare_variants, run.baseline)["metrics"]["mode_psd_db"];
  return {{"name", most.name + " at the closed-loop mode"},
          {"variant", most.name},
          {"frequency_hz", s.config.shaper.primary.frequency},
          {"damping", s.config.shaper.primary.damping},
          {"metrics", MetricsJson(m)},
          {"mode_psd_reduction_db", baseline - m.mode_psd_db}};
}

void WriteClosedLoopModeSection(std::ostream& md, const PaperRun& run, const json& row) {
  const std::string variant = row["variant"];
  const NamedStudy& most = MostImpulses(run);
  md << "\n### " << row["name"].get<std::string>() << "\n\n" << variant
     << " with its shaper designed at the dominant body mode of the linearised sampled-data closed loop "
        "(`shaper.design = \"closed_loop\"`: the actuator's lag and the inner force loop included) instead of "
        "the ideal mode of ms s^2 + kd s + kp, on the bump:\n\n";
  MarkdownTable t({"variant", "design frequency (Hz)", "damping", "RMS acc (m/s^2)", "max susp defl (m)",
                   "settling (s)", "PSD at mode (dB)", "reduction vs " + run.baseline});
  const json& hand = VariantNamed(run.compare_variants, variant);
  const ShaperMode& fixed = most.study.config.shaper.primary;
  auto add = [&](const std::string& name, double frequency, double damping, const json& v) {
    const json& m = v["metrics"];
    t.Row({name, Sig(frequency, 4), Sig(damping, 3), Sig(m["rms_body_acc"]), Sig(m["max_susp_defl"]),
           Sig(JsonNumber(m, "settling_time"), 3), Sig(m["mode_psd_db"]), Dbs(v["mode_psd_reduction_db"])});
  };
  add(variant, fixed.frequency, fixed.damping, hand);
  add(row["name"], row["frequency_hz"], row["damping"], row);
  md << t.Render();
}

}  // namespace afcis
