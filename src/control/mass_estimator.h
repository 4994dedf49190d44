// Online estimators of the AFC mass M' (docs/model.md section 2.1).
//
// At each sample of a pd_afc controller the regressor is phi = as, the measured
// body acceleration, and the target is the force balance of the body as the
// controller models it,
//   y = fa - ks_n d - bs_n dv,   d = zs - zu, dv = vs - vu (ride height, ideal),
// fa the measured actuator force and ks_n, bs_n the controller's model of the
// spring and damper. For the true plant ms as = y at every sample, so fitting
// y = theta phi recovers the sprung mass. A sample with |phi| < 0.05 m/s^2 (the
// car at rest) carries no information and does not update.
//   rls: K = P phi / (lambda + phi^2 P),
//        theta = clamp(theta + K (y - phi theta), theta_0 / 4, 4 theta_0),
//        P = (P - K phi P) / lambda
//   nn:  u = (phi / 10, fa / 1000, d / 0.05, dv / 0.5), h = tanh(W u + b),
//        o = v . h + c, theta = theta_0 (1 + 0.9 tanh o); loss eps^2 / 2 with
//        eps = (y - theta phi) / (10 theta_0), g = dLoss/do = -eps 0.09 phi (1 - tanh^2 o);
//        one gradient step from that forward pass (v, c, W, b; v before its update),
//        then theta from a second forward pass with the new weights. In the dead
//        band the weights stay and theta is the network's output for the sample.
// Initial weights W_ij = 0.5 sin(1 + i + 3 j), b = 0, v_i = 0.1 cos(1 + i), c = 0:
// deterministic, no generator. Templated on the scalar (double, ceres::Jet); the
// state is fixed arrays (H <= kMaxHidden), so an update never allocates.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "control/controller_params.h"

namespace afcis {

inline constexpr double kEstimatorDeadBand = 0.05;  // m/s^2: |phi| below it does not update
inline constexpr int kNnInputs = 4;

// The perceptron's weights; w[j][i] is W_ij (input j, hidden unit i), stored by
// input so that the hidden units of one input are contiguous.
template <typename T>
struct Perceptron {
  int hidden = 0;
  std::array<std::array<T, kMaxHidden>, kNnInputs> w{};
  std::array<T, kMaxHidden> b{};
  std::array<T, kMaxHidden> v{};
  T c{};
};

// The deterministic initial weights of a perceptron with `hidden` units.
template <typename T>
Perceptron<T> InitialPerceptron(int hidden) {
  Perceptron<T> net;
  net.hidden = hidden;
  for (int i = 0; i < hidden; ++i) {
    for (int j = 0; j < kNnInputs; ++j) net.w[j][i] = T(0.5 * std::sin(1.0 + i + 3.0 * j));
    net.v[i] = T(0.1 * std::cos(1.0 + i));
  }
  return net;
}

template <typename T>
using NnInputs = std::array<T, kNnInputs>;

// u = (phi / 10, fa / 1000, d / 0.05, dv / 0.5).
template <typename T>
NnInputs<T> ScaledInputs(const T& phi, const T& fa, const T& d, const T& dv) {
  return {phi / 10.0, fa / 1000.0, d / 0.05, dv / 0.5};
}

// One forward pass: the hidden activations, tanh o and theta.
template <typename T>
struct PerceptronPass {
  std::array<T, kMaxHidden> h;
  T tanh_o;
  T theta;
};

template <typename T>
void Forward(const Perceptron<T>& net, const NnInputs<T>& u, double theta0, PerceptronPass<T>& out) {
  using std::tanh;
  T o(0.0);
  for (int i = 0; i < net.hidden; ++i) {
    out.h[i] = tanh(net.w[0][i] * u[0] + net.w[1][i] * u[1] + net.w[2][i] * u[2] +
                    net.w[3][i] * u[3] + net.b[i]);
    o += net.v[i] * out.h[i];
  }
  out.tanh_o = tanh(o + net.c);
  out.theta = theta0 * (1.0 + 0.9 * out.tanh_o);
}

// The loss eps^2 / 2 of the network's theta for one sample.
template <typename T>
T PerceptronLoss(const Perceptron<T>& net, const NnInputs<T>& u, const T& phi, const T& y,
                 double theta0) {
  PerceptronPass<T> pass;
  Forward(net, u, theta0, pass);
  const T eps = (y - pass.theta * phi) / (10.0 * theta0);
  return 0.5 * eps * eps;
}

// Throws std::invalid_argument naming the first setting an estimator cannot run with.
void CheckMassEstimator(const ControllerParams& params);

template <typename T>
class MassEstimator {
 public:
  MassEstimator() = default;  // "fixed", estimate 0: a placeholder to assign to
  // Runs when the controller is pd_afc and the type is not "fixed" (CheckMassEstimator
  // then applies); otherwise the estimate stays mass_estimate.
  explicit MassEstimator(const ControllerParams& params)
      : type_(params.type == ControllerType::kPdAfc ? params.estimator.type
                                                    : MassEstimatorType::kFixed),
        theta0_(params.mass_estimate),
        lower_(params.mass_estimate / 4.0),
        upper_(4.0 * params.mass_estimate),
        lambda_(params.estimator.forgetting),
        eta_(params.estimator.rate),
        ks_(params.model_spring_stiffness),
        bs_(params.model_damping),
        theta_(params.mass_estimate),
        p_(params.estimator.p0) {
    if (type_ == MassEstimatorType::kFixed) return;
    CheckMassEstimator(params);
    if (type_ == MassEstimatorType::kNn) net_ = InitialPerceptron<T>(params.estimator.hidden);
  }

