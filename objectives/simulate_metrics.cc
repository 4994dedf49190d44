#include "objectives/simulate_metrics.h"

#include <stdexcept>

#include "objectives/streaming_metrics.h"
#include "sim/batch_simulator.h"

namespace afcis {

MetricContext MakeMetricContext(const SimulationConfig& config, const PsdOptions& psd,
                                double final_reference) {
  MetricContext ctx;
  ctx.rate = config.controller.rate;
  ctx.tyre_stiffness = config.vehicle.tyre_stiffness;
  ctx.static_load = config.vehicle.StaticLoad();
  ctx.deflection_limit = config.vehicle.deflection_limit;
  ctx.unilateral = config.vehicle.tyre_contact == TyreContact::kUnilateral;
  ctx.final_reference = final_reference;
  ctx.settling_defined = IsTransientRoad(config.road.type);
  ctx.psd = psd;
  return ctx;
}

MetricRun SimulateMetrics(const SimulationConfig& config, const PsdOptions& psd,
                          const Road& road, const ImpulseSequence& shaper) {
  StreamingMetrics metrics(MakeMetricContext(config, psd, FinalReference(config, road, shaper)),
                           config.SampleCount() + 1);
  MetricRun run;
  run.outcome =
      Simulate(config, road, shaper, [&](const TraceRow<double>& row) { metrics.Add(row); });
  run.metrics = metrics.Finish();
  return run;
}

MetricRun SimulateMetrics(const SimulationConfig& config, const PsdOptions& psd) {
  return SimulateMetrics(config, psd, MakeSimulationRoad(config), DesignShaper(config.shaper));
}

std::vector<MetricRun> SimulateMetricsBatched(std::span<const SimulationConfig> configs,
                                              const PsdOptions& psd, const Road& road,
                                              std::span<const ImpulseSequence> shapers) {
  if (shapers.size() != configs.size())
    throw std::invalid_argument("SimulateMetricsBatched: one impulse sequence per configuration");
  const std::size_t n = configs.size();
  std::vector<MetricRun> runs(n);
  std::vector<StreamingMetrics> metrics;
  metrics.reserve(kBatchLanes8);
  for (std::size_t first = 0; first < n;) {
    std::size_t end = first + 1;
    if (!BatchUnsupported(configs[first]))
      while (end < n && end - first < kBatchLanes8 && !BatchIncompatibility(configs[first], configs[end]))
        ++end;
    if (end - first == 1) {
      runs[first] = SimulateMetrics(configs[first], psd, road, shapers[first]);
      first = end;
      continue;
    }
    metrics.clear();
    for (std::size_t i = first; i < end; ++i)
      metrics.emplace_back(MakeMetricContext(configs[i], psd, FinalReference(configs[i], road, shapers[i])),
                           configs[i].SampleCount() + 1);
    const auto outcomes = SimulateBatch<kBatchLanes8>(
        configs.subspan(first, end - first), road, shapers.subspan(first, end - first),
        [&](int lane, const TraceRow<double>& row) { metrics[lane].Add(row); });
    for (std::size_t i = first; i < end; ++i) runs[i] = {metrics[i - first].Finish(), outcomes[i - first]};
    first = end;
  }
  return runs;
}

}  // namespace afcis
