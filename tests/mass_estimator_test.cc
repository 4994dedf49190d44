// The online mass estimators of docs/model.md section 2.1.
// - Physics: on a noise-free run the force balance makes ms as = y exact at every
//   sample, so RLS converges to the plant's sprung mass (two payloads, 0.1 %).
//   Noise on the force enters the target y only and leaves the estimate unbiased;
//   noise on the acceleration enters the regressor and attenuates it by the
//   errors-in-variables factor S / (S + n sigma^2), S the regressor's power.
// - The perceptron: its forward pass at the initial weights against the formula
//   written out, its gradient step against a central difference of its loss, the
//   second forward pass after the step.
// - The dead band, the clamp, and the order within a sample (update with sample
//   k, then M'_k in Q' at sample k).
#include "control/mass_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/afc_controller.h"
#include "sim/simulator.h"

namespace afcis {
namespace {

ControllerParams EstimatorParams(MassEstimatorType type) {
  ControllerParams p;
  p.mass_estimate = 290.0;
  p.estimator.type = type;
  p.model_spring_stiffness = 16812.0;
  p.model_damping = 1000.0;
  return p;
}

// The default study (5 cm bump at 0.5 s) with the plant's sprung mass `ms`, the
// controller designed for the nominal car (M' = 290 kg, its model of spring and
// damper the nominal ones), and `type` following the mass.
SimulationConfig PayloadConfig(double ms, MassEstimatorType type) {
  SimulationConfig c;
  c.controller.mass_estimate = 290.0;
  c.controller.estimator.type = type;
  MatchControllerModel(c);
  c.vehicle.sprung_mass = ms;
  return c;
}

TEST(MassEstimator, RlsConvergesToThePlantSprungMassAtTwoPayloads) {
  for (double ms : {340.0, 250.0}) {
    const TraceResult run = SimulateTrace(PayloadConfig(ms, MassEstimatorType::kRls));
    ASSERT_FALSE(run.outcome.diverged);
    EXPECT_EQ(run.trace.front().mass_estimate_kg, 290.0);  // theta_0 at rest
    const double last = run.trace.back().mass_estimate_kg;
    EXPECT_NEAR(last, ms, 1e-3 * ms) << "plant sprung mass " << ms << " kg";
  }
}

// With the wrong model of the spring (twice the real one) y = ms as no longer
// holds and the estimate leaves the true mass: the target uses the model, not
// the plant, and the test above depends on the model being right.
TEST(MassEstimator, RlsTargetUsesTheControllersModelOfTheSpring) {
  SimulationConfig c = PayloadConfig(340.0, MassEstimatorType::kRls);
  c.controller.model_spring_stiffness = 2.0 * c.vehicle.spring_stiffness;
  const TraceResult run = SimulateTrace(c);
  EXPECT_GT(std::abs(run.trace.back().mass_estimate_kg - 340.0), 0.01 * 340.0);
}

// The final RLS estimate over `seeds` noise seeds: its mean and sample standard deviation.
struct Scatter {
  double mean = 0, sd = 0;
};
Scatter FinalEstimates(SimulationConfig c, int seeds) {
  std::vector<double> finals;
  for (int s = 1; s <= seeds; ++s) {
    c.controller.sensor.seed = static_cast<std::uint64_t>(s);
    finals.push_back(SimulateTrace(c).trace.back().mass_estimate_kg);
  }
  Scatter out;
  for (double f : finals) out.mean += f / seeds;
  for (double f : finals) out.sd += (f - out.mean) * (f - out.mean) / (seeds - 1);
  out.sd = std::sqrt(out.sd);
  return out;
}

// Force noise of 20 N on a sine road (1.2 Hz, 1 cm: the body keeps moving): the
// final estimates of 12 seeds scatter by a few kg and their mean is within 3
// standard errors of the plant's 340 kg; the scatter itself is below 2 % of it.
TEST(MassEstimator, RlsStaysUnbiasedUnderForceNoise) {
  SimulationConfig c = PayloadConfig(340.0, MassEstimatorType::kRls);
  c.road.type = RoadType::kSine;
  c.controller.sensor.force_noise_std = 20.0;
  const int seeds = 12;
  const Scatter s = FinalEstimates(c, seeds);
  EXPECT_GT(s.sd, 0.0);
  EXPECT_LT(s.sd, 0.02 * 340.0);
  EXPECT_NEAR(s.mean, 340.0, 3.0 * s.sd / std::sqrt(seeds));
}

// Acceleration noise sigma on the regressor: with lambda = 1 and a large P_0,
// RLS is plain least squares, theta = sum(phi y) / sum(phi^2) -> ms S / (S + n
// sigma^2), S = sum(as^2) over the n informative samples. Predicted from the
// noise-free run's accelerations; the mean of 12 seeds within 3 standard errors.
TEST(MassEstimator, RlsUnderAccelerationNoiseIsAttenuatedByTheNoisePower) {
  SimulationConfig c = PayloadConfig(340.0, MassEstimatorType::kRls);
  c.road.type = RoadType::kSine;
  c.controller.estimator.forgetting = 1.0;
  c.controller.estimator.p0 = 1e6;
  const double sigma = 0.3;
  double power = 0;
  long informative = 0;
  for (const TraceRow<double>& row : SimulateTrace(c).trace) {
    if (std::abs(row.body_acc_mps2) < kEstimatorDeadBand) continue;
    power += row.body_acc_mps2 * row.body_acc_mps2;
    ++informative;
  }
  const double predicted = 340.0 * power / (power + informative * sigma * sigma);
  ASSERT_LT(predicted, 0.97 * 340.0);  // a bias the test can see
  c.controller.sensor.acc_noise_std = sigma;
  const int seeds = 12;
  const Scatter s = FinalEstimates(c, seeds);
  EXPECT_NEAR(s.mean, predicted, 3.0 * s.sd / std::sqrt(seeds) + 0.005 * predicted);
}

TEST(MassEstimator, RlsHoldsInTheDeadBandAndUpdatesAtItsEdge) {
  MassEstimator<double> rls(EstimatorParams(MassEstimatorType::kRls));
  // y = 400 phi: a mass of 400 kg; |phi| just below the dead band changes nothing.
  EXPECT_EQ(rls.Update(0.049, 400.0 * 0.049, 0.0, 0.0), 290.0);
  EXPECT_EQ(rls.Update(-0.049, -400.0 * 0.049, 0.0, 0.0), 290.0);
  EXPECT_EQ(rls.covariance(), 1.0);
  // |phi| = 0.05 updates: K = P phi / (lambda + phi^2 P), theta += K (y - phi theta).
  const double phi = 0.05, k = phi / (0.999 + phi * phi);
  EXPECT_DOUBLE_EQ(rls.Update(phi, 400.0 * phi, 0.0, 0.0), 290.0 + k * (400.0 - 290.0) * phi);
  EXPECT_DOUBLE_EQ(rls.covariance(), (1.0 - k * phi) / 0.999);
}

// The target is y = fa - ks_n d - bs_n dv: with d and dv chosen so that the
// spring and damper terms carry the whole force balance, theta moves to y / phi.
TEST(MassEstimator, RlsTargetIsTheModelledForceBalance) {
  ControllerParams p = EstimatorParams(MassEstimatorType::kRls);
  p.estimator.p0 = 1e12;  // one update lands on y / phi
  p.estimator.forgetting = 1.0;
  MassEstimator<double> rls(p);
  const double phi = 1.0, d = -0.01, dv = -0.1;  // y = 50 + 168.12 + 100 = 318.12 N
  EXPECT_NEAR(rls.Update(phi, 50.0, d, dv), 50.0 + 168.12 + 100.0, 1e-6);
}

TEST(MassEstimator, RlsIsClampedToAQuarterAndFourTimesTheStart) {
  ControllerParams p = EstimatorParams(MassEstimatorType::kRls);
  p.estimator.p0 = 1e12;
  MassEstimator<double> high(p), higher(p), low(p);
  EXPECT_EQ(high.Update(1.0, 2000.0, 0.0, 0.0), 4.0 * 290.0);  // 2000 kg: just past the clamp
  EXPECT_EQ(higher.Update(1.0, 1e6, 0.0, 0.0), 4.0 * 290.0);
  EXPECT_EQ(low.Update(1.0, -1e6, 0.0, 0.0), 290.0 / 4.0);
  EXPECT_EQ(low.Update(1.0, 10.0, 0.0, 0.0), 290.0 / 4.0);  // 10 kg: still below the clamp
}

// theta = theta_0 (1 + 0.9 tanh(v . tanh(W u + b) + c)) at the initial weights
// W_ij = 0.5 sin(1 + i + 3 j), v_i = 0.1 cos(1 + i), b = c = 0, written out for H = 2.
TEST(MassEstimator, PerceptronForwardPassAtTheInitialWeights) {
  const double phi = 1.5, fa = 300.0, d = 0.01, dv = -0.2;
  const double u[4] = {phi / 10, fa / 1000, d / 0.05, dv / 0.5};
  double o = 0;
  for (int i = 0; i < 2; ++i) {
    double a = 0;
    for (int j = 0; j < 4; ++j) a += 0.5 * std::sin(1.0 + i + 3 * j) * u[j];
    o += 0.1 * std::cos(1.0 + i) * std::tanh(a);
  }
  const double expected = 290.0 * (1.0 + 0.9 * std::tanh(o));
  PerceptronPass<double> pass;
  Forward(InitialPerceptron<double>(2), ScaledInputs(phi, fa, d, dv), 290.0, pass);
  EXPECT_NEAR(pass.theta, expected, 1e-12 * expected);
  // In the dead band the network answers for the sample's inputs without learning.
  ControllerParams p = EstimatorParams(MassEstimatorType::kNn);
  p.estimator.hidden = 2;
  MassEstimator<double> nn(p);
  const double at_rest = 0.01;
  PerceptronPass<double> rest;
  Forward(InitialPerceptron<double>(2), ScaledInputs(at_rest, fa, d, dv), 290.0, rest);
  EXPECT_EQ(nn.Update(at_rest, fa, d, dv), rest.theta);
  EXPECT_NE(rest.theta, 290.0);
  const Perceptron<double> initial = InitialPerceptron<double>(2);
  EXPECT_EQ(nn.perceptron().w, initial.w);
  EXPECT_EQ(nn.perceptron().v, initial.v);
  EXPECT_EQ(nn.perceptron().b, initial.b);
  EXPECT_EQ(nn.perceptron().c, initial.c);
}

// One informative sample moves every weight by -eta dLoss/dweight, the gradient
// at the weights before the step; compared with a central difference of the
// loss. The estimate returned is the network's output with the new weights.
TEST(MassEstimator, PerceptronStepIsTheGradientOfItsLoss) {
  ControllerParams p = EstimatorParams(MassEstimatorType::kNn);
  p.estimator.hidden = 5;
  p.estimator.rate = 0.3;
  MassEstimator<double> nn(p);
  // A few samples first, so that b, c and every W_ij are away from their start.
  for (int k = 0; k < 5; ++k) nn.Update(2.0 - 0.7 * k, 200.0 + 30 * k, 0.01 * k, -0.1 * k);
  const Perceptron<double> before = nn.perceptron();
  const double phi = 1.3, fa = 420.0, d = -0.02, dv = 0.3;
  const double y = fa - 16812.0 * d - 1000.0 * dv;
  const NnInputs<double> u = ScaledInputs(phi, fa, d, dv);
  const double returned = nn.Update(phi, fa, d, dv);
  const Perceptron<double>& after = nn.perceptron();

  auto check = [&](auto weight, const char* name) {
    Perceptron<double> plus = before, minus = before;
    const double h = 1e-6;
    weight(plus) += h;
    weight(minus) -= h;
    const double gradient = (PerceptronLoss(plus, u, phi, y, 290.0) -
                             PerceptronLoss(minus, u, phi, y, 290.0)) / (2 * h);
    Perceptron<double> b = before, a = after;
    const double step = weight(a) - weight(b);
    EXPECT_NEAR(step, -0.3 * gradient, 1e-7 * std::abs(gradient) + 1e-12) << name;
  };
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < kNnInputs; ++j)
      check([&](Perceptron<double>& n) -> double& { return n.w[j][i]; }, "W");
    check([&](Perceptron<double>& n) -> double& { return n.b[i]; }, "b");
    check([&](Perceptron<double>& n) -> double& { return n.v[i]; }, "v");
  }
  check([](Perceptron<double>& n) -> double& { return n.c; }, "c");
  EXPECT_NE(after.c, before.c);
  PerceptronPass<double> pass;
  Forward(after, u, 290.0, pass);
  EXPECT_EQ(returned, pass.theta);
}

