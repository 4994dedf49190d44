// Kernel benchmarks (Google Benchmark); bench/run_bench.sh runs them, the SciPy
// peer and bench/summarize.py, and bench/README.md quotes the medians.
//
// What each case isolates, on the default study (docs/model.md defaults: pd_afc,
// 5 cm bump, 5 s at 1000 Hz, RK4 with 2 substeps = 40000 right-hand sides):
//   RightHandSide          one f(x) with independent inputs (throughput)
//   RightHandSideChained   one f(x) plus its stage update x + h f, each input the
//                          previous output: the latency that bounds one simulation
//   Simulate/*             one simulation: the public streaming path
//                          (SimulateMetrics), the kernel with metrics whose tables
//                          are reused, the kernel alone, a stored trace, CVODE, Jet
//   Batch*                 B lanes in one SimulateBatch (sims = B)
//   NloptEvaluation        one evaluation of the tune_afcis problem inside Search
//   Sweep1000              1000 points, ParallelFor over --jobs threads (real time)
//   FrequencyLinear        a kind = "frequency" study's linear part: passive, AFC and
//                          AFCIS-2/3/4, each linearised (Jet Jacobian, exponentials),
//                          its modes and its response at 200 log-spaced frequencies
//   FrequencySine          the sine part: the same 5 variants on sine roads at 50
//                          frequencies (10 s settle, >= 2 s record), batched, over
//                          --jobs threads (real time)
// Counters: rhs_per_sim (right-hand sides per simulation) and sims (simulations,
// or evaluations, per iteration: time per simulation = time / sims).
//
// --afcis_peer_out=DIR writes the default study's parameters and metrics
// (workbench_metrics.json) and trace (workbench_trace.csv) for
// bench/peers/quarter_car_peer.py, and the integration errors of RK4 and CVODE
// (accuracy.json), then runs the benchmarks as usual.
#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "objectives/composite_objective.h"
#include "objectives/simulate_metrics.h"
#include "objectives/streaming_metrics.h"
#include "sim/batch_simulator.h"
#include "sim/simulator.h"
#include "analysis/frequency_response.h"
#include "analysis/linearised_loop.h"
#include "tuners/nlopt_search.h"
#include "analysis/sine_response.h"
#include "base/parallel_for.h"

