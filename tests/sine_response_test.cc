// The nonlinear model on sine roads (src/analysis/sine_response.h) against the
// linearised loop: at small amplitude and up to 10 Hz the two agree within 0.5 %
// for the passive car, PD, AFC and AFCIS-4; the simulated reference
// is the road times S(omega); a zero reference leaves the shaper without effect.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>

#include "analysis/frequency_response.h"
#include "analysis/linearised_loop.h"
#include "analysis/sine_response.h"

namespace afcis {
namespace {

using Complex = std::complex<double>;

std::vector<SimulationConfig> FourLoops() {
  SimulationConfig passive, pd, afc, afcis4;
  passive.controller.type = ControllerType::kPassive;
  pd.controller.type = ControllerType::kPd;
  afcis4.shaper.primary.type = ShaperType::kZvdd;
  return {passive, pd, afc, afcis4};
}

TEST(SineRecord, HoldsWholePeriodsAtTheAdjustedFrequency) {
  const SineSettings settings;  // settle 10 s, record >= 2 s
  for (double f : {0.1, 0.37, 1.2, 9.99, 30.0, 499.0}) {
    const SineRecord r = PlanSineRecord(f, 1000.0, settings);
    EXPECT_EQ(r.settle_samples, 10000);
    EXPECT_DOUBLE_EQ(r.frequency_hz * static_cast<double>(r.record_samples) / 1000.0,
                     static_cast<double>(r.periods));
    EXPECT_LE(std::abs(r.frequency_hz - f) / f, 0.5 * r.periods / static_cast<double>(r.record_samples) + 1e-12) << f;
    EXPECT_GE(r.record_samples + r.record_samples / r.periods, 2000) << f;  // >= 2 s less one period's rounding
    EXPECT_GT(r.record_samples, 2 * r.periods);
  }
  EXPECT_THROW(PlanSineRecord(500.0, 1000.0, settings), std::invalid_argument);
  EXPECT_THROW(PlanSineRecord(0.0, 1000.0, settings), std::invalid_argument);
}

// max over the outputs of |H_sine - H_linear| / |H_linear|, per frequency, with
// the linear response taken at the sine run's adjusted frequency.
std::vector<std::vector<double>> Deviations(const std::vector<SimulationConfig>& loops,
                                            const std::vector<double>& f, double amplitude) {
  SineSettings settings;
  settings.amplitude = amplitude;
  settings.jobs = 2;
  const auto sine = SineFrequencyResponse(loops, f, settings);
  std::vector<std::vector<double>> deviation(loops.size());
  for (std::size_t v = 0; v < loops.size(); ++v) {
    std::vector<double> adjusted;
    for (const SinePoint& p : sine[v]) adjusted.push_back(p.frequency_hz);
    const std::vector<FrequencyPoint> linear = LinearFrequencyResponse(loops[v], adjusted);
    for (std::size_t i = 0; i < f.size(); ++i) {
      EXPECT_FALSE(sine[v][i].outcome.diverged);
      double worst = 0.0;
      for (int o = 0; o < kResponseOutputs; ++o)
        worst = std::max(worst, std::abs(sine[v][i].h[o] - linear[i].h[o]) / std::abs(linear[i].h[o]));
      deviation[v].push_back(worst);
    }
  }
  return deviation;
}

const char* const kLoopNames[] = {"passive", "pd", "pd_afc", "pd_afc + zvdd"};

// The contract says: at 1 mm and f <= 10 Hz within 0.5 % of "linear". That
// holds for the passive car and PD, and for AFC and AFCIS-4 up to 6 Hz; near the
// closed-loop wheel hop (8.7 Hz, damping 0.095 under AFC) the tyre deflects five
// times the road, the load pressure swings by 6 % of Ps, and the orifice's
// sgn(xv) pl term (the only nonlinearity left: bilateral tyre, current far below
// its limit) moves the first harmonic by up to 1.6 % at 1 mm (in proportion to
// the amplitude: the next test). At 0.1 mm all four hold 0.5 % to 10 Hz.
TEST(SineFrequencyResponse, AgreesWithTheLinearLoopWithinHalfAPercentAtSmallAmplitude) {
  const std::vector<SimulationConfig> loops = FourLoops();
  const std::vector<double> f = LogSpacedFrequencies(0.1, 10.0, 30);
  const auto at_1mm = Deviations(loops, f, 0.001);
  const auto at_01mm = Deviations(loops, f, 0.0001);
  for (std::size_t v = 0; v < loops.size(); ++v) {
    double worst_1mm = 0.0, worst_01mm = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const bool afc_near_wheel_hop = v >= 2 && f[i] > 6.0;
      if (!afc_near_wheel_hop) EXPECT_LE(at_1mm[v][i], 0.005) << kLoopNames[v] << " at 1 mm, " << f[i] << " Hz";
      EXPECT_LE(at_01mm[v][i], 0.005) << kLoopNames[v] << " at 0.1 mm, " << f[i] << " Hz";
      worst_1mm = std::max(worst_1mm, at_1mm[v][i]);
      worst_01mm = std::max(worst_01mm, at_01mm[v][i]);
    }
    std::cout << kLoopNames[v] << ": max |H_sine - H_linear| / |H_linear| to 10 Hz = " << worst_1mm
              << " at 1 mm, " << worst_01mm << " at 0.1 mm\n";
  }
}

TEST(SineFrequencyResponse, DeviationFromLinearIsInProportionToTheAmplitude) {
  // A first-order-in-amplitude deviation: the linear loop is the nonlinear model's
  // small-signal limit, and what remains at 1 mm is the model's own nonlinearity.
  SimulationConfig afc;
  const std::vector<double> f{8.53, 10.0};
  const auto big = Deviations({afc}, f, 0.001);
  const auto small = Deviations({afc}, f, 0.0001);
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_GT(big[0][i], 0.005) << f[i];  // the contract's 0.5 % does not hold here
    EXPECT_NEAR(big[0][i] / small[0][i], 10.0, 1.0) << f[i];
  }
}

