// The batched kernel against the scalar one: every lane's rows and outcome are
// bit-for-bit those of Simulate on that lane's configuration, whatever the
// other lanes do (different gains, vehicles, shapers, a lane that diverges).
#include "sim/batch_simulator.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "objectives/simulate_metrics.h"
#include "sim/simulator.h"

namespace afcis {
namespace {

struct LaneRun {
  Trace<double> trace;
  SimulationOutcome outcome;
};

LaneRun ScalarRun(const SimulationConfig& config, const Road& road) {
  LaneRun run;
  run.outcome = Simulate(config, road, DesignShaper(config.shaper),
                         [&](const TraceRow<double>& row) { run.trace.push_back(row); });
  return run;
}

template <int B>
std::vector<LaneRun> BatchRun(const std::vector<SimulationConfig>& lanes, const Road& road) {
  std::vector<ImpulseSequence> shapers;
  for (const SimulationConfig& c : lanes) shapers.push_back(DesignShaper(c.shaper));
  std::vector<LaneRun> runs(lanes.size());
  const auto outcomes = SimulateBatch<B>(
      lanes, road, shapers,
      [&](int lane, const TraceRow<double>& row) { runs[lane].trace.push_back(row); });
  for (std::size_t l = 0; l < lanes.size(); ++l) runs[l].outcome = outcomes[l];
  for (std::size_t l = lanes.size(); l < B; ++l) EXPECT_EQ(outcomes[l].rows, 0);
  return runs;
}

// Bitwise: 0.0 and -0.0 differ, and NaN would equal itself.
void ExpectSameBits(const LaneRun& scalar, const LaneRun& batch, const std::string& lane) {
  EXPECT_EQ(batch.outcome.diverged, scalar.outcome.diverged) << lane;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(batch.outcome.divergence_time),
            std::bit_cast<std::uint64_t>(scalar.outcome.divergence_time))
      << lane;
  EXPECT_EQ(batch.outcome.fault, scalar.outcome.fault) << lane;
  EXPECT_EQ(batch.outcome.rows, scalar.outcome.rows) << lane;
  ASSERT_EQ(batch.trace.size(), scalar.trace.size()) << lane;
  for (std::size_t k = 0; k < scalar.trace.size(); ++k) {
    const auto a = Columns(scalar.trace[k]);
    const auto b = Columns(batch.trace[k]);
    for (int c = 0; c < kTraceColumns; ++c) {
      if (std::bit_cast<std::uint64_t>(a[c]) != std::bit_cast<std::uint64_t>(b[c])) {
        ADD_FAILURE() << lane << ", row " << k << ", " << kTraceSchema<double>[c].name << ": scalar "
                      << a[c] << ", batch " << b[c];
        return;
      }
    }
  }
}

template <int B>
void ExpectLanesMatchScalar(const std::vector<SimulationConfig>& lanes) {
  const Road road = MakeRoad(lanes[0].road);
  const std::vector<LaneRun> batch = BatchRun<B>(lanes, road);
  for (std::size_t l = 0; l < lanes.size(); ++l)
    ExpectSameBits(ScalarRun(lanes[l], road), batch[l], "lane " + std::to_string(l));
}

// Eight lanes that differ in every number a lane may vary, and in shaper,
// reference, controller type and tyre contact.
std::vector<SimulationConfig> MixedLanes(const SimulationConfig& base) {
  std::vector<SimulationConfig> lanes(8, base);
  lanes[1].controller.kp = 35000;
  lanes[1].controller.kd = 2500;
  lanes[2].controller.mass_estimate = 200;
  lanes[2].shaper.primary.type = ShaperType::kZvdd;
  lanes[3].controller.type = ControllerType::kPd;
  lanes[3].shaper.primary.type = ShaperType::kZv;
  lanes[3].shaper.primary.frequency = 1.8;
  lanes[4].controller.force_gain = 1e-4;
  lanes[4].actuator.current_limit = 0.01;  // saturates
  lanes[5].vehicle.sprung_mass = 350;
  lanes[5].vehicle.unsprung_mass = 45;
  lanes[5].vehicle.spring_stiffness = 22000;
  lanes[5].vehicle.damping = 1500;
  lanes[5].vehicle.tyre_stiffness = 150000;
  lanes[6].actuator.alpha = 4.515e13;
  lanes[6].actuator.beta = 2.0;
  lanes[6].actuator.gamma = 1.2e9;
  lanes[6].actuator.valve_gain = 0.02;
  lanes[6].actuator.valve_time_constant = 0.003;
  lanes[6].actuator.supply_pressure = 8e6;
  lanes[6].actuator.area = 4e-4;
  lanes[6].controller.reference = ReferenceType::kZero;
  lanes[7].vehicle.tyre_contact = TyreContact::kUnilateral;
  lanes[7].shaper.primary.type = ShaperType::kZvdd;
  return lanes;
}

TEST(BatchSimulator, EightMixedLanesEqualTheScalarKernelBitForBit) {
  ExpectLanesMatchScalar<kBatchLanes8>(MixedLanes(SimulationConfig{}));
}

TEST(BatchSimulator, FourLanesEqualTheScalarKernelBitForBit) {
  std::vector<SimulationConfig> lanes = MixedLanes(SimulationConfig{});
  lanes.resize(4);
  ExpectLanesMatchScalar<kBatchLanes4>(lanes);
}

TEST(BatchSimulator, PartlyFilledBatchEqualsTheScalarKernel) {
  std::vector<SimulationConfig> lanes = MixedLanes(SimulationConfig{});
  lanes.resize(3);
  ExpectLanesMatchScalar<kBatchLanes8>(lanes);
}

TEST(BatchSimulator, LiftOffOnAHighBumpEqualsTheScalarKernel) {
  // A 12 cm bump lifts the unilateral tyre off, so the clip is exercised.
  SimulationConfig base;
  base.road.bump.height = 0.12;
  std::vector<SimulationConfig> lanes(4, base);
  for (SimulationConfig& c : lanes) c.vehicle.tyre_contact = TyreContact::kUnilateral;
  lanes[1].controller.kp = 40000;
  lanes[2].vehicle.tyre_contact = TyreContact::kBilateral;
  lanes[3].controller.type = ControllerType::kPd;
  const Road road = MakeRoad(base.road);
  const LaneRun scalar = ScalarRun(lanes[0], road);
  const VehicleParams& v = base.vehicle;
  bool lifted = false;
  for (const auto& row : scalar.trace)
    lifted = lifted || v.tyre_stiffness * -row.tyre_defl_m <= -v.StaticLoad();
  EXPECT_TRUE(lifted);
  ExpectLanesMatchScalar<kBatchLanes4>(lanes);
}

// Lanes with each online mass estimator and its settings (two RLS lanes held at
// their clamps), beside fixed and pd lanes, on a car 70 kg heavier than the
// design: the M' trace and every other column bit for bit the scalar kernel's.
TEST(BatchSimulator, MassEstimatorLanesEqualTheScalarKernelBitForBit) {
  SimulationConfig base;
  MatchControllerModel(base);
  base.vehicle.sprung_mass = 360;
  std::vector<SimulationConfig> lanes(8, base);
  lanes[1].controller.estimator.type = MassEstimatorType::kRls;
  lanes[2].controller.estimator.type = MassEstimatorType::kRls;
  lanes[2].controller.estimator.forgetting = 0.98;
  lanes[2].controller.estimator.p0 = 20.0;
  lanes[2].controller.mass_estimate = 1500.0;  // held at its lower clamp, 375 kg
  lanes[2].shaper.primary.type = ShaperType::kZvdd;
  lanes[3].controller.estimator.type = MassEstimatorType::kNn;
  lanes[4].controller.estimator.type = MassEstimatorType::kNn;
  lanes[4].controller.estimator.hidden = kMaxHidden;
  lanes[4].controller.estimator.rate = 2.0;
  lanes[5].controller.type = ControllerType::kPd;
  lanes[6].controller.estimator.type = MassEstimatorType::kRls;
  lanes[6].vehicle.tyre_contact = TyreContact::kUnilateral;
  lanes[6].controller.mass_estimate = 80.0;  // held at its upper clamp, 320 kg
  lanes[7].controller.estimator.type = MassEstimatorType::kNn;
  lanes[7].controller.mass_estimate = 200.0;
  lanes[7].controller.estimator.hidden = 1;
  ExpectLanesMatchScalar<kBatchLanes8>(lanes);
  // The estimates move (the test is not about constants).
  const Road road = MakeRoad(base.road);
  for (int l : {1, 3, 7})
    EXPECT_NE(ScalarRun(lanes[l], road).trace.back().mass_estimate_kg,
              lanes[l].controller.mass_estimate)
        << "lane " << l;
  EXPECT_EQ(ScalarRun(lanes[2], road).trace.back().mass_estimate_kg, 375.0);
  EXPECT_EQ(ScalarRun(lanes[6], road).trace.back().mass_estimate_kg, 320.0);
  std::vector<SimulationConfig> four(lanes.begin(), lanes.begin() + 4);
  ExpectLanesMatchScalar<kBatchLanes4>(four);
}

TEST(BatchSimulator, PassiveLanesEqualTheScalarKernel) {
  SimulationConfig base;
  base.controller.type = ControllerType::kPassive;
  std::vector<SimulationConfig> lanes(4, base);
  lanes[1].vehicle.damping = 2500;
  lanes[2].vehicle.sprung_mass = 400;
  lanes[3].vehicle.tyre_contact = TyreContact::kUnilateral;
  ExpectLanesMatchScalar<kBatchLanes4>(lanes);
}

TEST(BatchSimulator, IsoRoadAndThreeSubstepsEqualTheScalarKernel) {
  SimulationConfig base;
  base.road.type = RoadType::kIso8608;
  base.simulation.duration = 2.0;
  base.simulation.substeps = 3;
  base.controller.rate = 800;
  ExpectLanesMatchScalar<kBatchLanes8>(MixedLanes(base));
}

TEST(BatchSimulator, DivergingLaneStopsLikeTheScalarKernelAndLeavesTheOthers) {
  std::vector<SimulationConfig> lanes = MixedLanes(SimulationConfig{});
  lanes.resize(5);
  // An inner force loop far too stiff for the valve: the pressure runs away.
  lanes[1].controller.kp = 5e7;
  lanes[1].controller.force_gain = 1.0;
  lanes[1].actuator.current_limit = 1e3;
  // Non-finite: a valve time constant of 1e-300 s makes the spool rate overflow.
  lanes[3].actuator.valve_time_constant = 1e-300;
  const Road road = MakeRoad(lanes[0].road);
  const std::vector<LaneRun> batch = BatchRun<kBatchLanes8>(lanes, road);
  ASSERT_TRUE(batch[1].outcome.diverged);
  EXPECT_EQ(batch[1].outcome.fault, SimulationFault::kPressureBound);
  ASSERT_TRUE(batch[3].outcome.diverged);
  EXPECT_EQ(batch[3].outcome.fault, SimulationFault::kNonFiniteState);
  for (std::size_t l = 0; l < lanes.size(); ++l)
    ExpectSameBits(ScalarRun(lanes[l], road), batch[l], "lane " + std::to_string(l));
}

TEST(BatchSimulator, SaysWhyConfigurationsCannotShareABatch) {
  const SimulationConfig base;
  EXPECT_FALSE(BatchIncompatibility(base, base).has_value());
  SimulationConfig other = base;
  other.controller.kp = 1;
  other.shaper.primary.type = ShaperType::kZvd;
  other.vehicle.tyre_contact = TyreContact::kUnilateral;
  EXPECT_FALSE(BatchIncompatibility(base, other).has_value());

  auto why = [&](auto change) {
    SimulationConfig c = base;
    change(c);
    return BatchIncompatibility(base, c).value_or("");
  };
  EXPECT_NE(
      why([](SimulationConfig& c) { c.simulation.integrator = Integrator::kCvode; }).find("cvode"),
      std::string::npos);
  EXPECT_NE(
      why([](SimulationConfig& c) { c.controller.sensor.acc_noise_std = 0.1; }).find("sensor"),
      std::string::npos);
  EXPECT_NE(why([](SimulationConfig& c) { c.controller.rate = 500; }).find("rate"),
            std::string::npos);
  EXPECT_NE(why([](SimulationConfig& c) { c.simulation.duration = 4; }).find("samples"),
            std::string::npos);
  EXPECT_NE(why([](SimulationConfig& c) { c.simulation.substeps = 4; }).find("substeps"),
            std::string::npos);
  EXPECT_NE(why([](SimulationConfig& c) {
              c.controller.type = ControllerType::kPassive;
            }).find("passive"),
            std::string::npos);

  std::vector<SimulationConfig> lanes{base, base};
  lanes[1].controller.rate = 500;
  const std::vector<ImpulseSequence> shapers(2, DesignShaper(base.shaper));
  const Road road = MakeRoad(base.road);
  EXPECT_THROW(
      SimulateBatch<kBatchLanes4>(lanes, road, shapers, [](int, const TraceRow<double>&) {}),
      std::invalid_argument);
  const std::vector<SimulationConfig> too_many(5, base);
  const std::vector<ImpulseSequence> five(5, DesignShaper(base.shaper));
  EXPECT_THROW(
      SimulateBatch<kBatchLanes4>(too_many, road, five, [](int, const TraceRow<double>&) {}),
      std::invalid_argument);
}

// What sweeps call: groups of batchable neighbours, the rest alone, every
// configuration's metrics and outcome those of SimulateMetrics.
TEST(BatchSimulator, BatchedMetricsOfMixedNeighboursEqualSimulateMetricsBitForBit) {
  SimulationConfig base;
  base.simulation.duration = 2.0;
  std::vector<SimulationConfig> configs = MixedLanes(base);  // one batch of 8
  for (const SimulationConfig& c : MixedLanes(base)) configs.push_back(c);
  configs[9].simulation.integrator = Integrator::kCvode;  // alone, splits the second group
  configs[12].controller.type = ControllerType::kPassive;  // cannot share with an active lane
  configs.push_back(base);                                 // a trailing partial group
  const Road road = MakeRoad(base.road);
  std::vector<ImpulseSequence> shapers;
  for (const SimulationConfig& c : configs) shapers.push_back(DesignShaper(c.shaper));
  const std::vector<MetricRun> batched = SimulateMetricsBatched(configs, PsdOptions{}, road, shapers);
  ASSERT_EQ(batched.size(), configs.size());
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const MetricRun one = SimulateMetrics(configs[i], PsdOptions{}, road, shapers[i]);
    EXPECT_EQ(batched[i].outcome.rows, one.outcome.rows) << i;
    EXPECT_EQ(batched[i].outcome.diverged, one.outcome.diverged) << i;
    for (const MetricInfo& m : kMetricTable)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(batched[i].metrics.*m.member),
                std::bit_cast<std::uint64_t>(one.metrics.*m.member))
          << "configuration " << i << ", " << m.name;
  }
}

}  // namespace
}  // namespace afcis
