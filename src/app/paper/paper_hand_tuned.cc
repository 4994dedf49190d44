#include "app/paper/paper_hand_tuned.h"

#include <algorithm>
#include <cmath>

#include "app/paper/paper_mass_error.h"
#include "model/presets.h"
#include "results/report_table.h"
#include "results/summary_json.h"

namespace afcis {

using json = nlohmann::json;

void WriteAssumedValues(std::ostream& md, const PaperRun& run) {
  const Study& study = run.study;
  const ShaperMode& design = study.config.shaper.primary;
  md << "## Assumed values\n\nThe paper gives the plant (docs/model.md section 1, preset `"
     << PresetName(study.config.preset) << "`) but not the controller, the shaper design or the bump (docs/model.md section 8).\n\n";
  const ControllerParams& c = study.config.controller;
  MarkdownTable assumed({"quantity", "value", "why"});
  assumed.Row({"bump height", Sig(study.config.road.bump.height) + " m",
               "small enough that the tyre stays on the road, as the paper assumes (bilateral tyre)"});
  assumed.Row({"bump start, length", Sig(study.config.road.bump.start) + " s, " + Sig(study.config.road.bump.length) + " s",
               "a single cosine bump well inside the 5 s window"});
  assumed.Row({"kp, kd", Sig(c.kp) + " N/m, " + Sig(c.kd) + " N s/m",
               "hand-tuned (the paper tuned its PD by trial and error): closed-loop body mode sqrt(kp/ms) near the passive body mode"});
  assumed.Row({"estimated mass M'", Sig(c.mass_estimate) + " kg", "the true sprung mass (the paper estimates it with a neural network)"});
  assumed.Row({"force-loop gain kf", Sig(c.force_gain) + " A/N", "realises W(s) of eq. (5): fast force tracking without saturating the valve current"});
  assumed.Row({"shaper design frequency, damping", Sig(design.frequency, 3) + " Hz, " + Sig(design.damping, 3),
               "the closed-loop body mode of ms s^2 + kd s + kp, which AFC leaves when M' = ms"});
  assumed.Row({"controller rate", Sig(c.rate) + " Hz", "docs/model.md default"});
  assumed.Row({"PSD", "Welch, " + std::string(TraceColumnName(study.psd.column)) + ", peak in " + Sig(study.psd.band_low) + "-" + Sig(study.psd.band_high) + " Hz",
               "the paper's 'PSD of response at suspension' at the first mode"});
  md << assumed.Render() << "\n";
}

void WriteHandTunedComparison(std::ostream& md, const PaperRun& run) {
  const double limit = run.study.config.vehicle.deflection_limit;
  md << "## The comparison at the hand-tuned values (paper Figures 6 and 9)\n\n";
  MarkdownTable t({"variant", "RMS acc (m/s^2)", "peak acc (m/s^2)", "ISO Wk RMS (m/s^2)", "comfort",
                   "max susp defl (m)", "RMS tyre defl (m)", "settling (s)", "PSD at mode (dB)",
                   "reduction vs " + run.baseline, "paper"});
  for (const json& v : run.compare_variants) {
    const json& m = v["metrics"];
    const double defl = m["max_susp_defl"];
    const std::string name = v["name"];
    t.Row({name, Sig(m["rms_body_acc"]), Sig(m["peak_body_acc"]), Sig(m["iso2631_wk_rms"]),
           v["comfort"].get<std::string>(), Sig(defl) + (defl > limit ? " (over " + Sig(limit) + ")" : " (< " + Sig(limit) + ")"),
           Sig(m["rms_tyre_defl"]), Sig(JsonNumber(m, "settling_time"), 3), Sig(m["mode_psd_db"]),
           Dbs(v["mode_psd_reduction_db"]),
           run.spec.reported_reduction.contains(name) ? Dbs(run.spec.reported_reduction[name]) : ""});
  }
  md << t.Render() << "\n![four paper signals, all variants](signals.png)\n\n![PSD around the first mode](psd.png)\n\n";
}

void WriteConclusions(std::ostream& md, const PaperRun& run) {
  const json& cv = run.compare_variants;
  const std::string& baseline = run.baseline;
  const ReproductionSpec& settings = run.spec;
  const Study& study = run.study;
  md << "## Which of the paper's conclusions hold here\n\n";
  auto reduction = [&](const std::string& name) { return VariantNamed(cv, name)["mode_psd_reduction_db"].get<double>(); };
  for (const auto& [name, reported] : settings.reported_reduction.items()) {
    const double got = reduction(name);
    const double paper = reported;
    const bool sign = (got > 0) == (paper > 0);
    md << "- **" << name << " reduces the first-mode PSD level against " << baseline << " by " << Dbs(paper)
       << "** (paper): here " << Dbs(got) << " at the hand-tuned values. "
       << (std::abs(got - paper) <= 3.0 ? "Holds (within 3 dB)." : sign ? "The direction holds, the size does not." : "Does not hold: the sign differs.")
       << "\n";
  }
  if (settings.reported_reduction.size() >= 2) {
    std::vector<std::pair<std::string, double>> rr;
    for (const auto& [name, reported] : settings.reported_reduction.items()) rr.push_back({name, reported});
    const auto& lo = rr.front();
    const auto& hi = rr.back();
    const bool paper_order = hi.second > lo.second;
    const bool here_order = reduction(hi.first) > reduction(lo.first);
    md << "- **More impulses reduce the mode more** (paper: " << hi.first << " " << Dbs(hi.second) << " > " << lo.first
       << " " << Dbs(lo.second) << "): here " << Dbs(reduction(hi.first)) << " vs " << Dbs(reduction(lo.first))
       << ". " << (paper_order == here_order ? "Holds." : "Does not hold at the hand-tuned values.") << "\n";
  }
  {
    bool all_settle = true, all_faster = true;
    std::string list;
    const double afc_settle = JsonNumber(VariantNamed(cv, baseline)["metrics"], "settling_time");
    for (const json& v : cv) {
      const std::string name = v["name"];
      if (name == "passive" || name == baseline) continue;
      const double ts = JsonNumber(v["metrics"], "settling_time");
      all_settle = all_settle && ts < settings.reported_settling_s;
      all_faster = all_faster && ts < afc_settle;
      list += (list.empty() ? "" : ", ") + name + " " + Sig(ts, 3) + " s";
    }
    md << "- **With shaping the vibration settles in under " << Sig(settings.reported_settling_s) << " s, much less than with AFC**: ";
    if (std::isnan(afc_settle)) {
      md << "not measured: the settling time is defined on a bump, step or csv road only, not on this "
         << RoadTypeName(run.study.config.road.type) << " road.\n";
    } else {
      md << list << " against " << baseline << " " << Sig(afc_settle, 3) << " s (2 % band). "
       << (all_settle ? "Under the bound: holds. " : "Not all under the bound. ")
       << (all_faster ? "All faster than " + baseline + ": holds." : "Not all faster than " + baseline + ".") << "\n";
    }
  }
  {
    std::string best_name;
    double best_rms = 1e300;
    for (const json& v : cv)
      if (v["name"] != "passive" && v["metrics"]["rms_body_acc"].get<double>() < best_rms) {
        best_rms = v["metrics"]["rms_body_acc"];
        best_name = v["name"];
      }
    md << "- **AFCIS with 4 impulses performs best** (paper, Figure 6): the lowest RMS body acceleration here is "
       << best_name << " (" << Sig(best_rms) << " m/s^2). " << (best_name == MostImpulses(run).name ? "Holds." : "Does not hold.") << "\n";
  }
  const long segment = std::min<long>(study.config.SampleCount() + 1, study.psd.max_segment);
  md << "\nLikely reasons for differences: the paper's PD gains, estimated mass, shaper design frequency and damping, "
        "force-loop realisation and bump height are not given, and the PSD reduction at one mode depends strongly on how "
        "far the design frequency sits from the closed-loop mode and on the PSD's frequency resolution "
        "(a single " << segment << "-sample Welch segment gives "
     << Sig(study.config.controller.rate / segment, 3)
     << " Hz bins). A 26 dB reduction is a factor of 400 in power at one bin; the tuned tables show how much of it this model can give.\n\n";
}

}  // namespace afcis
