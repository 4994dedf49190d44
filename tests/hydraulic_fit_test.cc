// The Ceres fit of the hydraulic parameters: recovery of the lin1997 truth from
// noise-free traces started 50 % off, 3-sigma coverage with 1 % measurement
// noise, autodiff against numeric Jacobians, the identifiability of gamma and
// valve_gain, a robust loss against outliers, the cubic spline of the measured
// velocity, and `kind = "fit"` studies end to end (files, errors).
#include "tuners/hydraulic_fit.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>

#include "cli_support.h"
#include "app/fit_command.h"
#include "sim/measurement_noise.h"
#include "study/study_error.h"
#include "study/study_file.h"
#include "sim/simulator.h"
#include "tuners/actuator_submodel.h"
#include "analysis/cubic_spline.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

constexpr TraceColumn kForce = TraceColumn::kForce, kSpool = TraceColumn::kSpool;

// lin1997 with the inner force loop scaled to kv = 1 m/A (docs/model.md section 1),
// PD-AFC following an ISO 8608 class B road at 20 m/s (peak |pl| about 0.6 Ps).
SimulationConfig Lin1997Config(double duration = 2.0, int sinusoids = 200) {
  SimulationConfig c;
  c.preset = Preset::kLin1997;
  c.vehicle = VehiclePreset(Preset::kLin1997);
  c.actuator = ActuatorPreset(Preset::kLin1997);
  c.controller.force_gain = 4.7e-7;
  c.road.type = RoadType::kIso8608;
  c.road.iso8608.road_class = 'B';
  c.road.iso8608.count = sinusoids;
  c.simulation.duration = duration;
  return c;
}

Trace<double> Simulated(const SimulationConfig& config) {
  const TraceResult run = SimulateTrace(config);
  EXPECT_FALSE(run.outcome.diverged) << FaultName(run.outcome.fault);
  double peak = 0;
  for (const auto& r : run.trace) peak = std::max(peak, std::abs(r.pressure_pa));
  EXPECT_LT(peak, config.actuator.supply_pressure);  // a real excitation, far from divergence
  EXPECT_GT(peak, 0.1 * config.actuator.supply_pressure);
  return run.trace;
}

ReferenceTrace Reference(const Trace<double>& trace, const SimulationConfig& config,
                         const std::vector<TraceColumn>& columns) {
  ReferenceTrace r;
  r.label = "in-process";
  r.config = config;
  for (const auto& row : trace) {
    r.time.push_back(row.time_s);
    r.current.push_back(row.current_a);
    r.piston_velocity.push_back(row.body_vel_mps - row.wheel_vel_mps);
  }
  r.initial_pressure = trace.front().pressure_pa;
  r.initial_spool = trace.front().spool_m;
  for (TraceColumn c : columns) {
    MeasuredSignal s;
    s.column = c;
    for (const auto& row : trace) s.values.push_back(Value(row, c));
    r.signals.push_back(std::move(s));
  }
  return r;
}

// Fits `fitted`, each started 50 % off the truth (alternately x1.5 and x0.5).
HydraulicFitProblem Problem(FitMode mode, const ActuatorParams<double>& truth,
                            const std::vector<HydraulicParameter>& fitted) {
  HydraulicFitProblem p;
  p.mode = mode;
  p.start = truth;
  p.fitted = fitted;
  for (std::size_t j = 0; j < fitted.size(); ++j) {
    double& v = ParameterRef(p.start, fitted[j]);
    v *= j % 2 == 0 ? 1.5 : 0.5;
    p.lower.push_back(v * 1e-2);
    p.upper.push_back(v * 1e2);
  }
  return p;
}

const std::vector<HydraulicParameter> kFour = {
    HydraulicParameter::kAlpha, HydraulicParameter::kBeta, HydraulicParameter::kGamma,
    HydraulicParameter::kValveTimeConstant};

double RelativeError(const FittedParameter& p, const ActuatorParams<double>& truth) {
  return p.value / ParameterValue(truth, p.parameter) - 1.0;
}