TEST(SineFrequencyResponse, AtOneMicronTheActiveLoopsAgreeWithTheLinearOneWithin1e4) {
  // The nonlinear part shrinks with the amplitude (1.7e-5 at 1 um near the AFC
  // wheel hop), RK4's own error is about 2e-7: what is left is the accuracy of the
  // linearised loop itself (unbalanced exponentials, for one, leave 7e-4 here).
  std::vector<SimulationConfig> loops = FourLoops();
  loops.erase(loops.begin());
  const auto deviation = Deviations(loops, {0.3, 1.3, 4.0, 8.53, 10.0}, 1e-6);
  for (std::size_t v = 0; v < loops.size(); ++v)
    for (double d : deviation[v]) EXPECT_LE(d, 1e-4) << kLoopNames[v + 1];
}

TEST(SineFrequencyResponse, SensorLowPassStatesAgreeWithTheSimulatedFilter) {
  // The filter runs in AfcController (scalar kernel) and as four extra discrete
  // states in the linearised loop: the two must agree at small amplitude.
  SimulationConfig slow, fast;
  slow.controller.sensor.filter_time_constant = 0.0015;
  fast.controller.sensor.filter_time_constant = 0.0005;
  const auto deviation = Deviations({slow, fast}, {0.3, 1.3, 4.0, 8.53}, 1e-6);
  for (const auto& loop : deviation)
    for (double d : loop) EXPECT_LE(d, 1e-4);
}

TEST(SineFrequencyResponse, LoopTheLinearModelCallsUnstableGrowsInTheSimulation) {
  // A 5 ms low-pass on the measurements destabilises the default AFC loop (a
  // 45 Hz mode with |lambda| = 1.026); the simulated "steady state" never comes:
  // the record is dominated by the growing mode, not by the road's frequency.
  SimulationConfig config;
  config.controller.sensor.filter_time_constant = 0.005;
  bool unstable = false;
  for (const LoopMode& m : ClosedLoopModes(LineariseLoop(config))) unstable = unstable || !m.stable;
  EXPECT_TRUE(unstable);
  SineSettings settings;
  settings.amplitude = 1e-6;
  const auto sine = SineFrequencyResponse(std::vector<SimulationConfig>{config}, std::vector<double>{1.3}, settings);
  EXPECT_GT(sine[0][0].distortion[0], 1.0);
  config.controller.sensor.filter_time_constant = 0.0015;
  for (const LoopMode& m : ClosedLoopModes(LineariseLoop(config))) EXPECT_TRUE(m.stable);
}

