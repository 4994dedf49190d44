// The linearised sampled-data loop (src/analysis/linearised_loop.h) and its frequency
// response (src/analysis/frequency_response.h) against independently derived values:
// the passive car's continuous transfer functions and 2-DOF eigenvalues, the
// shaper's transfer on the reference, and the properties a wrong loop breaks.
#include <gtest/gtest.h>

#include <unsupported/Eigen/Polynomials>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>
#include <stdexcept>

#include "analysis/closed_loop_shaper.h"
#include "analysis/frequency_response.h"
#include "analysis/linearised_loop.h"

namespace afcis {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

SimulationConfig Passive() {
  SimulationConfig c;
  c.controller.type = ControllerType::kPassive;
  return c;
}

// The passive quarter car, Laplace-transformed about static equilibrium:
//   ms s^2 Zs = -(bs s + ks)(Zs - Zu)
//   mu s^2 Zu =  (bs s + ks)(Zs - Zu) + kt (Zr - Zu)
// With P = ms s^2 + bs s + ks, Q = mu s^2 + bs s + ks + kt, c = bs s + ks:
//   P Zs - c Zu = 0,  -c Zs + Q Zu = kt Zr,  so with Delta = P Q - c^2 (Cramer's rule)
//   Zs / Zr = kt c / Delta,  Zu / Zr = kt P / Delta.
// The outputs at s = j omega:
//   body displacement   Hzs = kt c / Delta
//   body acceleration   Has = s^2 Hzs  (as = d(vs)/dt = s^2 Zs in the steady state)
//   suspension          (Zs - Zu)/Zr = kt (c - P) / Delta = -kt ms s^2 / Delta
//   tyre deflection     adding the two equations, ms s^2 Zs + mu s^2 Zu = kt (Zr - Zu), so
//                       (Zu - Zr)/Zr = -s^2 (ms Hzs + mu Zu/Zr) / kt = -s^2 (ms c + mu P) / Delta
// (the last two forms avoid the cancellations c - P and kt P - Delta at low frequency).
ResponseVector PassiveAnalytic(const VehicleParams& v, double f) {
  const Complex s(0.0, 2.0 * kPi * f);
  const Complex p = v.sprung_mass * s * s + v.damping * s + v.spring_stiffness;
  const Complex q = v.unsprung_mass * s * s + v.damping * s + v.spring_stiffness + v.tyre_stiffness;
  const Complex c = v.damping * s + v.spring_stiffness;
  const Complex delta = p * q - c * c;
  const double kt = v.tyre_stiffness;
  return {kt * c / delta, s * s * kt * c / delta, -kt * v.sprung_mass * s * s / delta,
          -s * s * (v.sprung_mass * c + v.unsprung_mass * p) / delta};
}

TEST(LinearFrequencyResponse, PassiveEqualsTheContinuousTransferFunctionsOfAllFourOutputs) {
  const SimulationConfig config = Passive();
  const std::vector<double> f = LogSpacedFrequencies(0.1, 30.0, 200);
  const std::vector<FrequencyPoint> points = LinearFrequencyResponse(config, f);
  ASSERT_EQ(points.size(), f.size());
  double worst = 0.0;
  for (const FrequencyPoint& p : points) {
    const ResponseVector expected = PassiveAnalytic(config.vehicle, p.frequency_hz);
    for (int o = 0; o < kResponseOutputs; ++o) {
      const double error = std::abs(p.h[o] - expected[o]) / std::abs(expected[o]);
      worst = std::max(worst, error);
      EXPECT_LE(error, 1e-9) << ResponseOutputName(kResponseOutputList[o]) << " at "
                             << p.frequency_hz << " Hz: " << p.h[o] << " vs " << expected[o];
    }
  }
  std::cout << "passive, linear vs analytic, 4 outputs, 0.1-30 Hz: max relative error " << worst << "\n";
}

TEST(LinearFrequencyResponse, PassiveOnAnotherCarAndRateToo) {
  SimulationConfig config = Passive();
  config.vehicle.sprung_mass = 420.0;
  config.vehicle.unsprung_mass = 45.0;
  config.vehicle.spring_stiffness = 30000.0;
  config.vehicle.damping = 2500.0;
  config.vehicle.tyre_stiffness = 250000.0;
  config.controller.rate = 200.0;
  const std::vector<double> f = LogSpacedFrequencies(0.1, 30.0, 57);
  for (const FrequencyPoint& p : LinearFrequencyResponse(config, f)) {
    const ResponseVector expected = PassiveAnalytic(config.vehicle, p.frequency_hz);
    for (int o = 0; o < kResponseOutputs; ++o)
      EXPECT_LE(std::abs(p.h[o] - expected[o]), 1e-9 * std::abs(expected[o])) << p.frequency_hz;
  }
}

TEST(ClosedLoopModes, PassiveModesAreTheEigenvaluesOfTheContinuousTwoDofModel) {
  const SimulationConfig config = Passive();
  const VehicleParams& v = config.vehicle;
  // Delta(s) = P Q - c^2 (above), expanded:
  //   ms mu s^4 + bs (ms + mu) s^3 + (ms (ks + kt) + mu ks) s^2 + bs kt s + ks kt.
  Eigen::Matrix<double, 5, 1> coefficients;  // increasing powers
  coefficients << v.spring_stiffness * v.tyre_stiffness, v.damping * v.tyre_stiffness,
      v.sprung_mass * (v.spring_stiffness + v.tyre_stiffness) + v.unsprung_mass * v.spring_stiffness,
      v.damping * (v.sprung_mass + v.unsprung_mass), v.sprung_mass * v.unsprung_mass;
  Eigen::PolynomialSolver<double, 4> solver(coefficients);
  std::vector<Complex> roots;
  for (const Complex& r : solver.roots())
    if (r.imag() > 0.0) roots.push_back(r);
  ASSERT_EQ(roots.size(), 2u);  // body and wheel-hop modes, both underdamped
  std::sort(roots.begin(), roots.end(), [](Complex a, Complex b) { return std::abs(a) < std::abs(b); });

  const std::vector<LoopMode> modes = ClosedLoopModes(LineariseLoop(config));
  ASSERT_EQ(modes.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(std::abs(modes[i].s - roots[i]), 1e-9 * std::abs(roots[i])) << modes[i].s << " vs " << roots[i];
    EXPECT_NEAR(modes[i].frequency_hz, std::abs(roots[i]) / (2 * kPi), 1e-9 * modes[i].frequency_hz);
    EXPECT_NEAR(modes[i].damping, -roots[i].real() / std::abs(roots[i]), 1e-9);
    EXPECT_NEAR(modes[i].magnitude, std::exp(roots[i].real() / config.controller.rate), 1e-12);
    EXPECT_TRUE(modes[i].stable);
  }
  // The zain2008 car: body mode about 1.16 Hz, wheel hop about 9.4 Hz.
  EXPECT_NEAR(modes[0].frequency_hz, 1.16, 0.01);
  EXPECT_NEAR(modes[1].frequency_hz, 9.4, 0.1);
  EXPECT_GT(modes[0].body_share, 0.5);
  EXPECT_LT(modes[1].body_share, 0.5);
  const std::optional<LoopMode> body = DominantBodyMode(modes);
  ASSERT_TRUE(body);
  EXPECT_EQ(body->frequency_hz, modes[0].frequency_hz);
}

TEST(ClosedLoopModes, DefaultAfcLoopIsStableWithItsBodyModeNearTheIdealOne) {
  const SimulationConfig config;  // pd_afc, kp 20000, kd 1000, M' = ms
  const std::vector<LoopMode> modes = ClosedLoopModes(LineariseLoop(config));
  for (const LoopMode& m : modes) EXPECT_TRUE(m.stable) << m.frequency_hz << " Hz, |lambda| " << m.magnitude;
  const LoopMode body = ClosedLoopDesignMode(config);
  // The ideal AFC body, ms s^2 + kd s + kp = 0: 1.32 Hz, damping 0.21; the
  // actuator's lag moves it (the issue measured near 1.33 Hz and 0.33).
  const double ms = config.vehicle.sprung_mass;
  EXPECT_NEAR(body.frequency_hz, std::sqrt(config.controller.kp / ms) / (2 * kPi), 0.15);
  EXPECT_GT(body.damping, config.controller.kd / (2 * std::sqrt(config.controller.kp * ms)));
  EXPECT_LT(body.damping, 0.6);
  std::cout << "default AFC loop: body mode " << body.frequency_hz << " Hz, damping " << body.damping << "\n";
}

TEST(LinearFrequencyResponse, SensorLowPassIsAnExtraStateThatChangesTheResponse) {
  SimulationConfig config;
  const std::vector<double> f{0.5, 1.3, 5.0};
  const std::vector<FrequencyPoint> ideal = LinearFrequencyResponse(config, f);
  config.controller.sensor.filter_time_constant = 0.005;
  const LinearisedLoop loop = LineariseLoop(config);
  EXPECT_EQ(loop.closed_loop.rows(), 10);
  const std::vector<FrequencyPoint> filtered = LinearFrequencyResponse(config, f);
  EXPECT_GT(std::abs(filtered[1].h[0] - ideal[1].h[0]), 1e-3 * std::abs(ideal[1].h[0]));
  // A filter much faster than the loop leaves the response nearly as it was.
  config.controller.sensor.filter_time_constant = 1e-6;
  const std::vector<FrequencyPoint> fast = LinearFrequencyResponse(config, f);
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_LE(std::abs(fast[i].h[0] - ideal[i].h[0]), 1e-6 * std::abs(ideal[i].h[0]));
}

TEST(LinearFrequencyResponse, ReferenceEntersAsTheShaperTransferTimesTheUnshapedReferencePath) {
  // The response is linear in the reference: with R = S(omega) Zr,
  //   H(shaped) = H(zero reference) + S(omega) (H(unshaped road reference) - H(zero reference)).
  SimulationConfig shaped;
  shaped.shaper.primary.type = ShaperType::kZvdd;
  SimulationConfig unshaped;
  SimulationConfig zero;
  zero.controller.reference = ReferenceType::kZero;
  const std::vector<double> f = LogSpacedFrequencies(0.1, 30.0, 40);
  const auto hs = LinearFrequencyResponse(shaped, f);
  const auto hu = LinearFrequencyResponse(unshaped, f);
  const auto hz = LinearFrequencyResponse(zero, f);
  const ImpulseSequence seq = DesignShaper(shaped.shaper);
  bool shaper_matters = false;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double omega = 2 * kPi * f[i];
    // S(omega) written out for the 4-impulse sequence, independently of ShaperTransfer.
    Complex s{};
    for (const Impulse& imp : seq) s += imp.amplitude * Complex(std::cos(omega * imp.time), -std::sin(omega * imp.time));
    EXPECT_LE(std::abs(hs[i].reference - s), 1e-14);
    EXPECT_EQ(hu[i].reference, Complex(1.0, 0.0));
    EXPECT_EQ(hz[i].reference, Complex(0.0, 0.0));
    for (int o = 0; o < kResponseOutputs; ++o) {
      const Complex expected = hz[i].h[o] + s * (hu[i].h[o] - hz[i].h[o]);
      EXPECT_LE(std::abs(hs[i].h[o] - expected), 1e-9 * std::abs(expected) + 1e-12) << f[i];
      shaper_matters = shaper_matters || std::abs(hs[i].h[o] - hu[i].h[o]) > 0.01 * std::abs(hu[i].h[o]);
    }
  }
  EXPECT_TRUE(shaper_matters);
}