TEST(HydraulicFit, SplineOfACubicIsThatCubic) {
  auto p = [](double x) { return 0.5 - 2.0 * x + 0.75 * x * x - 0.4 * x * x * x; };
  auto dp = [](double x) { return -2.0 + 1.5 * x - 1.2 * x * x; };
  const std::vector<double> x{0.0, 0.3, 0.5, 1.1, 1.2, 2.0, 2.6};  // non-uniform knots
  std::vector<double> y;
  for (double xi : x) y.push_back(p(xi));
  const CubicSpline s(x, y);
  for (double t = -0.1; t <= 2.7; t += 0.0137) {
    EXPECT_NEAR(s(t), p(t), 1e-12) << t;
    EXPECT_NEAR(s.Derivative(t), dp(t), 1e-11) << t;
  }
  // Four points are the fewest: one cubic through them.
  const CubicSpline four({0.0, 1.0, 2.0, 3.0}, {p(0.0), p(1.0), p(2.0), p(3.0)});
  EXPECT_NEAR(four(1.5), p(1.5), 1e-12);
}

TEST(HydraulicFit, SplineErrorFallsAtFourthOrder) {
  auto max_error = [](int n) {
    std::vector<double> x, y;
    for (int i = 0; i <= n; ++i) {
      x.push_back(i * 2.0 / n);
      y.push_back(std::sin(3.0 * x.back()));
    }
    const CubicSpline s(x, y);
    double worst = 0;
    for (double t = 0; t <= 2.0; t += 1e-3)
      worst = std::max(worst, std::abs(s(t) - std::sin(3.0 * t)));
    return worst;
  };
  const double order = std::log2(max_error(20) / max_error(40));
  EXPECT_GT(order, 3.5);  // 4 (a natural spline gives 2: its end condition S'' = 0 is wrong)
  EXPECT_LT(order, 4.5);
}

TEST(HydraulicFit, NoiseFreeActuatorFitFrom50PercentOffRecoversTheTruth) {
  const SimulationConfig config = Lin1997Config();
  const Trace<double> trace = Simulated(config);
  HydraulicFitProblem p = Problem(FitMode::kActuator, config.actuator, kFour);
  p.traces.push_back(Reference(trace, config, {kForce}));
  const HydraulicFitResult r = FitHydraulics(p);
  EXPECT_TRUE(r.converged) << r.full_report;
  ASSERT_EQ(r.parameters.size(), 4u);
  for (const FittedParameter& fp : r.parameters) {
    EXPECT_NEAR(std::abs(fp.start / ParameterValue(config.actuator, fp.parameter) - 1.0), 0.5,
                1e-12);
    EXPECT_LT(std::abs(RelativeError(fp, config.actuator)), 1e-3)
        << HydraulicParameterName(fp.parameter) << " = " << fp.value;
  }
  EXPECT_EQ(r.fitted.valve_gain, config.actuator.valve_gain);  // held
  EXPECT_LT(r.rms_fit, 1e-4);  // the sub-model reproduces the plant's force
}