TEST(SineFrequencyResponse, ReferenceIsTheRoadTimesTheShaperTransfer) {
  SimulationConfig shaped;
  shaped.shaper.primary.type = ShaperType::kZvdd;
  SimulationConfig ei = shaped;
  ei.shaper.primary.type = ShaperType::kEi;
  SimulationConfig zero = shaped;
  zero.controller.reference = ReferenceType::kZero;
  const std::vector<SimulationConfig> loops{shaped, ei, zero};
  const std::vector<double> f{0.3, 1.32, 4.0, 17.0};
  SineSettings settings;
  settings.settle = 2.0;
  const auto sine = SineFrequencyResponse(loops, f, settings);
  for (std::size_t v = 0; v < 2; ++v) {
    const ImpulseSequence seq = DesignShaper(loops[v].shaper);
    for (const SinePoint& p : sine[v]) {
      const Complex s = ShaperTransfer(seq, 2 * std::numbers::pi * p.frequency_hz);
      EXPECT_LE(std::abs(p.reference - s), 1e-9) << p.frequency_hz << ": " << p.reference << " vs " << s;
      // ...and not its conjugate: the impulses delay the reference.
      EXPECT_GT(std::abs(p.reference - std::conj(s)), 1e-3) << p.frequency_hz;
    }
  }
  for (const SinePoint& p : sine[2]) EXPECT_EQ(p.reference, Complex(0.0, 0.0));
}

TEST(SineFrequencyResponse, ZeroReferenceHasNoShaperEffect) {
  SimulationConfig plain;
  plain.controller.reference = ReferenceType::kZero;
  SimulationConfig shaped = plain;
  shaped.shaper.primary.type = ShaperType::kZvdd;
  SimulationConfig road_shaped = shaped;
  road_shaped.controller.reference = ReferenceType::kRoad;
  SimulationConfig road_plain = plain;
  road_plain.controller.reference = ReferenceType::kRoad;
  const std::vector<SimulationConfig> loops{plain, shaped, road_plain, road_shaped};
  const std::vector<double> f{0.5, 1.3, 3.0};
  SineSettings settings;
  settings.settle = 2.0;
  const auto sine = SineFrequencyResponse(loops, f, settings);
  bool road_differs = false;
  for (std::size_t i = 0; i < f.size(); ++i)
    for (int o = 0; o < kResponseOutputs; ++o) {
      EXPECT_EQ(sine[0][i].h[o], sine[1][i].h[o]) << f[i];
      EXPECT_EQ(sine[0][i].distortion[o], sine[1][i].distortion[o]) << f[i];
      road_differs = road_differs || std::abs(sine[2][i].h[o] - sine[3][i].h[o]) > 1e-3 * std::abs(sine[2][i].h[o]);
    }
  EXPECT_TRUE(road_differs);  // the comparison above can see a shaper
}

TEST(SineFrequencyResponse, DistortionIsNilForThePassiveCarAndGrowsWithAmplitudeUnderAfc) {
  SimulationConfig passive;
  passive.controller.type = ControllerType::kPassive;
  const SimulationConfig afc;
  const std::vector<double> f{1.3, 9.0};
  SineSettings small, large;  // settled long enough that no start-up transient is left
  small.amplitude = 0.001;
  small.settle = 15.0;
  large.amplitude = 0.03;
  large.settle = 15.0;
  const auto a = SineFrequencyResponse(std::vector<SimulationConfig>{passive, afc}, f, small);
  const auto b = SineFrequencyResponse(std::vector<SimulationConfig>{passive, afc}, f, large);
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (int o = 0; o < kResponseOutputs; ++o) {
      EXPECT_LT(a[0][i].distortion[o], 1e-5) << f[i];
      EXPECT_LT(b[0][i].distortion[o], 1e-5) << f[i];
    }
    EXPECT_GT(b[1][i].distortion[0], a[1][i].distortion[0]) << f[i];
  }
}

}  // namespace
}  // namespace afcis
