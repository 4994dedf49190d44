// Derivatives through the templated RK4 kernel: forward-mode autodiff with
// ceres::Jet of a metric against a central difference of the double kernel.
// (Own file: instantiating the whole kernel on Jet is the slowest thing the
// sanitizer build compiles, so CMake builds this file uninstrumented there.)
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>

#include "objectives/trace_metrics.h"
#include "sim/simulator.h"

namespace afcis {
namespace {

TEST(JetDerivative, OfRmsBodyAccelerationMatchesCentralDifference) {
  using Jet = ceres::Jet<double, 1>;
  SimulationConfig config;
  config.simulation.duration = 2.0;
  const Road road = MakeRoad(config.road);
  const ImpulseSequence shaper = DesignShaper(config.shaper);
  // d rms_body_acc / d ln(alpha) by forward-mode autodiff.
  ActuatorParams<Jet> actuator = config.actuator.Cast<Jet>();
  actuator.alpha = Jet(config.actuator.alpha, 0) * 1.0;
  actuator.alpha.v[0] = config.actuator.alpha;
  Jet sum(0.0);
  long n = 0;
  const auto outcome = SimulateRk4<Jet>(config, actuator, road, shaper, [&](const TraceRow<Jet>& r) {
    sum += r.body_acc_mps2 * r.body_acc_mps2;
    ++n;
  });
  ASSERT_FALSE(outcome.diverged);
  const Jet rms = sqrt(sum / double(n));

  auto rms_at = [&](double scale) {
    SimulationConfig c = config;
    c.actuator.alpha *= scale;
    return ComputeMetrics(SimulateTrace(c).trace, MetricContext{}).rms_body_acc;
  };
  const double h = 1e-5;
  const double fd = (rms_at(std::exp(h)) - rms_at(std::exp(-h))) / (2 * h);
  EXPECT_NEAR(rms.a, rms_at(1.0), 1e-12);
  EXPECT_NEAR(rms.v[0], fd, 1e-5 * std::abs(fd) + 1e-9);
  EXPECT_GT(std::abs(fd), 1e-6);  // alpha matters to the metric
}

// The same through the online mass estimators on a car 50 kg heavier than the
// design: M' at 0.65 s (mid-bump) and the RMS body acceleration by autodiff,
// their values those of the double kernel.
TEST(JetDerivative, ThroughTheMassEstimatorsMatchesCentralDifference) {
  using Jet = ceres::Jet<double, 1>;
  for (MassEstimatorType type : {MassEstimatorType::kRls, MassEstimatorType::kNn}) {
    SimulationConfig config;
    config.simulation.duration = 2.0;
    config.controller.estimator.type = type;
    MatchControllerModel(config);
    config.vehicle.sprung_mass = 340.0;
    const Road road = MakeRoad(config.road);
    const ImpulseSequence shaper = DesignShaper(config.shaper);
    ActuatorParams<Jet> actuator = config.actuator.Cast<Jet>();
    actuator.alpha.v[0] = config.actuator.alpha;  // d / d ln(alpha)
    const long probe = 650;
    Jet sum(0.0), mass(0.0);
    long n = 0;
    SimulateRk4<Jet>(config, actuator, road, shaper, [&](const TraceRow<Jet>& r) {
      sum += r.body_acc_mps2 * r.body_acc_mps2;
      if (n++ == probe) mass = r.mass_estimate_kg;
    });
    const Jet rms = sqrt(sum / double(n));

    struct Values {
      double rms, mass;
    };
    auto at = [&](double scale) {
      SimulationConfig c = config;
      c.actuator.alpha *= scale;
      const Trace<double> trace = SimulateTrace(c).trace;
      return Values{ComputeMetrics(trace, MetricContext{}).rms_body_acc, trace[probe].mass_estimate_kg};
    };
    const double h = 1e-5;
    const Values plus = at(std::exp(h)), minus = at(std::exp(-h)), centre = at(1.0);
    const double fd_rms = (plus.rms - minus.rms) / (2 * h);
    const double fd_mass = (plus.mass - minus.mass) / (2 * h);
    const char* name = type == MassEstimatorType::kRls ? "rls" : "nn";
    EXPECT_NEAR(rms.a, centre.rms, 1e-12) << name;
    EXPECT_NEAR(mass.a, centre.mass, 1e-9) << name;
    EXPECT_NEAR(rms.v[0], fd_rms, 1e-5 * std::abs(fd_rms) + 1e-9) << name;
    EXPECT_NEAR(mass.v[0], fd_mass, 1e-5 * std::abs(fd_mass) + 1e-9) << name;
    EXPECT_GT(std::abs(fd_mass), 1e-3) << name;  // alpha moves the estimate
  }
}

}  // namespace
}  // namespace afcis
