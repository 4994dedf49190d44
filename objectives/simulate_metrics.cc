#include "objectives/simulate_metrics.h"

#include "objectives/streaming_metrics.h"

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
  return SimulateMetrics(config, psd, MakeRoad(config.road), DesignShaper(config.shaper));
}

}  // namespace afcis
