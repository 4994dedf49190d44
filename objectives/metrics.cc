#include "objectives/metrics.h"

namespace afcis {

std::optional<MetricInfo> FindMetric(std::string_view name) {
  for (const MetricInfo& info : kMetricTable)
    if (info.name == name) return info;
  return std::nullopt;
}

std::string_view ComfortLabel(double weighted_rms) {
  if (weighted_rms < 0.315) return "not uncomfortable";
  if (weighted_rms < 0.63) return "a little uncomfortable";
  if (weighted_rms < 1.0) return "fairly uncomfortable";
  if (weighted_rms < 1.6) return "uncomfortable";
  if (weighted_rms < 2.5) return "very uncomfortable";
  return "extremely uncomfortable";
}

}  // namespace afcis