namespace afcis {
namespace {

long RhsPerSimulation(const SimulationConfig& config) {
  return config.SampleCount() * config.simulation.substeps * 4;
}

// rhs_per_sim: right-hand sides per simulation; sims: simulations per
// iteration (time per simulation = time / sims).
void SetSimulationCounters(benchmark::State& state, const SimulationConfig& config,
                           double sims_per_iteration) {
  state.counters["rhs_per_sim"] = static_cast<double>(RhsPerSimulation(config));
  state.counters["sims"] = sims_per_iteration;
}

// StreamingMetrics for one configuration. SimulateMetrics builds one per run
// (its Hann window is shared per segment length, built once);
// the Reused cases copy a prototype instead, to show what construction costs.
StreamingMetrics MakeStreamingMetrics(const SimulationConfig& config, const Road& road,
                                      const ImpulseSequence& shaper) {
  return StreamingMetrics(
      MakeMetricContext(config, PsdOptions{}, FinalReference(config, road, shaper)),
      config.SampleCount() + 1);
}

void BM_RightHandSide(benchmark::State& state) {
  const QuarterCar<double> plant(VehicleParams{}, ActuatorParams<double>{}, Actuation::kActive);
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

// Euler steps at the RK4 stage length: every f depends on the previous one
// through x + h f, as the four stages of an RK4 step do.
void BM_RightHandSideChained(benchmark::State& state) {
  const QuarterCar<double> plant(VehicleParams{}, ActuatorParams<double>{}, Actuation::kActive);
  State<double> x{0.01, 0.1, 0.002, -0.2, 1e6, 1e-4}, dx;
  const double h = 2.5e-4;
  for (auto _ : state) {
    plant.Derivative(x, 0.01, 0.01, dx);
    ForEachStateIndex([&](int i) { x[i] = x[i] + h * dx[i]; });
  }
  benchmark::DoNotOptimize(x);
}
BENCHMARK(BM_RightHandSideChained);

// The default study through the public streaming path, as tuners and sweeps call it.
void BM_SimulateStreamingMetrics(benchmark::State& state) {
  const SimulationConfig config;
  const Road road = MakeRoad(config.road);
  const ImpulseSequence shaper = DesignShaper(config.shaper);
  for (auto _ : state)
    benchmark::DoNotOptimize(SimulateMetrics(config, PsdOptions{}, road, shaper));
  SetSimulationCounters(state, config, 1);
}
BENCHMARK(BM_SimulateStreamingMetrics)->Unit(benchmark::kMicrosecond);

// The same simulation and metrics, the metric tables built once.
void BM_SimulateReusedMetrics(benchmark::State& state) {
  const SimulationConfig config;
  const Road road = MakeRoad(config.road);
  const ImpulseSequence shaper = DesignShaper(config.shaper);
  const StreamingMetrics prototype = MakeStreamingMetrics(config, road, shaper);
  StreamingMetrics metrics = prototype;
  for (auto _ : state) {
    metrics = prototype;
    Simulate(config, road, shaper, [&](const TraceRow<double>& row) { metrics.Add(row); });
    benchmark::DoNotOptimize(metrics.Finish());
  }
  SetSimulationCounters(state, config, 1);
}
BENCHMARK(BM_SimulateReusedMetrics)->Unit(benchmark::kMicrosecond);

// The kernel alone: the observer keeps one sum.
void BM_SimulateKernelOnly(benchmark::State& state) {
  const SimulationConfig config;
  const Road road = MakeRoad(config.road);
  const ImpulseSequence shaper = DesignShaper(config.shaper);
  for (auto _ : state) {
    double sum = 0;
    Simulate(config, road, shaper, [&](const TraceRow<double>& row) { sum += row.body_acc_mps2; });
    benchmark::DoNotOptimize(sum);
  }
  SetSimulationCounters(state, config, 1);
}
BENCHMARK(BM_SimulateKernelOnly)->Unit(benchmark::kMicrosecond);

// Lanes of a sweep: the default study with kp and M' spread over lane index.
std::vector<SimulationConfig> SweepLanes(int count) {
  std::vector<SimulationConfig> lanes(count);
  for (int l = 0; l < count; ++l) {
    lanes[l].controller.kp = 15000.0 + 1000.0 * l;
    lanes[l].controller.mass_estimate = 260.0 + 10.0 * l;
  }
  return lanes;
}

// B lanes per SimulateBatch, streaming metrics per lane; `reuse` copies the
// metric prototype instead of constructing (all lanes share the metric context).
template <int B>
void BM_Batch(benchmark::State& state, bool reuse) {
  const std::vector<SimulationConfig> lanes = SweepLanes(B);
  const Road road = MakeRoad(lanes[0].road);
  const std::vector<ImpulseSequence> shapers(B, DesignShaper(lanes[0].shaper));
  const StreamingMetrics prototype = MakeStreamingMetrics(lanes[0], road, shapers[0]);
  std::vector<StreamingMetrics> metrics(B, prototype);
  for (auto _ : state) {
    for (int l = 0; l < B; ++l) {
      if (reuse) {
        metrics[l] = prototype;  // copy-assignment: no allocation
      } else {
        metrics[l] = MakeStreamingMetrics(lanes[l], road, shapers[l]);
      }
    }
    SimulateBatch<B>(lanes, road, shapers,
                     [&](int lane, const TraceRow<double>& row) { metrics[lane].Add(row); });
    for (int l = 0; l < B; ++l) benchmark::DoNotOptimize(metrics[l].Finish());
  }
  SetSimulationCounters(state, lanes[0], B);
}

// The batched kernel alone, as BM_SimulateKernelOnly.
template <int B>
void BM_BatchKernelOnly(benchmark::State& state) {
  const std::vector<SimulationConfig> lanes = SweepLanes(B);
  const Road road = MakeRoad(lanes[0].road);
  const std::vector<ImpulseSequence> shapers(B, DesignShaper(lanes[0].shaper));
  for (auto _ : state) {
    double sum = 0;
    SimulateBatch<B>(lanes, road, shapers,
                     [&](int, const TraceRow<double>& row) { sum += row.body_acc_mps2; });
    benchmark::DoNotOptimize(sum);
  }
  SetSimulationCounters(state, lanes[0], B);
}
BENCHMARK_TEMPLATE(BM_BatchKernelOnly, kBatchLanes4)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_BatchKernelOnly, kBatchLanes8)->Unit(benchmark::kMicrosecond);

// The same simulation storing every row, no metrics.
void BM_SimulateStoredTrace(benchmark::State& state) {
  const SimulationConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(SimulateTrace(config));
  SetSimulationCounters(state, config, 1);
}
BENCHMARK(BM_SimulateStoredTrace)->Unit(benchmark::kMicrosecond);

// The same simulation with CVODE (BDF), streaming metrics; argument: -log10 rtol.
void BM_SimulateCvode(benchmark::State& state) {
  SimulationConfig config;
  config.simulation.integrator = Integrator::kCvode;
  config.simulation.rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  const Road road = MakeRoad(config.road);
  const ImpulseSequence shaper = DesignShaper(config.shaper);
  for (auto _ : state)
    benchmark::DoNotOptimize(SimulateMetrics(config, PsdOptions{}, road, shaper));
  SetSimulationCounters(state, config, 1);
}
BENCHMARK(BM_SimulateCvode)
    ->ArgName("rtol_exp")
    ->Arg(6)
    ->Arg(8)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond);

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
  SetSimulationCounters(state, config, 1);
}
BENCHMARK(BM_SimulateJet5)->Unit(benchmark::kMicrosecond);

