// The [sweep] section of a study:
//   [sweep] method = "grid" | "lhs" | "sobol" | "random", samples (lhs, sobol,
//           random), seed, metrics = [...] (recorded per point; default all),
//           chunk (points per work unit and per catalogue transaction, default 32)
//   [[sweep.variables]] path (any study key), then either lower, upper,
//           count (grid levels), scale = "linear" | "log" for a numeric key, or
//           values = [...] for a categorical one (shaper.type, road.class, ...).
// An [objective] section, if present, is evaluated at every point (its passive
// baseline on that point's road and vehicle).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/study_file.h"
#include "objectives/composite_objective.h"
#include "study/point_values.h"
#include "tuners/sweep_design.h"

namespace afcis {

struct SweepSpec {
  SweepDesign design;
  std::vector<SweepVariable> variables;
  std::vector<MetricInfo> metrics;
  std::optional<ObjectiveSpec> objective;
  long chunk = 32;
};

SweepSpec ReadSweepSpec(const Study& study);

// The design's coordinates u of a point as study keys and values (engine/study_point.h
// resolves the study there). `road` is the base study's road type (a choice of a
// numeric road key is a number).
PointValues SweepPoint(const std::vector<SweepVariable>& variables, const std::vector<double>& u,
                       RoadType road);

// {"controller.mass_estimate": 217.5, "shaper.type": "zvd"}, as stored per point.
std::string PointParametersJson(const std::vector<SweepVariable>& variables, const std::vector<double>& u);

}  // namespace afcis