// Sample k updates the estimate first, and Q' at sample k uses M'_k: with P_0
// huge one informative sample moves M' from 290 to y / as, and the command is
// i = kf (F_pd + fa - M'_k as - fa) = -kf M'_k as.
TEST(MassEstimator, CommandAtSampleKUsesTheEstimateAfterSampleK) {
  ControllerParams p = EstimatorParams(MassEstimatorType::kRls);
  p.kp = p.kd = 0.0;
  p.estimator.p0 = 1e12;
  p.estimator.forgetting = 1.0;
  AfcController<double> c(p, 10.0);
  const double as = 0.5, fa = 200.0;  // d = dv = 0: y = fa, M'_k = 400 kg
  const double i = c.Command(0.0, 0.0, {0, 0, as, fa, 0, 0});
  EXPECT_NEAR(c.mass_estimate(), fa / as, 1e-6);
  EXPECT_NEAR(i, -p.force_gain * c.mass_estimate() * as, 1e-12);
}

// The estimators run on pd_afc only; on pd the estimate is the constant
// mass_estimate. Unset model values are refused, not simulated.
TEST(MassEstimator, RunsOnPdAfcOnlyAndRefusesAnUnsetModel) {
  ControllerParams p = EstimatorParams(MassEstimatorType::kRls);
  p.type = ControllerType::kPd;
  MassEstimator<double> pd(p);
  EXPECT_FALSE(pd.active());
  EXPECT_EQ(pd.Update(1.0, 1000.0, 0.0, 0.0), 290.0);
  ControllerParams unset;
  unset.estimator.type = MassEstimatorType::kNn;
  EXPECT_THROW(MassEstimator<double>{unset}, std::invalid_argument);
}

}  // namespace
}  // namespace afcis