// The tune_afcis study (studies/tune_afcis.toml): AFCIS-4 on a 6 cm bump with the
// unilateral tyre, rms_body_acc normalised by the passive car, max_susp_defl <= 6 cm;
// LN_COBYLA over kp, kd (log) M' and the shaper frequency. One iteration is a
// search of kEvaluations evaluations (counter sims).
void BM_NloptEvaluation(benchmark::State& state) {
  constexpr long kEvaluations = 40;
  SimulationConfig config;
  config.vehicle.tyre_contact = TyreContact::kUnilateral;
  config.shaper.primary.type = ShaperType::kZvdd;
  config.road.bump.height = 0.06;
  ObjectiveSpec spec;
  spec.terms.push_back({*FindMetric("rms_body_acc"), 1.0});
  spec.constraints.push_back({*FindMetric("max_susp_defl"), 0.06});
  const CompositeObjective objective(spec, {{"bump", config}}, PsdOptions{});
  SearchProblem problem;
  problem.constraint_count = 1;
  problem.evaluate = [&](std::span<const double> x) {
    SimulationConfig c = config;
    c.controller.kp = x[0];
    c.controller.kd = x[1];
    c.controller.mass_estimate = x[2];
    c.shaper.primary.frequency = x[3];
    const Evaluation e = objective.Evaluate({c});
    return ProblemValue{e.objective, e.constraints, e.diverged_scenarios > 0, {}};
  };
  const std::vector<SearchVariable> variables{{"controller.kp", 2000, 100000, 20000, true},
                                              {"controller.kd", 100, 10000, 1000, true},
                                              {"controller.mass_estimate", 150, 450, 290, false},
                                              {"shaper.frequency", 0.5, 3.0, 1.32, false}};
  SearchSettings settings;
  settings.algorithm = "LN_COBYLA";
  settings.max_evals = kEvaluations;
  settings.ftol_rel = 0;
  settings.xtol_rel = 0;
  long evaluations = 0;
  for (auto _ : state) {
    const SearchResult result = Search(problem, variables, settings);
    evaluations += static_cast<long>(result.history.size());
    benchmark::DoNotOptimize(result.best.value.objective);
  }
  state.counters["sims"] =
      static_cast<double>(evaluations) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_NloptEvaluation)->Unit(benchmark::kMillisecond);

