// What every process of a Pareto run builds from a pareto study: the spec, one
// composite objective per objective (the passive baselines simulated once per
// scenario), and the multi-objective problem the methods minimise. Its value
// per point: the objectives, the study's constraints (as tuning scales them),
// and as extras every metric aggregated over the scenarios as the objectives
// are (mean or max), in kMetricTable order, then the first divergence time or NaN.
// A batch runs scenario by scenario in the batched kernel (8 lanes per chunk,
// chunks over threads) unless a variable changes the road.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "objectives/composite_objective.h"
#include "engine/pareto_spec.h"
#include "study/study_file.h"
#include "tuners/multi_objective.h"

namespace afcis {

class ParetoProblem {
 public:
  // `seed` replaces tune.seed.
  ParetoProblem(const Study& study, std::optional<std::uint64_t> seed);
  ParetoProblem(const ParetoProblem&) = delete;
  ParetoProblem& operator=(const ParetoProblem&) = delete;

  const Study study;  // the base study every point is resolved on (engine/study_point.h)
  const ParetoSpec spec;
  const std::vector<CompositeObjective> objectives;
  MooProblem problem;

  // The passive car's objective values: 1 each when normalised.
  std::vector<double> PassiveObjectives() const;
  // [pareto] reference, else the passive car's values.
  std::vector<double> Reference() const;
  // Objectives whose passive value is 0 somewhere (taken raw there).
  std::vector<std::string> Warnings() const;
  // The value of one point from its runs on the scenarios.
  MooValue ValueOf(const std::vector<ScenarioOutcome>& runs) const;

 private:
  std::vector<MooValue> Evaluate(const std::vector<std::vector<double>>& xs, int jobs) const;

  PsdOptions psd_;
  std::vector<Road> roads_;  // one per scenario
  bool road_varies_ = false;
};

// The study with the values x of the variables, as a simulate study.
Study ParetoPointStudy(const Study& study, const ParetoSpec& spec, const std::vector<double>& x);

}  // namespace afcis