TEST(LinearFrequencyResponse, ZeroReferenceHasNoShaperEffect) {
  SimulationConfig plain;
  plain.controller.reference = ReferenceType::kZero;
  SimulationConfig shaped = plain;
  shaped.shaper.primary.type = ShaperType::kZvdd;
  const std::vector<double> f = LogSpacedFrequencies(0.1, 30.0, 50);
  const auto a = LinearFrequencyResponse(plain, f);
  const auto b = LinearFrequencyResponse(shaped, f);
  for (std::size_t i = 0; i < f.size(); ++i)
    for (int o = 0; o < kResponseOutputs; ++o) EXPECT_EQ(a[i].h[o], b[i].h[o]) << f[i];
  // ...while with the road reference the same shaper changes it.
  plain.controller.reference = shaped.controller.reference = ReferenceType::kRoad;
  EXPECT_GT(std::abs(LinearFrequencyResponse(shaped, f)[20].h[0] - LinearFrequencyResponse(plain, f)[20].h[0]),
            1e-3);
}

TEST(ShaperDesign, ClosedLoopSetsThePrimaryModeToTheDominantBodyMode) {
  SimulationConfig config;
  config.shaper.primary.type = ShaperType::kZvdd;
  config.shaper.design = ShaperDesign::kClosedLoop;
  const std::optional<LoopMode> used = ApplyShaperDesign(config);
  ASSERT_TRUE(used);
  EXPECT_EQ(config.shaper.primary.frequency, used->frequency_hz);
  EXPECT_EQ(config.shaper.primary.damping, used->damping);
  // A shaper designed at the loop's own mode leaves no residual vibration there:
  // S(s) = sum A_j e^{-s t_j} vanishes at the mode s (zv-family sequences).
  Complex residual{};
  for (const Impulse& imp : DesignShaper(config.shaper)) residual += imp.amplitude * std::exp(-used->s * imp.time);
  EXPECT_LT(std::abs(residual), 1e-9);
  SimulationConfig fixed;
  fixed.shaper.primary.type = ShaperType::kZvdd;
  EXPECT_FALSE(ApplyShaperDesign(fixed));
  EXPECT_EQ(fixed.shaper.primary.frequency, ShaperMode{}.frequency);
  // Type "none" gets the mode too (a sweep may switch the type on); a loop with no
  // body mode is an error only where a shaper needs the design.
  SimulationConfig none;
  none.shaper.design = ShaperDesign::kClosedLoop;
  ASSERT_TRUE(ApplyShaperDesign(none));
  EXPECT_EQ(none.shaper.primary.frequency, used->frequency_hz);
  none.controller.kd = 1e6;  // overdamped body, unstable wheel hop
  const double before = none.shaper.primary.frequency;
  EXPECT_FALSE(ApplyShaperDesign(none));
  EXPECT_EQ(none.shaper.primary.frequency, before);
  none.shaper.primary.type = ShaperType::kZv;
  EXPECT_THROW(ApplyShaperDesign(none), std::invalid_argument);
}

TEST(Phase, UnwrapsByWholeTurnsFromTheFirstValue) {
  std::vector<Complex> v;
  for (int i = 0; i < 20; ++i) v.push_back(std::polar(1.0, -0.5 * i));  // -28.6 degrees a step
  const std::vector<double> p = UnwrappedPhaseDeg(v);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(p[i], -0.5 * i * 180 / kPi, 1e-9);
  EXPECT_EQ(UnwrappedPhaseDeg(std::vector<Complex>{Complex(-1, -0.0)})[0], 180.0);
}

}  // namespace
}  // namespace afcis
