// What every process of a tuning run builds from a tune study: the search
// space, the composite objective over the scenarios, and the problem NLopt
// minimises (its extras per evaluation: every metric's mean over the
// scenarios, in kMetricTable order, the first divergence time or NaN, then
// per scenario its objective and constraint metrics: results/tune_report.h).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "objectives/composite_objective.h"
#include "study/study_file.h"
#include "engine/tune_spec.h"
#include "tuners/nlopt_search.h"

namespace afcis {

// The metrics history.csv records per scenario: the objective's terms, then the
// constraints' metrics, each once.
std::vector<MetricInfo> ScenarioHistoryMetrics(const ObjectiveSpec& objective);

class TuneProblem {
 public:
  // `seed` replaces tune.seed; `jobs` threads run the starts.
  TuneProblem(const Study& study, std::optional<std::uint64_t> seed, int jobs);
  TuneProblem(const TuneProblem&) = delete;
  TuneProblem& operator=(const TuneProblem&) = delete;

  const Study study;  // the base study every point is resolved on (engine/study_point.h)
  const TuneSpec spec;
  const CompositeObjective objective;
  SearchProblem problem;
};

// The study at the point x (StudyAtPoint): the base study's own, or with
// `scenario` one of spec.scenarios, as a simulate study with every derived value explicit.
Study TunedStudy(const Study& study, const TuneSpec& spec, const std::vector<double>& x,
                 const Study* scenario = nullptr);

// Each scenario's run at the point x; a point without a valid design is not
// simulated (NoDesignOutcome in every scenario).
Evaluation EvaluateAtPoint(const Study& study, const TuneSpec& spec, const CompositeObjective& objective,
                           std::span<const double> x);

}  // namespace afcis
