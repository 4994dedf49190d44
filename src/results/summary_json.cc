#include "results/summary_json.h"

#include <cmath>

#include "study/resolved_study.h"

#include <sstream>
#include <toml++/toml.h>

namespace afcis {

nlohmann::json MetricsJson(const Metrics& metrics) {
  nlohmann::json j = nlohmann::json::object();
  // JSON has no NaN: a metric not reported (settling_time on a sine or ISO road) is null.
  for (const MetricInfo& info : kMetricTable) {
    const double value = metrics.*info.member;
    j[std::string(info.name)] = std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value);
  }
  return j;
}

Metrics MetricsFromJson(const nlohmann::json& j) {
  Metrics m;
  for (const MetricInfo& info : kMetricTable) m.*info.member = JsonNumber(j, std::string(info.name).c_str());
  return m;
}

double JsonNumber(const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>() : std::nan("");
}

nlohmann::json MetricUnitsJson() {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricInfo& info : kMetricTable) j[std::string(info.name)] = std::string(info.unit);
  return j;
}

nlohmann::json OutcomeJson(const SimulationOutcome& outcome) {
  nlohmann::json j{{"diverged", outcome.diverged}, {"rows", outcome.rows}};
  if (outcome.diverged) {
    j["divergence_time_s"] = outcome.divergence_time;
    j["reason"] = FaultName(outcome.fault);
  }
  return j;
}

nlohmann::json ConfigurationJson(const Study& study) {
  const toml::table resolved = toml::parse(ResolvedStudyToml(study));
  std::ostringstream out;
  out << toml::json_formatter{resolved};
  return nlohmann::json::parse(out.str());
}

nlohmann::json VersionJson() {
  return {{"afcis", AFCIS_VERSION},
          {"compiler", __VERSION__},
#ifdef NDEBUG
          {"assertions", false}
#else
          {"assertions", true}
#endif
  };
}

}  // namespace afcis