  bool active() const { return type_ != MassEstimatorType::kFixed; }
  // M'_k: the estimate after the last Update (theta_0 before the first).
  const T& estimate() const { return theta_; }
  const T& covariance() const { return p_; }  // RLS P
  const Perceptron<T>& perceptron() const { return net_; }

  // Sample k's measurements: phi = as (m/s^2), fa (N), d = zs - zu (m), dv = vs - vu
  // (m/s). Returns M'_k, the estimate Q' uses at this sample.
  const T& Update(const T& phi, const T& fa, const T& d, const T& dv) {
    using std::abs;
    const bool informative = abs(phi) >= T(kEstimatorDeadBand);
    if (type_ == MassEstimatorType::kRls) {
      if (informative) UpdateRls(phi, Target(fa, d, dv));
    } else if (type_ == MassEstimatorType::kNn) {
      UpdateNn(phi, fa, d, dv, informative);
    }
    return theta_;
  }

 private:
  T Target(const T& fa, const T& d, const T& dv) const { return fa - ks_ * d - bs_ * dv; }

  void UpdateRls(const T& phi, const T& y) {
    const T k = p_ * phi / (lambda_ + phi * phi * p_);
    T theta = theta_ + k * (y - phi * theta_);
    if (theta < T(lower_)) theta = T(lower_);
    if (theta > T(upper_)) theta = T(upper_);
    theta_ = theta;
    p_ = (p_ - k * phi * p_) / lambda_;
  }

  void UpdateNn(const T& phi, const T& fa, const T& d, const T& dv, bool informative) {
    const NnInputs<T> u = ScaledInputs(phi, fa, d, dv);
    Forward(net_, u, theta0_, pass_);
    if (informative) {
      const T eps = (Target(fa, d, dv) - pass_.theta * phi) / (10.0 * theta0_);
      const T g = -eps * 0.09 * phi * (1.0 - pass_.tanh_o * pass_.tanh_o);
      const T eta_g = eta_ * g;
      for (int i = 0; i < net_.hidden; ++i) {
        const T& h = pass_.h[i];
        const T delta = g * net_.v[i] * (1.0 - h * h);  // dLoss / d(W u + b)_i, v before its step
        net_.v[i] -= eta_g * h;
        net_.b[i] -= eta_ * delta;
        for (int j = 0; j < kNnInputs; ++j) net_.w[j][i] -= eta_ * delta * u[j];
      }
      net_.c -= eta_g;
      Forward(net_, u, theta0_, pass_);
    }
    theta_ = pass_.theta;
  }

  MassEstimatorType type_ = MassEstimatorType::kFixed;
  double theta0_ = 0, lower_ = 0, upper_ = 0, lambda_ = 1, eta_ = 0, ks_ = 0, bs_ = 0;
  T theta_{};
  T p_{};
  Perceptron<T> net_;
  PerceptronPass<T> pass_{};
};

}  // namespace afcis
