#include "app/paper/paper_mass_error.h"

#include <stdexcept>

#include "base/number_text.h"
#include "base/parallel_for.h"
#include "control/input_shaper.h"
#include "results/report_table.h"
#include "results/summary_json.h"

namespace afcis {

const NamedStudy& MostImpulses(const PaperRun& run) {
  const NamedStudy* most = nullptr;
  std::size_t most_impulses = 0;
  for (const NamedStudy& v : run.variants) {
    const std::size_t n = DesignShaper(v.study.config.shaper).size();
    if (n > most_impulses) {
      most_impulses = n;
      most = &v;
    }
  }
  if (most == nullptr) throw std::runtime_error("reproduction: the study has no variants");
  return *most;
}

nlohmann::json RunMassEstimateError(const PaperRun& run) {
  const NamedStudy* afc = nullptr;
  for (const NamedStudy& v : run.variants)
    if (v.name == run.baseline) afc = &v;
  if (afc == nullptr) throw std::runtime_error("reproduction: no variant named " + run.baseline);
  const NamedStudy* most = &MostImpulses(run);
  std::vector<std::pair<const NamedStudy*, double>> cases;
  for (const NamedStudy* v : {afc, most})
    for (double ratio : run.spec.mass_ratios) cases.push_back({v, ratio});
  std::vector<Metrics> metrics(cases.size());
  ParallelFor(static_cast<long>(cases.size()), run.ctx.jobs, [&](long i) {
    const Study& s = cases[i].first->study;
    const double m = cases[i].second * s.config.vehicle.sprung_mass;
    metrics[i] = SimulateTraceMetrics(WithOverrides(s, {"controller.mass_estimate=" + FormatNumber(m)}));
  });
  nlohmann::json mass = nlohmann::json::array();
  for (std::size_t i = 0; i < cases.size(); ++i)
    mass.push_back({{"name", cases[i].first->name}, {"mass_ratio", cases[i].second},
                    {"metrics", MetricsJson(metrics[i])}});
  return mass;
}

void WriteMassErrorSection(std::ostream& md, const nlohmann::json& mass) {
  md << "\n### Mass-estimate error\n\nM' as a multiple of the true sprung mass, on the bump:\n\n";
  MarkdownTable table({"variant", "M'/ms", "RMS acc (m/s^2)", "max susp defl (m)", "settling (s)",
                       "PSD at mode (dB)"});
  for (const nlohmann::json& v : mass) {
    const nlohmann::json& m = v["metrics"];
    table.Row({v["name"], Sig(v["mass_ratio"]), Sig(m["rms_body_acc"]), Sig(m["max_susp_defl"]),
               Sig(JsonNumber(m, "settling_time"), 3), Sig(m["mode_psd_db"])});
  }
  md << table.Render();
}

}  // namespace afcis