// A 1000-point sweep of the default study over a 40 x 25 grid of kp and M',
// streaming metrics per point, ParallelFor over `jobs` threads as
// `afcis run --jobs` does, in chunks of 32 points (the sweep default).
// Lanes > 1: each chunk through SimulateMetricsBatched, as sweeps run it.
template <int Lanes>
void RunSweep(int jobs, const std::vector<SimulationConfig>& points, const Road& road,
              const ImpulseSequence& shaper, std::vector<Metrics>& out) {
  constexpr long kChunk = 32;
  const long chunks = (static_cast<long>(points.size()) + kChunk - 1) / kChunk;
  ParallelFor(chunks, jobs, [&](long c) {
    const std::size_t begin = static_cast<std::size_t>(c) * kChunk;
    const std::size_t count = std::min<std::size_t>(kChunk, points.size() - begin);
    if constexpr (Lanes == 1) {
      for (std::size_t i = begin; i < begin + count; ++i)
        out[i] = SimulateMetrics(points[i], PsdOptions{}, road, shaper).metrics;
    } else {
      const std::vector<ImpulseSequence> shapers(count, shaper);
      const std::vector<MetricRun> runs =
          SimulateMetricsBatched(std::span(points).subspan(begin, count), PsdOptions{}, road, shapers);
      for (std::size_t l = 0; l < count; ++l) out[begin + l] = runs[l].metrics;
    }
  });
}

template <int Lanes>
void BM_Sweep1000(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  std::vector<SimulationConfig> points;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 25; ++j) {
      SimulationConfig c;
      c.controller.kp = 5000.0 + 1000.0 * i;
      c.controller.mass_estimate = 150.0 + 12.5 * j;
      points.push_back(c);
    }
  }
  const Road road = MakeRoad(points[0].road);
  const ImpulseSequence shaper = DesignShaper(points[0].shaper);
  std::vector<Metrics> out(points.size());
  for (auto _ : state) {
    RunSweep<Lanes>(jobs, points, road, shaper, out);
    benchmark::DoNotOptimize(out.data());
  }
  SetSimulationCounters(state, points[0], static_cast<double>(points.size()));
}

// The variants of studies/frequency_paper.toml on the default car: passive, AFC,
// AFCIS-2/3/4.
std::vector<SimulationConfig> FrequencyVariants() {
  std::vector<SimulationConfig> v(5);
  v[0].controller.type = ControllerType::kPassive;
  v[2].shaper.primary.type = ShaperType::kZv;
  v[3].shaper.primary.type = ShaperType::kZvd;
  v[4].shaper.primary.type = ShaperType::kZvdd;
  return v;
}

void BM_FrequencyLinear(benchmark::State& state) {
  const std::vector<SimulationConfig> variants = FrequencyVariants();
  const std::vector<double> f = LogSpacedFrequencies(0.1, 30.0, 200);
  for (auto _ : state) {
    for (const SimulationConfig& c : variants) {
      const LinearisedLoop loop = LineariseLoop(c);
      benchmark::DoNotOptimize(ClosedLoopModes(loop).data());
      benchmark::DoNotOptimize(
          LinearFrequencyResponse(loop, DesignShaper(c.shaper), c.controller.reference, f).data());
    }
  }
  state.counters["frequencies"] = static_cast<double>(f.size() * variants.size());
}

void BM_FrequencySine(benchmark::State& state) {
  const std::vector<SimulationConfig> variants = FrequencyVariants();
  const std::vector<double> f = LogSpacedFrequencies(0.1, 30.0, 50);
  SineSettings settings;  // 5 mm, 10 s settle, >= 2 s record
  settings.jobs = static_cast<int>(state.range(0));
  double simulated_s = 0.0;
  for (double hz : f) {
    const SineRecord r = PlanSineRecord(hz, 1000.0, settings);
    simulated_s += static_cast<double>(r.settle_samples + r.record_samples) / 1000.0 * variants.size();
  }
  for (auto _ : state) benchmark::DoNotOptimize(SineFrequencyResponse(variants, f, settings).data());
  state.counters["simulated_s"] = simulated_s;
}

