#include "analysis/linearised_loop.h"

#include <ceres/jet.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/quarter_car.h"
#include "sim/simulator.h"

namespace afcis {
namespace {

// Derivative variables: the six states, then the current, then the road height.
constexpr int kCurrentVar = kStateSize;
constexpr int kRoadVar = kStateSize + 1;
using Jet = ceres::Jet<double, kStateSize + 2>;

// Measurements the controller reads: zs, vs, as, fa.
constexpr int kMeasurements = 4;

struct PlantJacobian {
  Eigen::MatrixXd a;
  Eigen::VectorXd b_current, b_road;
  Eigen::MatrixXd measurement;  // Cm: rows zs, vs, as, fa over x
};

PlantJacobian Differentiate(const SimulationConfig& config, int n) {
  const QuarterCar<Jet> plant(config.vehicle, config.actuator.Cast<Jet>(),
                              ActuationOf(config.controller));
  State<Jet> x;
  for (int i = 0; i < kStateSize; ++i) x[i] = Jet(0.0, i);
  const Jet current(0.0, kCurrentVar);
  const Jet zr(0.0, kRoadVar);
  State<Jet> dx;
  plant.Derivative(x, current, zr, dx);
  const Jet acc = plant.BodyAcceleration(x);
  const Jet force = plant.ActuatorForce(x);

  PlantJacobian j{Eigen::MatrixXd(n, n), Eigen::VectorXd(n), Eigen::VectorXd(n),
                  Eigen::MatrixXd::Zero(kMeasurements, n)};
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) j.a(r, c) = dx[r].v[c];
    j.b_current(r) = dx[r].v[kCurrentVar];
    j.b_road(r) = dx[r].v[kRoadVar];
  }
  j.measurement(0, kZs) = 1.0;
  j.measurement(1, kVs) = 1.0;
  for (int c = 0; c < n; ++c) {
    j.measurement(2, c) = acc.v[c];
    j.measurement(3, c) = force.v[c];
  }
  return j;
}

// The controller law i = L m + K_r r + K_dr dr of AfcController::Command, linear.
Eigen::RowVectorXd MeasurementGain(const ControllerParams& c) {
  const double afc = c.type == ControllerType::kPdAfc ? 1.0 : 0.0;
  Eigen::RowVectorXd l(kMeasurements);
  l << -c.kp, -c.kd, -afc * c.mass_estimate, afc - 1.0;
  return c.force_gain * l;
}

}  // namespace

Eigen::VectorXd BalanceFactors(const Eigen::MatrixXd& m) {
  // Osborne's iteration in radix 2 (as LAPACK's dgebal without permutations).
  const Eigen::Index n = m.rows();
  Eigen::MatrixXd b = m;
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  constexpr double kRadix = 2.0;
  for (int pass = 0; pass < 200; ++pass) {
    bool converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = b.col(i).cwiseAbs().sum() - std::abs(b(i, i));
      double r = b.row(i).cwiseAbs().sum() - std::abs(b(i, i));
      if (c == 0.0 || r == 0.0 || !std::isfinite(c) || !std::isfinite(r)) continue;
      const double s = c + r;
      double f = 1.0;
      while (c < r / kRadix) {
        f *= kRadix;
        c *= kRadix * kRadix;
      }
      while (c >= r * kRadix) {
        f /= kRadix;
        c /= kRadix * kRadix;
      }
      if ((c + r) / f < 0.95 * s) {
        converged = false;
        d(i) *= f;
        b.row(i) /= f;
        b.col(i) *= f;
      }
    }
    if (converged) break;
  }
  return d;
}

Eigen::MatrixXd BalancedExp(const Eigen::MatrixXd& m) {
  const Eigen::VectorXd d = BalanceFactors(m);
  const Eigen::MatrixXd balanced = d.cwiseInverse().asDiagonal() * m * d.asDiagonal();
  const Eigen::MatrixXd e = balanced.exp();
  return d.asDiagonal() * e * d.cwiseInverse().asDiagonal();
}