// Against closed forms, not the plant's own traces. With the valve closed
// (i = 0, xv(0) = 0: xv stays 0 and the orifice term vanishes) and a piston
// velocity v = V sin(w t), the pressure equation is linear:
//   dpl/dt = -beta pl - alpha A v,  pl(0) = 0
//   pl(t) = -alpha A V (beta sin(w t) - w cos(w t) + w e^(-beta t)) / (beta^2 + w^2).
// With a constant current i0 from xv(0) = 0: xv(t) = kv i0 (1 - e^(-t / tau)).
// Fits alpha and beta to the first, tau to the second, each from 50 % off.
TEST(HydraulicFit, ActuatorFitRecoversClosedFormPressureAndSpool) {
  ActuatorParams<double> truth;
  truth.beta = 3.0;  // 1/s: the transient e^(-beta t) is visible over 2 s
  const double v_amp = 0.05, w = 2 * std::numbers::pi * 2.0, i0 = 0.01;
  ReferenceTrace pressure, spool;
  pressure.label = "closed form, valve closed";
  spool.label = "closed form, constant current";
  MeasuredSignal force{kForce, 1.0, {}}, xv{kSpool, 1.0, {}};
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * 1e-3;
    pressure.time.push_back(t);
    pressure.current.push_back(0.0);
    pressure.piston_velocity.push_back(v_amp * std::sin(w * t));
    const double pl = -truth.alpha * truth.area * v_amp *
                      (truth.beta * std::sin(w * t) - w * std::cos(w * t) + w * std::exp(-truth.beta * t)) /
                      (truth.beta * truth.beta + w * w);
    force.values.push_back(truth.area * pl);
    spool.time.push_back(t);
    spool.current.push_back(i0);
    spool.piston_velocity.push_back(0.0);
    xv.values.push_back(truth.valve_gain * i0 * (1 - std::exp(-t / truth.valve_time_constant)));
  }
  pressure.signals.push_back(force);
  spool.signals.push_back(xv);

  HydraulicFitProblem p = Problem(FitMode::kActuator, truth, {HydraulicParameter::kAlpha, HydraulicParameter::kBeta});
  p.traces.push_back(pressure);
  const HydraulicFitResult r = FitHydraulics(p);
  EXPECT_TRUE(r.converged) << r.full_report;
  EXPECT_NEAR(r.fitted.alpha / truth.alpha, 1.0, 1e-5);
  EXPECT_NEAR(r.fitted.beta / truth.beta, 1.0, 1e-4);

  HydraulicFitProblem q = Problem(FitMode::kActuator, truth, {HydraulicParameter::kValveTimeConstant});
  q.traces.push_back(spool);
  const HydraulicFitResult rq = FitHydraulics(q);
  EXPECT_TRUE(rq.converged) << rq.full_report;
  EXPECT_NEAR(rq.fitted.valve_time_constant / truth.valve_time_constant, 1.0, 1e-5);
}

TEST(HydraulicFit, NoiseFreeVehicleFitFrom50PercentOffRecoversTheTruth) {
  // The closed loop re-simulated is the generator itself: exact up to round-off.
  const SimulationConfig config = Lin1997Config(1.0, 50);
  const Trace<double> trace = Simulated(config);
  HydraulicFitProblem p = Problem(FitMode::kVehicle, config.actuator, kFour);
  p.traces.push_back(Reference(trace, config, {kForce}));
  const HydraulicFitResult r = FitHydraulics(p);
  EXPECT_TRUE(r.converged) << r.full_report;
  for (const FittedParameter& fp : r.parameters)
    EXPECT_LT(std::abs(RelativeError(fp, config.actuator)), 1e-6)
        << HydraulicParameterName(fp.parameter);
}

TEST(HydraulicFit, OnePercentNoiseVehicleFitContainsTheTruthWithin3Sigma) {
  // 1 % noise on every column (inputs included), as `afcis simulate --noise 0.01`.
  const SimulationConfig config = Lin1997Config(2.0, 50);
  Trace<double> trace = Simulated(config);
  AddMeasurementNoise(trace, 0.01, 7);
  HydraulicFitProblem p = Problem(FitMode::kVehicle, config.actuator, kFour);
  p.traces.push_back(Reference(trace, config, {kForce}));
  const HydraulicFitResult r = FitHydraulics(p);
  EXPECT_TRUE(r.converged) << r.full_report;
  EXPECT_TRUE(r.covariance_ok);
  EXPECT_NEAR(r.residual_sigma, 0.01, 0.001);  // the noise level, in units of the force RMS
  for (const FittedParameter& fp : r.parameters) {
    const double truth = ParameterValue(config.actuator, fp.parameter);
    EXPECT_GT(fp.sigma, 0.0);
    EXPECT_LT(std::abs(fp.value - truth), 3.0 * fp.sigma)
        << HydraulicParameterName(fp.parameter) << " = " << fp.value << " +- " << fp.sigma;
    EXPECT_LT(fp.relative_sigma, 0.2) << HydraulicParameterName(fp.parameter);  // informative
  }
}