// Registered here for readable names (BM_Batch8/StreamingMetrics, ...).
void RegisterNamedBenchmarks() {
  benchmark::RegisterBenchmark("BM_Batch4/StreamingMetrics", BM_Batch<kBatchLanes4>, false)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_Batch8/StreamingMetrics", BM_Batch<kBatchLanes8>, false)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_Batch4/ReusedMetrics", BM_Batch<kBatchLanes4>, true)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_Batch8/ReusedMetrics", BM_Batch<kBatchLanes8>, true)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_FrequencyLinear/200x5", BM_FrequencyLinear)
      ->Unit(benchmark::kMillisecond);
  for (int jobs : {1, 2})
    benchmark::RegisterBenchmark("BM_FrequencySine/50x5", BM_FrequencySine)
        ->ArgName("jobs")
        ->Arg(jobs)
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime()  // CPU of every thread: the work, whatever the machine's load
        ->UseRealTime();
  for (int jobs : {1, 2}) {
    benchmark::RegisterBenchmark("BM_Sweep1000/Scalar", BM_Sweep1000<1>)
        ->ArgName("jobs")
        ->Arg(jobs)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark("BM_Sweep1000/Batch8", BM_Sweep1000<kBatchLanes8>)
        ->ArgName("jobs")
        ->Arg(jobs)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

// The default bump, counting the right-hand sides CVODE evaluates (its callback
// reads the road once per evaluation).
class CountingBump {
 public:
  explicit CountingBump(const BumpParams& p) : road_(p) {}
  double Height(double t) const {
    ++count_;
    return road_.Height(t);
  }
  double Slope(double t) const { return road_.Slope(t); }
  long count() const { return count_; }

 private:
  BumpRoad road_;
  mutable long count_ = 0;
};

long CvodeRhsPerSimulation(double rtol) {
  SimulationConfig c;
  const QuarterCar<double> plant(c.vehicle, c.actuator, Actuation::kActive);
  AfcController<double> controller(c.controller, c.actuator.current_limit);
  const BumpRoad road(c.road.bump);
  const CountingBump counting(c.road.bump);
  CvodeStepper<CountingBump> stepper(plant, counting, rtol);
  RunSampledLoop(plant, controller, road, DesignShaper(c.shaper), c.controller.reference,
                 c.controller.rate, c.SampleCount(), stepper, [](const TraceRow<double>&) {});
  return counting.count();
}

// Integration error of the default study: the largest |zs - zs_ref| and
// |zu - zu_ref| over the trace, against RK4 with 256 substeps (h = 3.9 us; its
// own error is below 1e-15 m). Both integrators solve the same sampled-data
// problem, so they converge to the same reference.
void WriteAccuracy(const std::filesystem::path& path) {
  SimulationConfig config;
  config.simulation.substeps = 256;
  const Trace<double> reference = SimulateTrace(config).trace;
  auto error = [&](const SimulationConfig& c) {
    const Trace<double> t = SimulateTrace(c).trace;
    double worst = 0;
    for (std::size_t k = 0; k < t.size() && k < reference.size(); ++k) {
      worst = std::max(worst, std::abs(t[k].body_disp_m - reference[k].body_disp_m));
      worst = std::max(worst, std::abs(t[k].wheel_disp_m - reference[k].wheel_disp_m));
    }
    return worst;
  };
  std::ofstream out(path);
  out.precision(3);
  out << "{\n  \"reference\": \"rk4, 256 substeps\",\n  \"max_displacement_error_m\": {";
  const char* sep = "\n";
  for (int substeps : {1, 2, 4, 8}) {
    SimulationConfig c;
    c.simulation.substeps = substeps;
    out << sep << "    \"rk4_substeps_" << substeps << "\": " << error(c);
    sep = ",\n";
  }
  for (int exponent : {6, 8, 10}) {
    SimulationConfig c;
    c.simulation.integrator = Integrator::kCvode;
    c.simulation.rtol = std::pow(10.0, -exponent);
    out << sep << "    \"cvode_rtol_1e-" << exponent << "\": " << error(c);
  }
  out << "\n  },\n  \"rhs_per_simulation\": {\n    \"rk4_substeps_2\": "
      << RhsPerSimulation(SimulationConfig{});
  for (int exponent : {6, 8, 10})
    out << ",\n    \"cvode_rtol_1e-" << exponent
        << "\": " << CvodeRhsPerSimulation(std::pow(10.0, -exponent));
  out << "\n  }\n}\n";
}

// Parameters (the ones the peer needs, docs/model.md names), metrics and trace of
// the default study.
void WritePeerFiles(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const SimulationConfig c;
  const Road road = MakeRoad(c.road);
  const ImpulseSequence shaper = DesignShaper(c.shaper);
  const TraceResult trace = SimulateTrace(c);
  const MetricRun run = SimulateMetrics(c, PsdOptions{}, road, shaper);
  std::ofstream out(dir / "workbench_metrics.json");
  out.precision(17);
  const auto& v = c.vehicle;
  const auto& a = c.actuator;
  const auto& k = c.controller;
  out << "{\n  \"parameters\": {\n"
      << "    \"ms\": " << v.sprung_mass << ", \"mu\": " << v.unsprung_mass
      << ", \"ks\": " << v.spring_stiffness << ", \"bs\": " << v.damping
      << ", \"kt\": " << v.tyre_stiffness << ",\n"
      << "    \"deflection_limit\": " << v.deflection_limit
      << ", \"unilateral\": " << (v.tyre_contact == TyreContact::kUnilateral ? "true" : "false")
      << ",\n"
      << "    \"alpha\": " << a.alpha << ", \"beta\": " << a.beta << ", \"gamma\": " << a.gamma
      << ", \"Ps\": " << a.supply_pressure << ", \"A\": " << a.area << ", \"kv\": " << a.valve_gain
      << ", \"tau\": " << a.valve_time_constant << ", \"current_limit\": " << a.current_limit
      << ",\n"
      << "    \"controller\": \""
      << (k.type == ControllerType::kPdAfc ? "pd_afc"
          : k.type == ControllerType::kPd  ? "pd"
                                           : "passive")
      << "\", \"rate\": " << k.rate << ", \"kp\": " << k.kp << ", \"kd\": " << k.kd
      << ", \"mass_estimate\": " << k.mass_estimate << ", \"force_gain\": " << k.force_gain
      << ", \"reference\": \"" << (k.reference == ReferenceType::kRoad ? "road" : "zero")
      << "\",\n    \"shaper\": \"" << ShaperTypeName(c.shaper.primary.type)
      << "\", \"shaper_frequency\": " << c.shaper.primary.frequency
      << ", \"shaper_damping\": " << c.shaper.primary.damping << ",\n"
      << "    \"road\": \"" << RoadTypeName(c.road.type)
      << "\", \"bump_height\": " << c.road.bump.height << ", \"bump_start\": " << c.road.bump.start
      << ", \"bump_length\": " << c.road.bump.length << ",\n"
      << "    \"duration\": " << c.simulation.duration
      << ", \"substeps\": " << c.simulation.substeps << ", \"psd_column\": \""
      << TraceColumnName(PsdOptions{}.column) << "\", \"psd_band_low\": " << PsdOptions{}.band_low
      << ", \"psd_band_high\": " << PsdOptions{}.band_high
      << ", \"psd_max_segment\": " << PsdOptions{}.max_segment
      << "\n  },\n  \"diverged\": " << (run.outcome.diverged ? "true" : "false")
      << ",\n  \"metrics\": {";
  for (std::size_t m = 0; m < kMetricTable.size(); ++m)
    out << (m ? ",\n" : "\n") << "    \"" << kMetricTable[m].name
        << "\": " << run.metrics.*kMetricTable[m].member;
  out << "\n  }\n}\n";
  std::ofstream csv(dir / "workbench_trace.csv");
  WriteTraceCsv(trace.trace, csv);
  WriteAccuracy(dir / "accuracy.json");
}

}  // namespace
}  // namespace afcis

int main(int argc, char** argv) {
  constexpr std::string_view kPeerFlag = "--afcis_peer_out=";
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with(kPeerFlag)) {
      afcis::WritePeerFiles(std::string(arg.substr(kPeerFlag.size())));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
#ifdef AFCIS_BENCH_BUILD
  benchmark::AddCustomContext("afcis_build", AFCIS_BENCH_BUILD);
#endif
  afcis::RegisterNamedBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