LinearisedLoop LineariseLoop(const SimulationConfig& config) {
  const bool passive = config.controller.type == ControllerType::kPassive;
  const int n = passive ? 4 : kStateSize;
  const PlantJacobian j = Differentiate(config, n);
  const double period = 1.0 / config.controller.rate;

  Eigen::MatrixXd hold = Eigen::MatrixXd::Zero(n + 1, n + 1);
  hold.topLeftCorner(n, n) = j.a * period;
  hold.topRightCorner(n, 1) = j.b_current * period;
  const Eigen::MatrixXd e = BalancedExp(hold);
  const Eigen::MatrixXd phi = e.topLeftCorner(n, n);
  const Eigen::VectorXd gamma_i = e.topRightCorner(n, 1);

  const double tau = config.controller.sensor.filter_time_constant;
  const bool filtered = !passive && tau > 0.0;
  const int nz = n + (filtered ? kMeasurements : 0);
  LinearisedLoop loop;
  loop.period = period;
  loop.plant_states = n;
  loop.a = j.a;
  loop.b_road = j.b_road;
  loop.closed_loop = Eigen::MatrixXd::Zero(nz, nz);
  loop.reference_input = Eigen::VectorXd::Zero(nz);
  if (passive) {
    loop.closed_loop = phi;
  } else {
    const ControllerParams& c = config.controller;
    const Eigen::RowVectorXd l = MeasurementGain(c);
    // The same gain as AfcController's filter, so that both filter alike.
    const double g = filtered ? 1.0 - std::exp(-1.0 / (c.rate * tau)) : 1.0;
    loop.closed_loop.topLeftCorner(n, n) = phi + g * gamma_i * (l * j.measurement);
    if (filtered) {
      loop.closed_loop.topRightCorner(n, kMeasurements) = (1.0 - g) * gamma_i * l;
      loop.closed_loop.bottomLeftCorner(kMeasurements, n) = g * j.measurement;
      loop.closed_loop.bottomRightCorner(kMeasurements, kMeasurements) =
          (1.0 - g) * Eigen::MatrixXd::Identity(kMeasurements, kMeasurements);
    }
    loop.reference_input.head(n) = gamma_i;
    loop.k_r = c.force_gain * c.kp;
    loop.k_dr = c.force_gain * c.kd;
  }
  loop.outputs = Eigen::Matrix<double, kResponseOutputs, Eigen::Dynamic>::Zero(kResponseOutputs, nz);
  loop.outputs(0, kZs) = 1.0;
  loop.outputs.row(1).head(n) = j.measurement.row(2);
  loop.outputs(2, kZs) = 1.0;
  loop.outputs(2, kZu) = -1.0;
  loop.outputs(3, kZu) = 1.0;
  loop.road_feedthrough << 0.0, 0.0, 0.0, -1.0;
  return loop;
}

Eigen::VectorXcd RoadInput(const LinearisedLoop& loop, double omega) {
  const int n = loop.plant_states;
  const double t = loop.period;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + 2, n + 2);
  m.topLeftCorner(n, n) = loop.a * t;
  m.block(0, n, n, 1) = loop.b_road * t;
  m(n, n + 1) = -omega * t;
  m(n + 1, n) = omega * t;
  const Eigen::MatrixXd e = BalancedExp(m);
  Eigen::VectorXcd gamma(n);
  for (int r = 0; r < n; ++r) gamma(r) = {e(r, n), -e(r, n + 1)};
  return gamma;
}

std::vector<LoopMode> ClosedLoopModes(const LinearisedLoop& loop) {
  const Eigen::VectorXd d = BalanceFactors(loop.closed_loop);
  const Eigen::MatrixXd balanced = d.cwiseInverse().asDiagonal() * loop.closed_loop * d.asDiagonal();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(balanced);
  std::vector<LoopMode> modes;
  for (Eigen::Index i = 0; i < balanced.rows(); ++i) {
    const std::complex<double> lambda = solver.eigenvalues()(i);
    if (lambda.imag() < 0.0) continue;
    const Eigen::VectorXcd v = d.cast<std::complex<double>>().asDiagonal() * solver.eigenvectors().col(i);
    LoopMode mode;
    mode.lambda = lambda;
    mode.magnitude = std::abs(lambda);
    mode.stable = mode.magnitude < 1.0;
    mode.s = std::log(lambda) / loop.period;
    const double s_abs = std::abs(mode.s);
    mode.frequency_hz = s_abs / (2.0 * std::numbers::pi);
    mode.damping = s_abs > 0.0 ? -mode.s.real() / s_abs : 1.0;
    const double body = std::abs(v(kZs));
    const double wheel = std::abs(v(kZu));
    mode.body_share = body + wheel > 0.0 ? body / (body + wheel) : 0.0;
    modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(), [](const LoopMode& a, const LoopMode& b) {
    return a.frequency_hz != b.frequency_hz ? a.frequency_hz < b.frequency_hz : a.damping < b.damping;
  });
  return modes;
}

std::optional<LoopMode> DominantBodyMode(const std::vector<LoopMode>& modes) {
  std::optional<LoopMode> best;
  for (const LoopMode& m : modes) {
    if (!(m.s.imag() > 0.0) || !m.stable || !(m.body_share > 0.5)) continue;
    if (!best || m.body_share > best->body_share) best = m;
  }
  return best;
}

}  // namespace afcis