TEST(HydraulicFit, OnePercentOutputNoiseActuatorFitContainsTheTruthWithin3Sigma) {
  // Actuator mode is output-error least squares: its inputs (current, piston
  // velocity) are taken as exact, so here the noise is on the fitted force only.
  const SimulationConfig config = Lin1997Config();
  const Trace<double> clean = Simulated(config);
  Trace<double> noisy = clean;
  AddMeasurementNoise(noisy, 0.01, 11);
  ReferenceTrace ref = Reference(clean, config, {kForce});
  for (std::size_t k = 0; k < clean.size(); ++k) ref.signals[0].values[k] = noisy[k].force_n;
  HydraulicFitProblem p = Problem(FitMode::kActuator, config.actuator, kFour);
  p.traces.push_back(ref);
  const HydraulicFitResult r = FitHydraulics(p);
  EXPECT_TRUE(r.converged) << r.full_report;
  EXPECT_NEAR(r.residual_sigma, 0.01, 0.001);
  for (const FittedParameter& fp : r.parameters)
    EXPECT_LT(std::abs(fp.value - ParameterValue(config.actuator, fp.parameter)), 3.0 * fp.sigma)
        << HydraulicParameterName(fp.parameter) << " = " << fp.value << " +- " << fp.sigma;
}

TEST(HydraulicFit, AutodiffAndNumericJacobiansAgree) {
  const std::vector<HydraulicParameter> all(std::begin(kHydraulicParameters),
                                            std::end(kHydraulicParameters));
  for (FitMode mode : {FitMode::kActuator, FitMode::kVehicle}) {
    const SimulationConfig config = Lin1997Config(0.5, 50);
    const Trace<double> trace = Simulated(config);
    HydraulicFitProblem p = Problem(mode, config.actuator, all);
    p.traces.push_back(Reference(trace, config, {kForce, kSpool}));
    const Eigen::MatrixXd ad = ResidualJacobian(p, p.start, FitJacobian::kAutodiff);
    const Eigen::MatrixXd nd = ResidualJacobian(p, p.start, FitJacobian::kNumeric);
    ASSERT_EQ(ad.rows(), 2 * 501);
    ASSERT_EQ(ad.cols(), 5);
    for (int j = 0; j < 5; ++j) {
      const double scale = ad.col(j).cwiseAbs().maxCoeff();
      EXPECT_GT(scale, 1e-3) << j;  // every parameter moves the residuals
      EXPECT_LT((ad.col(j) - nd.col(j)).cwiseAbs().maxCoeff(), 1e-5 * scale)
          << (mode == FitMode::kActuator ? "actuator " : "vehicle ")
          << HydraulicParameterName(all[j]);
    }
  }
}

TEST(HydraulicFit, GammaAndValveGainAreOnlyIdentifiableTogetherFromForce) {
  // xv follows kv i, and only gamma xv enters the pressure: force alone
  // determines gamma kv, not each. The spool signal separates them.
  const SimulationConfig config = Lin1997Config(1.0);
  const Trace<double> trace = Simulated(config);
  const std::vector<HydraulicParameter> five(std::begin(kHydraulicParameters),
                                             std::end(kHydraulicParameters));
  HydraulicFitProblem p = Problem(FitMode::kActuator, config.actuator, five);
  p.traces.push_back(Reference(trace, config, {kForce}));
  const HydraulicFitResult r = FitHydraulics(p);
  EXPECT_TRUE(r.rank_deficient);
  bool named = false;
  for (const std::string& w : r.warnings)
    named = named ||
            w.find("gamma and valve_gain are not separately identifiable") != std::string::npos;
  EXPECT_TRUE(named) << ::testing::PrintToString(r.warnings);
  for (const FittedParameter& fp : r.parameters) {
    const bool pair = fp.parameter == HydraulicParameter::kGamma ||
                      fp.parameter == HydraulicParameter::kValveGain;
    EXPECT_EQ(fp.identifiable, !pair) << HydraulicParameterName(fp.parameter);
    if (!pair) {
      EXPECT_LT(std::abs(RelativeError(fp, config.actuator)), 1e-3);
    }
  }
  const double product = r.fitted.gamma * r.fitted.valve_gain;
  EXPECT_NEAR(product / (config.actuator.gamma * config.actuator.valve_gain), 1.0, 1e-3);

  p.traces[0] = Reference(trace, config, {kForce, kSpool});
  const HydraulicFitResult with_spool = FitHydraulics(p);
  EXPECT_FALSE(with_spool.rank_deficient);
  for (const FittedParameter& fp : with_spool.parameters)
    EXPECT_LT(std::abs(RelativeError(fp, config.actuator)), 1e-3)
        << HydraulicParameterName(fp.parameter);
}

