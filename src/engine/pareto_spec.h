// The sections of a Pareto study (kind = "pareto"):
//   [pareto]  objectives = ["rms_body_acc", "max_susp_defl"]  2 or 3 metric names, minimised
//             normalise = true    each divided by the passive car's on the same road
//             aggregate = "mean" | "max"   over [[objective.scenarios]]
//             method = "epsilon" (default) | "nsga2" | "moead"
//             points = 25         front points wanted (>= 2): the epsilon grid's size
//                                 (k = 3: round(sqrt(points)) per axis), the default population
//             reference = [...]   hypervolume reference point, one value per objective
//                                 (default: the passive car's values, 1 when normalised)
//             nsga2 and moead only: islands (4), population (points rounded up to a
//             multiple of 4, at least 8), generations (40, per island), epoch (10:
//             generations between migrations), migrants (2)
//   [tune], [[tune.variables]]  the search space and the inner NLopt settings as for
//             tuning (epsilon: max_evals per subproblem, `starts` per anchor);
//             tune.algorithm defaults to LN_COBYLA and must take inequality constraints;
//             tune.max_time must be 0 (a time limit would make the front depend on the
//             machine's speed, and --resume replays each finished subproblem)
//   [[constraints]], [[objective.scenarios]], objective.divergence_penalty: as for
//             tuning; objective.weights, normalise and aggregate belong in [pareto].
#pragma once

#include <string_view>
#include <vector>

#include "objectives/composite_objective.h"
#include "study/study_file.h"
#include "engine/tune_spec.h"
#include "tuners/pagmo_moo.h"

namespace afcis {

enum class ParetoMethod { kEpsilon, kNsga2, kMoead };

struct ParetoSpec {
  std::vector<MetricInfo> objectives;
  bool normalise = true;
  Aggregate aggregate = Aggregate::kMean;
  ParetoMethod method = ParetoMethod::kEpsilon;
  int points = 25;
  std::vector<double> reference;  // empty: the passive car's values
  PopulationSettings population;  // nsga2, moead (seed and penalty from [tune])
  TuneSpec tune;  // variables, NLopt settings, constraints, scenarios, divergence penalty
};

// Every error is a StudyError with its place.
ParetoSpec ReadParetoSpec(const Study& study);

std::string_view MethodName(ParetoMethod method);

// Objective j alone as a composite objective (weight 1, the [pareto]
// normalisation and aggregation); the study's constraints go with objective 0.
ObjectiveSpec ObjectiveOf(const ParetoSpec& spec, std::size_t j);

}  // namespace afcis
