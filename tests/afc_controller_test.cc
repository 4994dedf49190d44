// The sampled controller law of docs/model.md section 2 on hand-computed
// numbers: the PD terms on e = r - zs and de = dr - vs, the AFC estimate
// Q' = fa - M' as, the inner force loop and its clamp; and the optional sensor
// models by their behaviour: the first-order low-pass follows a step as
// 1 - e^(-t/tau) at the samples, the noise has the configured standard deviation.
#include "control/afc_controller.h"

#include <gtest/gtest.h>

#include <cmath>

namespace afcis {
namespace {

ControllerParams Pd() {
  ControllerParams p;
  p.type = ControllerType::kPd;  // kp 20000 N/m, kd 1000 N s/m, kf 3e-5 A/N
  return p;
}

TEST(AfcController, PdLawOnPositionAndVelocityErrors) {
  AfcController<double> c(Pd(), 0.05);
  // e = 1 mm: F = 20 N, i = 3e-5 * 20 = 6e-4 A.
  EXPECT_NEAR(c.Command(1e-3, 0.0, {0, 0, 0, 0, 0, 0}), 6e-4, 1e-15);
  // de = dr - vs = 0.01 m/s: F = 10 N, i = 3e-4 A; the sign of dr counts.
  EXPECT_NEAR(c.Command(0.0, 0.01, {0, 0, 0, 0, 0, 0}), 3e-4, 1e-15);
  EXPECT_NEAR(c.Command(0.0, -0.01, {0, 0, 0, 0, 0, 0}), -3e-4, 1e-15);
  EXPECT_NEAR(c.Command(0.0, 0.01, {0, 0.01, 0, 0, 0, 0}), 0.0, 1e-15);  // de = 0
  // The inner loop subtracts the measured force: F_cmd - fa = 20 - 50 N.
  EXPECT_NEAR(c.Command(1e-3, 0.0, {0, 0, 0, 50.0, 0, 0}), 3e-5 * -30.0, 1e-15);
  // Clamped at the current limit: e = 1 m asks 0.6 A.
  EXPECT_EQ(c.Command(1.0, 0.0, {0, 0, 0, 0, 0, 0}), 0.05);
  EXPECT_EQ(c.Command(-1.0, 0.0, {0, 0, 0, 0, 0, 0}), -0.05);
}

TEST(AfcController, AfcAddsTheEstimatedDisturbance) {
  ControllerParams p = Pd();
  p.type = ControllerType::kPdAfc;
  p.mass_estimate = 290.0;
  AfcController<double> c(p, 0.05);
  // Q' = fa - M' as = 50 - 290 * 0.1 = 21 N; F_cmd - fa = 0 + 21 - 50 = -29 N.
  EXPECT_NEAR(c.Command(0.0, 0.0, {0, 0, 0.1, 50.0, 0, 0}), 3e-5 * -29.0, 1e-15);
  p.type = ControllerType::kPassive;
  EXPECT_EQ(AfcController<double>(p, 0.05).Command(1.0, 1.0, {0, 0, 1, 1, 0, 0}), 0.0);
}

// A first-order lag dy/dt = (u - y)/tau sampled at h with u held is
// y_k = 1 - e^(-k h / tau) after a unit step (exact for a held input). The
// filtered body displacement reaches the PD term: i_k = -kf kp y_k zs.
TEST(AfcController, SensorLowPassFollowsAStepAsAFirstOrderLag) {
  ControllerParams p = Pd();
  p.kd = 0.0;
  p.sensor.filter_time_constant = 0.01;  // s, 10 samples at 1000 Hz
  AfcController<double> c(p, 0.05);
  EXPECT_EQ(c.Command(0.0, 0.0, {0, 0, 0, 0, 0, 0}), 0.0);  // starts at the first measurement
  const double zs = 1e-3, gain = 3e-5 * 20000.0 * zs;  // A per unit of y
  for (int k = 1; k <= 30; ++k) {
    const double y = 1.0 - std::exp(-k * 1e-3 / 0.01);
    EXPECT_NEAR(c.Command(0.0, 0.0, {zs, 0, 0, 0, 0, 0}), -gain * y, 1e-12 * gain) << "sample " << k;
  }
}

// Gaussian noise of 0.5 m/s^2 on as reaches the AFC term as -kf M' noise: the
// commands' standard deviation over 20000 samples is 3e-5 * 290 * 0.5 A
// within 3 % (the standard error of a sample deviation is 1/sqrt(2n) = 0.5 %).
TEST(AfcController, AccelerationNoiseHasTheConfiguredDeviation) {
  ControllerParams p = Pd();
  p.type = ControllerType::kPdAfc;
  p.kp = p.kd = 0.0;
  p.sensor.acc_noise_std = 0.5;
  p.sensor.seed = 7;
  AfcController<double> c(p, 1.0);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double i = c.Command(0.0, 0.0, {0, 0, 0, 0, 0, 0});
    sum += i;
    sum2 += i * i;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 3e-5 * 290.0 * 0.5, 0.03 * 3e-5 * 290.0 * 0.5);
  EXPECT_NEAR(mean, 0.0, 4.0 * sd / std::sqrt(n));
}

}  // namespace
}  // namespace afcis
