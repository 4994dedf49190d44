#include "engine/simulated_study.h"

#include <vector>

#include "base/join.h"
#include "engine/study_point.h"
#include "study/study_error.h"
#include "study/study_kind_name.h"
#include "study/study_variants.h"
#include "engine/tune_spec.h"

namespace afcis {
namespace {

// A variant is a study of its own; a scenario runs the base study's design on its
// plant and road (StudyAtPoint: docs/model.md "Derived values at every point").
Study Pick(const Study& study, std::vector<NamedStudy> named, const std::string& name,
           const char* option, bool scenario) {
  std::vector<std::string> names;
  for (NamedStudy& n : named) {
    if (n.name == name)
      return scenario ? StudyAtPoint(study, {}, &n.study) : WithOverrides(n.study, {"study.kind=\"simulate\""});
    names.push_back("\"" + n.name + "\"");
  }
  throw StudyError(std::string(option) + " " + name + ": " + study.source.string() + " has no such name; " +
                   "it has " + Join(names, ", "));
}

}  // namespace

Study SimulatedStudy(const Study& study, const std::string& variant, const std::string& scenario) {
  const StudyKind kind = study.meta.kind;
  const std::string prefix = study.source.string() + ": a " + StudyKindName(kind) + " study: ";
  const bool variants = kind == StudyKind::kCompare || kind == StudyKind::kFrequency;
  const bool scenarios = kind == StudyKind::kTune || kind == StudyKind::kPareto;
  if (!variant.empty() && !variants)
    throw StudyError(prefix + "--variant picks one of the [[variants]] of a compare or frequency study");
  if (!scenario.empty() && !scenarios)
    throw StudyError(prefix + "--scenario picks one of the [[objective.scenarios]] of a tune or pareto study");
  if (kind == StudyKind::kSimulate) return study;
  if (variants && !variant.empty()) {
    // A variant of the user's named "passive" comes first and so replaces the automatic one.
    std::vector<NamedStudy> named = ReadNamedStudies(study, "variants");
    named.push_back({"passive", {}, WithOverrides(study, {"controller.type=\"passive\""})});
    return Pick(study, std::move(named), variant, "--variant", false);
  }
  if (scenarios && !scenario.empty()) return Pick(study, ReadScenarios(study), scenario, "--scenario", true);
  throw StudyError(prefix + "use afcis run" +
                   (variants ? " (or afcis simulate --variant NAME for one variant)"
                    : scenarios ? " (or afcis simulate --scenario NAME for one scenario)"
                                : ""));
}

}  // namespace afcis
