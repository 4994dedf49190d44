// Kernel benchmarks (Google Benchmark). Method: each case runs until Google
// Benchmark's timing is stable; the README quotes the mean of 5 repetitions
// from `build/bench/afcis_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true`.
#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include "objectives/simulate_metrics.h"
#include "sim/simulator.h"

namespace afcis {
namespace {

// One right-hand-side evaluation of the plant with the actuator active.
void BM_RightHandSide(benchmark::State& state) {
  const QuarterCar<double> plant(VehicleParams{}, ActuatorParams<double>{}, true);
  State<double> x{0.01, 0.1, 0.002, -0.2, 1e6, 1e-4}, dx;
  double zr = 0.01;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(zr);
    plant.Derivative(x, 0.01, zr, dx);
    benchmark::DoNotOptimize(dx);
  }
}
BENCHMARK(BM_RightHandSide);

// The default 5 s study (RK4, 2 substeps, 5001 samples) to streaming metrics, no trace.
void BM_SimulateStreamingMetrics(benchmark::State& state) {
  const SimulationConfig config;
  const Road road = MakeRoad(config.road);
  const ImpulseSequence shaper = DesignShaper(config.shaper);
  for (auto _ : state) benchmark::DoNotOptimize(SimulateMetrics(config, PsdOptions{}, road, shaper));
}
BENCHMARK(BM_SimulateStreamingMetrics)->Unit(benchmark::kMicrosecond);

// The same simulation storing every row, no metrics.
void BM_SimulateStoredTrace(benchmark::State& state) {
  const SimulationConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(SimulateTrace(config));
}
BENCHMARK(BM_SimulateStoredTrace)->Unit(benchmark::kMicrosecond);

// The same simulation with CVODE (BDF, rtol 1e-8), streaming metrics.
void BM_SimulateCvode(benchmark::State& state) {
  SimulationConfig config;
  config.simulation.integrator = Integrator::kCvode;
  for (auto _ : state) benchmark::DoNotOptimize(SimulateMetrics(config, PsdOptions{}));
}
BENCHMARK(BM_SimulateCvode)->Unit(benchmark::kMillisecond);

// RK4 with the five hydraulic parameters as ceres::Jet<double, 5>.
void BM_SimulateJet5(benchmark::State& state) {
  using Jet = ceres::Jet<double, 5>;
  const SimulationConfig config;
  const Road road = MakeRoad(config.road);
  const ImpulseSequence shaper = DesignShaper(config.shaper);
  ActuatorParams<Jet> actuator = config.actuator.Cast<Jet>();
  actuator.alpha.v[0] = 1;
  actuator.beta.v[1] = 1;
  actuator.gamma.v[2] = 1;
  actuator.valve_gain.v[3] = 1;
  actuator.valve_time_constant.v[4] = 1;
  for (auto _ : state) {
    Jet sum(0.0);
    SimulateRk4<Jet>(config, actuator, road, shaper,
                     [&](const TraceRow<Jet>& r) { sum += r.body_acc_mps2 * r.body_acc_mps2; });
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_SimulateJet5)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace afcis

BENCHMARK_MAIN();
