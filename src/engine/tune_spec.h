// The tuning sections of a study (DESIGN.md "Study files"):
//   [objective]   weights = { rms_body_acc = 1.0, ... } (metric names of docs/model.md section 7),
//                 normalise = true, aggregate = "mean" | "max", divergence_penalty = 1e3;
//                 [[objective.scenarios]] name + overrides (several roads, speeds, payloads)
//   [[constraints]] metric = "max_susp_defl", max = 0.06   (metric <= max in every scenario)
//   [tune]        algorithm, local_algorithm, max_evals, max_time (s), ftol_rel, xtol_rel,
//                 starts, seed, penalty_weight;
//                 [[tune.variables]] path, lower, upper, initial (default: the study's
//                 value), scale = "linear" | "log"
#pragma once

#include <string>
#include <vector>

#include "study/point_values.h"
#include "study/study_file.h"
#include "study/study_variants.h"
#include "objectives/composite_objective.h"
#include "tuners/nlopt_search.h"

namespace afcis {

struct TuneSpec {
  ObjectiveSpec objective;
  std::vector<NamedStudy> scenarios;  // the study itself when none is given
  SearchSettings search;
  std::vector<SearchVariable> variables;  // name = the study key path
};

// [objective] and [[constraints]] (defaults: rms_body_acc, no constraint).
ObjectiveSpec ReadObjectiveSpec(const Study& study);
// The scenarios of [[objective.scenarios]], or the study itself as "nominal".
std::vector<NamedStudy> ReadScenarios(const Study& study);
// Everything a tune study needs; every error is a StudyError with its place.
TuneSpec ReadTuneSpec(const Study& study);

// The point x of the search: each variable's key and value (engine/study_point.h
// resolves the study there).
PointValues SearchPoint(const std::vector<SearchVariable>& variables, std::span<const double> x);

}  // namespace afcis
