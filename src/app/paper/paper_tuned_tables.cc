#include "app/paper/paper_tuned_tables.h"

#include <algorithm>

#include "base/number_text.h"
#include "engine/study_point.h"
#include "objectives/composite_objective.h"
#include "results/report_table.h"
#include "results/summary_json.h"
#include "engine/tune_spec.h"
#include "tuners/nlopt_search.h"

namespace afcis {
namespace {

using json = nlohmann::json;

struct Tuned {
  std::vector<SearchVariable> variables;
  std::vector<double> x;
  Metrics metrics;
  bool feasible = false;
  long evaluations = 0;
};

// Minimise the first-mode PSD level subject to max_susp_defl <= limit.
Tuned TuneForModeLevel(const Study& study, std::vector<SearchVariable> variables,
                       const ReproductionSpec& settings, const RunContext& ctx) {
  ObjectiveSpec spec;
  spec.terms = {{*FindMetric("mode_psd_db"), 1.0}};
  spec.normalise = false;
  spec.constraints = {{*FindMetric("max_susp_defl"), study.config.vehicle.deflection_limit}};
  const CompositeObjective objective(spec, {{"nominal", study.config}}, study.psd);
  SearchProblem problem;
  problem.constraint_count = 1;
  problem.evaluate = [&](std::span<const double> x) {
    Evaluation e;
    try {
      e = objective.Evaluate({ConfigAtPoint(study, SearchPoint(variables, x))});
    } catch (const DesignError&) {
      e = objective.Score({{{}, NoDesignOutcome()}});
    }
    return ProblemValue{e.objective, e.constraints, e.diverged_scenarios > 0, {}};
  };
  SearchSettings s;
  s.algorithm = "LN_COBYLA";
  s.max_evals = settings.tune_max_evals;
  s.starts = settings.tune_starts;
  s.seed = ctx.seed.value_or(2008);
  s.jobs = ctx.jobs;
  s.xtol_rel = 1e-4;
  s.ftol_rel = 1e-6;
  const SearchResult r = Search(problem, variables, s, ctx.interrupted);
  Tuned t;
  t.variables = variables;
  t.x = r.best_x;
  t.feasible = r.best.feasible;
  t.evaluations = static_cast<long>(r.history.size());
  t.metrics = SimulateTraceMetrics(StudyAtPoint(study, SearchPoint(variables, t.x)));
  return t;
}

std::vector<SearchVariable> ShaperVariables(const Study& s) {
  const double f = s.config.shaper.primary.frequency, z = s.config.shaper.primary.damping;
  return {{"shaper.frequency", 0.5, std::min(3.0, 0.49 * s.config.controller.rate), std::clamp(f, 0.5, 3.0), false},
          {"shaper.damping", 0.0, 0.6, std::clamp(z, 0.0, 0.6), false}};
}

std::vector<SearchVariable> ControllerVariables(const Study& s) {
  const ControllerParams& c = s.config.controller;
  const double ms = s.config.vehicle.sprung_mass;
  std::vector<SearchVariable> v{
      {"controller.kp", 2000, 1e5, std::clamp(c.kp, 2000.0, 1e5), true},
      {"controller.kd", 100, 1e4, std::clamp(c.kd, 100.0, 1e4), true},
      {"controller.mass_estimate", 0.5 * ms, 1.5 * ms, std::clamp(c.mass_estimate, 0.5 * ms, 1.5 * ms), false}};
  if (s.config.shaper.primary.type != ShaperType::kNone)
    for (const SearchVariable& sv : ShaperVariables(s)) v.push_back(sv);
  return v;
}

}  // namespace

json TuneVariantsForModeLevel(const PaperRun& run) {
  json shaper_tuned = json::array(), controller_tuned = json::array();
  for (const NamedStudy& v : run.variants) {
    if (run.ctx.Interrupted()) break;
    if (v.study.config.shaper.primary.type != ShaperType::kNone) {
      const Tuned t = TuneForModeLevel(v.study, ShaperVariables(v.study), run.spec, run.ctx);
      shaper_tuned.push_back({{"name", v.name}, {"frequency_hz", t.x[0]}, {"damping", t.x[1]},
                              {"feasible", t.feasible}, {"evaluations", t.evaluations},
                              {"metrics", MetricsJson(t.metrics)}});
    }
    const Tuned c = TuneForModeLevel(v.study, ControllerVariables(v.study), run.spec, run.ctx);
    json params = json::object();
    for (std::size_t i = 0; i < c.variables.size(); ++i) params[c.variables[i].name] = c.x[i];
    controller_tuned.push_back({{"name", v.name}, {"parameters", params}, {"feasible", c.feasible},
                                {"evaluations", c.evaluations}, {"metrics", MetricsJson(c.metrics)}});
  }
  return {{"shaper_tuned", shaper_tuned}, {"controller_tuned", controller_tuned}};
}

void WriteTunedTables(std::ostream& md, const PaperRun& run, const json& tuned) {
  const std::string& baseline = run.baseline;
  const double limit = run.study.config.vehicle.deflection_limit;
  const json& base = VariantNamed(run.compare_variants, baseline)["metrics"];
  md << "## At each shaper's best\n\nNLopt (LN_COBYLA, " << run.spec.tune_starts << " starts, at most "
     << run.spec.tune_max_evals << " evaluations each) minimises the first-mode PSD level subject to max_susp_defl <= "
     << Sig(limit) << " m. Reductions are against the hand-tuned " << baseline << " (" << Dbs(base["mode_psd_db"]) << ").\n\n";
  MarkdownTable st({"variant", "frequency (Hz)", "damping", "PSD at mode (dB)", "reduction vs " + baseline,
                    "RMS acc (m/s^2)", "max susp defl (m)", "settling (s)", "feasible"});
  for (const json& s : tuned["shaper_tuned"]) {
    const json& m = s["metrics"];
    st.Row({s["name"], Sig(s["frequency_hz"]), Sig(s["damping"]), Sig(m["mode_psd_db"]),
            Dbs(base["mode_psd_db"].get<double>() - m["mode_psd_db"].get<double>()), Sig(m["rms_body_acc"]),
            Sig(m["max_susp_defl"]), Sig(m["settling_time"], 3), s["feasible"].get<bool>() ? "yes" : "no"});
  }
  md << "Shaper frequency and damping tuned, controller as assumed:\n\n" << st.Render() << "\n";
  double tuned_afc_level = base["mode_psd_db"];
  for (const json& s : tuned["controller_tuned"])
    if (s["name"] == baseline) tuned_afc_level = s["metrics"]["mode_psd_db"];
  MarkdownTable ct({"variant", "parameters", "PSD at mode (dB)", "reduction vs tuned " + baseline,
                    "RMS acc (m/s^2)", "max susp defl (m)", "settling (s)", "feasible"});
  for (const json& s : tuned["controller_tuned"]) {
    std::string params;
    for (const auto& [k, val] : s["parameters"].items()) params += (params.empty() ? "" : ", ") + k.substr(k.find('.') + 1) + " " + Sig(val);
    const json& m = s["metrics"];
    ct.Row({s["name"], params, Sig(m["mode_psd_db"]), Dbs(tuned_afc_level - m["mode_psd_db"].get<double>()),
            Sig(m["rms_body_acc"]), Sig(m["max_susp_defl"]), Sig(m["settling_time"], 3),
            s["feasible"].get<bool>() ? "yes" : "no"});
  }
  md << "The whole controller tuned (kp, kd, M', and the shaper where there is one):\n\n" << ct.Render() << "\n";
}

}  // namespace afcis
