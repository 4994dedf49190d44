// The JSON pieces every run's summary.json is made of: metrics with their
// units, the simulation outcome, the resolved configuration, the version.
#pragma once

#include "base/json.h"
#include "study/study_file.h"
#include "objectives/metrics.h"
#include "sim/sampled_loop.h"

namespace afcis {

// {"rms_body_acc": 0.88, ...} in the units of kMetricTable.
nlohmann::json MetricsJson(const Metrics& metrics);
// The inverse, for reports rebuilt from summary.json: a missing or null
// (NaN written by JSON) metric is NaN.
Metrics MetricsFromJson(const nlohmann::json& j);
// A number from summary.json: null (how JSON writes NaN) or absent is NaN.
double JsonNumber(const nlohmann::json& object, const char* key);
// {"rms_body_acc": "m/s^2", ...}
nlohmann::json MetricUnitsJson();
nlohmann::json OutcomeJson(const SimulationOutcome& outcome);
// The resolved study (every key, defaults included) as nested objects.
nlohmann::json ConfigurationJson(const Study& study);
// Version, build type and compiler of this binary.
nlohmann::json VersionJson();

}  // namespace afcis