TEST(HydraulicFit, HuberLossIgnoresOutliers) {
  const SimulationConfig config = Lin1997Config(1.0);
  const Trace<double> trace = Simulated(config);
  ReferenceTrace ref = Reference(trace, config, {kForce});
  double rms = 0;
  for (double v : ref.signals[0].values) rms += v * v;
  rms = std::sqrt(rms / ref.signals[0].values.size());
  for (std::size_t k = 37; k < ref.time.size(); k += 53) ref.signals[0].values[k] += 0.5 * rms;
  auto worst_error = [&](FitLoss loss) {
    HydraulicFitProblem p = Problem(FitMode::kActuator, config.actuator, kFour);
    p.traces.push_back(ref);
    p.loss = loss;
    p.loss_scale = 0.01;
    double worst = 0;
    for (const FittedParameter& fp : FitHydraulics(p).parameters)
      worst = std::max(worst, std::abs(RelativeError(fp, config.actuator)));
    return worst;
  };
  const double plain = worst_error(FitLoss::kNone);
  const double huber = worst_error(FitLoss::kHuber);
  const double cauchy = worst_error(FitLoss::kCauchy);
  EXPECT_GT(plain, 0.01);  // the spikes bias least squares
  EXPECT_LT(huber, 0.2 * plain);
  EXPECT_LT(cauchy, 0.2 * plain);
}

TEST(HydraulicFit, SubmodelMatchesThePlantOnItsOwnTrace) {
  // Driven by the plant's own samples, the sub-model's pressure stays on the
  // plant's: the spline and the held current reproduce what the plant saw.
  const SimulationConfig config = Lin1997Config(1.0);
  const Trace<double> trace = Simulated(config);
  const ReferenceTrace ref = Reference(trace, config, {kForce});
  const ActuatorInputs in = MakeActuatorInputs(ref.time, ref.current, ref.piston_velocity, 2,
                                               ref.initial_pressure, ref.initial_spool);
  double worst = 0, peak = 0;
  const bool ok = SimulateActuator(config.actuator, in, [&](long k, double pl, double xv) {
    worst = std::max(worst, std::abs(pl - trace[k].pressure_pa));
    peak = std::max(peak, std::abs(trace[k].pressure_pa));
    EXPECT_NEAR(xv, trace[k].spool_m, 1e-9 * config.actuator.valve_gain);
  });
  EXPECT_TRUE(ok);
  EXPECT_LT(worst, 1e-5 * peak);
}

// ---- kind = "fit" studies ----

class FitCommandTest : public cli_test::ScratchDirTest {
 protected:
  FitCommandTest() : ScratchDirTest("fit_test") {}
  void SetUp() override {
    ScratchDirTest::SetUp();
    fs::create_directories(dir_ / "data");
  }

