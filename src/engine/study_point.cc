#include "engine/study_point.h"

#include "study/resolved_study.h"

namespace afcis {
namespace {

struct Resolution {
  SimulationConfig design;     // the base car with the point's design
  SimulationConfig simulated;  // what runs: the scenario's plant and road, the design's controller
  DerivedKeys derived;         // the keys the rule set at this point
};

Resolution Resolve(const Study& base, const PointValues& point, const Study* scenario) {
  Resolution r{base.config, {}, scenario ? scenario->derived_keys : base.derived_keys};
  if (scenario != nullptr) {
    r.design.controller = scenario->config.controller;
    r.design.shaper = scenario->config.shaper;
  }
  ApplyPointValues(r.design, point);
  for (const KeyValue& kv : point) r.derived = r.derived.Without(kv.path);
  ApplyDesignRule(r.design, r.derived);
  if (scenario == nullptr) {
    r.simulated = r.design;
    return r;
  }
  r.simulated = scenario->config;
  ApplyPointValues(r.simulated, point);
  r.simulated.controller = r.design.controller;
  r.simulated.shaper = r.design.shaper;
  return r;
}

}  // namespace

SimulationConfig ConfigAtPoint(const Study& base, const PointValues& point, const Study* scenario) {
  return Resolve(base, point, scenario).simulated;
}

Study StudyAtPoint(const Study& base, const PointValues& point, const Study* scenario) {
  Resolution r = Resolve(base, point, scenario);
  Study s = scenario != nullptr ? *scenario : base;
  s.derived = DerivationNotes(r.design, r.derived, /*at_point=*/true);
  s.derived_keys = {};
  // The design's result is written; editing kp in the file no longer moves it.
  r.simulated.shaper.design = ShaperDesign::kFixed;
  s.config = std::move(r.simulated);
  s.meta.kind = StudyKind::kSimulate;
  for (std::string_view section : kDeferredSections) s.document.erase(section);
  // The document as the written file holds it, so that a study made from this one
  // (WithOverrides) starts from the point, not from the base study.
  s.document = toml::parse(ResolvedStudyToml(s), s.source.string());
  return s;
}

std::vector<SimulationConfig> ScenarioConfigsAtPoint(const Study& base,
                                                     const std::vector<NamedStudy>& scenarios,
                                                     const PointValues& point) {
  std::vector<SimulationConfig> configs;
  configs.reserve(scenarios.size());
  for (const NamedStudy& s : scenarios) configs.push_back(ConfigAtPoint(base, point, &s.study));
  return configs;
}

SimulationOutcome NoDesignOutcome() {
  SimulationOutcome outcome;
  outcome.diverged = true;
  outcome.fault = SimulationFault::kNoDesign;
  return outcome;
}

}  // namespace afcis
