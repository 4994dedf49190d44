#include "app/paper/paper_iso_road.h"

#include "base/number_text.h"
#include "base/parallel_for.h"
#include "results/report_table.h"
#include "results/summary_json.h"

namespace afcis {

nlohmann::json RunIsoRoadComparison(const PaperRun& run) {
  const std::vector<std::string> iso_road{"road.type=\"iso8608\"",
                                          "road.class=\"" + run.spec.iso_class + "\"",
                                          "road.speed=" + FormatNumber(run.spec.iso_speed)};
  std::vector<std::pair<std::string, Study>> runs{
      {"passive", WithRoad(WithOverrides(run.study, {"controller.type=\"passive\""}), iso_road)}};
  for (const NamedStudy& v : run.variants) runs.push_back({v.name, WithRoad(v.study, iso_road)});
  std::vector<Metrics> metrics(runs.size());
  ParallelFor(static_cast<long>(runs.size()), run.ctx.jobs,
              [&](long i) { metrics[i] = SimulateTraceMetrics(runs[i].second); });
  nlohmann::json iso = nlohmann::json::array();
  for (std::size_t i = 0; i < runs.size(); ++i)
    iso.push_back({{"name", runs[i].first}, {"metrics", MetricsJson(metrics[i])}});
  return iso;
}

void WriteIsoRoadSection(std::ostream& md, const PaperRun& run, const nlohmann::json& iso) {
  md << "\n### ISO 8608 class " << run.spec.iso_class << " road at " << Sig(run.spec.iso_speed)
     << " m/s\n\nThe road fades in from rest over its first " << Sig(Iso8608Params{}.fade_in)
     << " s (`road.fade_in`, a raised cosine): the car starts at rest on level ground, not on a step of the "
        "random profile's initial height. The metrics are over the whole run, the fade included.\n\n";
  MarkdownTable table({"variant", "RMS acc (m/s^2)", "ISO Wk RMS (m/s^2)", "comfort",
                       "max susp defl (m)", "RMS tyre defl (m)", "PSD at mode (dB)"});
  for (const nlohmann::json& v : iso) {
    const nlohmann::json& m = v["metrics"];
    table.Row({v["name"], Sig(m["rms_body_acc"]), Sig(m["iso2631_wk_rms"]),
               std::string(ComfortLabel(m["iso2631_wk_rms"].get<double>())), Sig(m["max_susp_defl"]),
               Sig(m["rms_tyre_defl"]), Sig(m["mode_psd_db"])});
  }
  md << table.Render();
}

}  // namespace afcis