  fs::path Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  // data/NAME: a trace of `config` as `afcis simulate` writes it.
  void WriteTrace(const std::string& name, const SimulationConfig& config) const {
    std::ostringstream csv;
    WriteTraceCsv(SimulateTrace(config).trace, csv);
    Write("data/" + name, csv.str());
  }
  std::string ReadText(const fs::path& p) const {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  nlohmann::json Run(const std::string& study_text) const {
    const Study study = LoadStudy(Write("fit.toml", study_text));
    RunContext ctx;
    ctx.run_dir = dir_ / "run";
    ctx.quiet = true;
    return RunFit(study, ctx);
  }
  std::string RunError(const std::string& study_text) const {
    try {
      Run(study_text);
    } catch (const StudyError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected a StudyError";
    return {};
  }
  std::string File() const { return (dir_ / "fit.toml").string(); }
};

// Start 50 % off the lin1997 truth.
constexpr const char* kHead = R"(
[study]
kind = "fit"
[vehicle]
preset = "lin1997"
[actuator]
alpha = 6.7725e13
beta = 0.5
gamma = 2.3175e9
valve_time_constant = 0.016666666666666666
)";

TEST_F(FitCommandTest, FitStudyWritesSummaryPlotReportAndAnIncludableActuatorSection) {
  SimulationConfig iso = Lin1997Config(1.0);
  SimulationConfig bump = Lin1997Config(1.0);
  bump.road.type = RoadType::kBump;
  SimulationConfig sine = Lin1997Config(1.0);
  sine.road.type = RoadType::kSine;
  sine.road.sine.frequency = 3.0;
  WriteTrace("iso.csv", iso);
  WriteTrace("bump.csv", bump);
  WriteTrace("sine.csv", sine);
  const nlohmann::json s = Run(std::string(kHead) + R"(
[fit]
mode = "actuator"
traces = ["data/iso.csv", { path = "data/bump.csv" }]
holdout = ["data/sine.csv"]
parameters = ["alpha", "beta", "gamma", "valve_time_constant"]
signal = "force_n"
)");
  const fs::path run = dir_ / "run";
  for (const char* f : {"summary.json", "fit.gp", "fit.png", "fitted_actuator.toml", "report.md",
                        "fit_trace_0.csv", "fit_trace_1.csv", "holdout_trace_0.csv"})
    EXPECT_TRUE(fs::exists(run / f)) << f;
  EXPECT_GT(fs::file_size(run / "fit.png"), 10000u);
  EXPECT_EQ(nlohmann::json::parse(ReadText(run / "summary.json")), s);
  EXPECT_EQ(s["kind"], "fit");
  EXPECT_EQ(s["mode"], "actuator");
  EXPECT_EQ(s["parameter_order"].size(), 4u);
  EXPECT_EQ(s["traces"].size(), 2u);
  const ActuatorParams<double> truth = ActuatorPreset(Preset::kLin1997);
  for (HydraulicParameter p : kFour) {
    const nlohmann::json& j = s["parameters"][HydraulicParameterName(p)];
    EXPECT_NEAR(j["value"].get<double>() / ParameterValue(truth, p), 1.0, 1e-3);
    EXPECT_TRUE(j["sigma"].is_number());
  }
  EXPECT_EQ(s["correlation"].size(), 4u);
  EXPECT_LT(s["rms_residual"]["fit"].get<double>(), 1e-3);
  EXPECT_LT(s["rms_residual"]["holdout"].get<double>(), 1e-3);  // the truth predicts new data
  EXPECT_GT(s["iterations"].get<int>(), 1);
  EXPECT_TRUE(s["ceres"]["brief_report"].get<std::string>().starts_with("Ceres Solver Report"));
  EXPECT_TRUE(s["version"].contains("afcis"));
  EXPECT_NE(ReadText(run / "report.md").find("| valve_time_constant |"), std::string::npos);

  // fitted_actuator.toml is a study of its own; its values are the fit's, exactly.
  const Study fitted = LoadStudy(run / "fitted_actuator.toml");
  for (HydraulicParameter p : kFour)
    EXPECT_EQ(ParameterValue(fitted.config.actuator, p),
              s["parameters"][HydraulicParameterName(p)]["value"].get<double>());
  EXPECT_EQ(fitted.config.actuator.valve_gain, 1.0);
}

TEST_F(FitCommandTest, VehicleModeTracesNameTheStudyThatMadeThem) {
  Write("data/gen.toml", R"(
[vehicle]
preset = "lin1997"
[controller]
force_gain = 4.7e-7
[road]
type = "sine"
amplitude = 0.005
frequency = 15.0
[simulation]
duration = 0.5
)");
  const Study gen = LoadStudy(dir_ / "data/gen.toml");
  WriteTrace("gen.csv", gen.config);
  const nlohmann::json s = Run(std::string(kHead) + R"(
[fit]
mode = "vehicle"
traces = [{ path = "data/gen.csv", study = "data/gen.toml" }]
parameters = ["alpha", "beta", "gamma", "valve_time_constant"]
[[fit.signals]]
name = "force_n"
[[fit.signals]]
name = "body_acc_mps2"
weight = 0.5
)");
  EXPECT_EQ(s["mode"], "vehicle");
  EXPECT_EQ(s["signals"].size(), 2u);
  for (const char* name : {"alpha", "beta", "gamma", "valve_time_constant"})
    EXPECT_NEAR(s["parameters"][name]["value"].get<double>() /
                    ParameterValue(gen.config.actuator, *HydraulicParameterFromName(name)),
                1.0, 1e-6)
        << name;
  EXPECT_EQ(s["held"]["valve_gain"].get<double>(), 1.0);

  // A trace on another grid than its study's simulation is refused.
  SimulationConfig longer = gen.config;
  longer.simulation.duration = 0.6;
  WriteTrace("long.csv", longer);
  const std::string e = RunError(std::string(kHead) + R"(
[fit]
mode = "vehicle"
traces = [{ path = "data/long.csv", study = "data/gen.toml" }]
parameters = ["alpha"]
)");
  EXPECT_NE(e.find(File() + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("fit.traces[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("601 rows"), std::string::npos) << e;
  EXPECT_NE(e.find("needs that sample grid"), std::string::npos) << e;
}

std::string CsvWith(const std::function<void(std::vector<std::string>&)>& edit) {
  std::ostringstream csv;
  WriteTraceCsv(SimulateTrace(Lin1997Config(0.05)).trace, csv);
  std::vector<std::string> lines;
  std::istringstream in(csv.str());
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  edit(lines);
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

TEST_F(FitCommandTest, BadReferenceTracesNameTheFileAndRow) {
  const std::string study = std::string(kHead) + R"(
[fit]
traces = ["data/t.csv"]
parameters = ["alpha"]
)";
  const std::string file = (dir_ / "data/t.csv").string();
  auto error_with = [&](const std::function<void(std::vector<std::string>&)>& edit) {
    Write("data/t.csv", CsvWith(edit));
    return RunError(study);
  };
  // Missing signal column: force_n renamed.
  std::string e = error_with(
      [](std::vector<std::string>& l) { l[0].replace(l[0].find("force_n"), 7, "forc_n"); });
  EXPECT_NE(e.find(File() + ":13:11: fit.traces[0] = \"data/t.csv\": "), std::string::npos) << e;
  EXPECT_NE(e.find(file + ": no column \"force_n\""), std::string::npos) << e;
  // Missing input column.
  e = error_with(
      [](std::vector<std::string>& l) { l[0].replace(l[0].find("current_a"), 9, "current"); });
  EXPECT_NE(e.find("no column \"current_a\""), std::string::npos) << e;
  // Non-uniform time: row 11 (line 12) moved by 1e-6 s.
  e = error_with(
      [](std::vector<std::string>& l) { l[11].replace(0, l[11].find(','), "0.010001"); });
  EXPECT_NE(e.find(file + ":12: column 1 \"time_s\" = 0.010001: not uniformly sampled"),
            std::string::npos)
      << e;
  // Non-increasing time.
  e = error_with([](std::vector<std::string>& l) { l[11].replace(0, l[11].find(','), "0.009"); });
  EXPECT_NE(e.find(file + ":12: column 1 \"time_s\" = 0.009: must be > 0.009"), std::string::npos)
      << e;
  // NaN and empty cells.
  e = error_with([](std::vector<std::string>& l) {
    l[5].erase(l[5].rfind(',') + 1);
    l[5] += "nan";
  });
  EXPECT_NE(e.find(file + ":6: column 14 \"tyre_defl_m\" = \"nan\": NaN is not allowed"),
            std::string::npos)
      << e;
  e = error_with([](std::vector<std::string>& l) { l[7].erase(l[7].rfind(',') + 1); });
  EXPECT_NE(e.find(file + ":8: column 14 \"tyre_defl_m\": empty cell"), std::string::npos) << e;
  // A missing file.
  fs::remove(dir_ / "data/t.csv");
  EXPECT_NE(RunError(study).find(file + ": no such file"), std::string::npos);
}

TEST_F(FitCommandTest, BadFitKeysNameThePlaceTheValueAndWhatIsAllowed) {
  WriteTrace("t.csv", Lin1997Config(0.05));
  const std::string head = std::string(kHead) + "[fit]\n";
  const std::string ok = "traces = [\"data/t.csv\"]\nparameters = [\"alpha\"]\n";
  struct Case {
    std::string body, expected;
  };
  const std::vector<Case> cases = {
      {ok + "mode = \"open_loop\"\n",
       ":14:8: fit.mode = \"open_loop\": must be one of \"actuator\", \"vehicle\""},
      {ok + "colour = 3\n", ":14:10: fit.colour = 3: unknown key in [fit]; allowed: "},
      {"traces = [\"data/t.csv\"]\nparameters = [\"alpha\", \"delta\"]\n",
       ":13:24: fit.parameters[1] = \"delta\": must be one of \"alpha\", \"beta\", \"gamma\", "
       "\"valve_time_constant\", \"valve_gain\""},
      {"traces = [\"data/t.csv\"]\nparameters = [\"alpha\", \"alpha\"]\n",
       "fit.parameters[1] = \"alpha\": listed twice"},
      {"traces = [\"data/t.csv\"]\nparameters = []\n",
       "fit.parameters = []: must be a non-empty array"},
      {"traces = [\"data/t.csv\"]\n", "fit.parameters is required"},
      {"parameters = [\"alpha\"]\n", "fit.traces is required"},
      {"traces = []\nparameters = [\"alpha\"]\n", "fit.traces = []: must be a non-empty array"},
      {"traces = [3]\nparameters = [\"alpha\"]\n", "fit.traces[0] = 3: must be a trace file"},
      {ok + "signal = \"body_acc_mps2\"\n",
       "fit.signal = \"body_acc_mps2\": must be one of \"pressure_pa\", \"spool_m\", \"force_n\" "
       "(mode = \"actuator\")"},
      {ok + "loss = \"l1\"\n", "fit.loss = \"l1\": must be one of \"none\", \"huber\", \"cauchy\""},
      {ok + "loss_scale = 0\n", "fit.loss_scale = 0: must be in (0, 1e6]"},
      {ok + "jacobian = \"finite\"\n", "must be one of \"autodiff\", \"numeric\""},
      {ok + "lower_factor = 2\n", "fit.lower_factor = 2: must be in (0, 1]"},
      {ok + "max_iterations = 0\n", "fit.max_iterations = 0: must be an integer in [1, 10000]"},
      {"traces = [{ path = \"data/t.csv\", study = \"x.toml\" }]\nparameters = [\"alpha\"]\n",
       "fit.traces[0].study = \"x.toml\": applies to mode = \"vehicle\" only"},
      {"mode = \"vehicle\"\n" + ok + "substeps = 4\n",
       "fit.substeps = 4: applies to mode = \"actuator\" only"},
      {ok + "signal = \"force_n\"\n[[fit.signals]]\nname = \"force_n\"\n",
       "give either signal = \"...\" or [[fit.signals]], not both"},
  };
  for (const Case& c : cases) {
    const std::string e = RunError(head + c.body);
    EXPECT_NE(e.find(File()), std::string::npos) << e;
    EXPECT_NE(e.find(c.expected), std::string::npos)
        << "expected: " << c.expected << "\ngot: " << e;
  }
  // beta = 0 cannot be fitted in log space.
  std::string zero_beta = kHead;
  zero_beta.replace(zero_beta.find("beta = 0.5"), 10, "beta = 0.0");
  const std::string e =
      RunError(zero_beta + "[fit]\ntraces = [\"data/t.csv\"]\nparameters = [\"beta\"]\n");
  EXPECT_NE(
      e.find("fit.parameters[0] = \"beta\": actuator.beta = 0 cannot start a fit in log space"),
      std::string::npos)
      << e;
}

}  // namespace
}  // namespace afcis
