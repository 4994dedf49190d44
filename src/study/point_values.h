// The values that define one point of a run: a tuning, sweep or Pareto
// variable's value, a simulate_many column, each a study key and its value.
// The engine resolves a study at a point (engine/study_point.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/simulation_config.h"

namespace afcis {

struct KeyValue {
  std::string path;                 // a study key, e.g. "controller.kp"
  double number = 0;                // its value, for a numeric key
  std::optional<std::string> text;  // its value, for a key that takes text
};

using PointValues = std::vector<KeyValue>;

// Sets each key of `point` on `config` (SetNumber / SetText: range-checked).
void ApplyPointValues(SimulationConfig& config, const PointValues& point);

}  // namespace afcis
