// PD outer loop + active force control + inner force loop settings (docs/model.md section 2).
#pragma once

#include <cstdint>
#include <limits>

namespace afcis {

// "passive": no actuator. "pd": F_cmd = F_pd. "pd_afc": F_cmd = F_pd + Q'.
enum class ControllerType { kPassive, kPd, kPdAfc };
// "road": the body follows the (shaped) road profile. "zero": hold the body still.
enum class ReferenceType { kRoad, kZero };

// Optional sensor models (extension): additive Gaussian noise and a first-order
// low-pass filter on the measurements. Zero disables each.
struct SensorParams {
  double acc_noise_std = 0.0;      // m/s^2, >= 0: noise on the body acceleration
  double force_noise_std = 0.0;    // N, >= 0: noise on the actuator force
  double filter_time_constant = 0.0;  // s, >= 0: low-pass on zs, vs, as and fa
  std::uint64_t seed = 1;          // noise generator seed
};

// Online estimate of M' (docs/model.md section 2.1): "fixed" keeps mass_estimate;
// "rls" and "nn" start from it (theta_0) and follow the force balance of the body.
enum class MassEstimatorType { kFixed, kRls, kNn };
inline constexpr int kMaxHidden = 64;  // nn_hidden upper bound: the perceptron's fixed arrays

struct MassEstimatorParams {
  MassEstimatorType type = MassEstimatorType::kFixed;
  double forgetting = 0.999;  // RLS lambda, (0, 1]
  double p0 = 1.0;            // RLS initial covariance P_0, s^4/m^2, > 0
  int hidden = 6;             // perceptron hidden units H, 1..kMaxHidden
  double rate = 0.5;          // perceptron learning rate eta, > 0
};

struct ControllerParams {
  ControllerType type = ControllerType::kPdAfc;
  double rate = 1000.0;          // Hz, > 0: sampling rate, zero-order hold
  double kp = 20000.0;           // N/m, >= 0 (assumption, hand-tuned)
  double kd = 1000.0;            // N s/m, >= 0 (assumption, hand-tuned)
  double mass_estimate = 290.0;  // M', kg, >= 0: AFC estimated mass
  double force_gain = 3e-5;      // kf, A/N, >= 0: inner force loop (assumption)
  ReferenceType reference = ReferenceType::kRoad;
  SensorParams sensor;
  MassEstimatorParams estimator;
  // The controller's model of the suspension spring and damper (ks_n, bs_n of the
  // estimators' target y = fa - ks_n d - bs_n dv): the design's [vehicle] values,
  // which a scenario of another car does not change. Not study keys: the study
  // sets them from [vehicle]; a configuration built by hand sets them itself
  // (MatchControllerModel). NaN until set: an estimator refuses to run on NaN.
  double model_spring_stiffness = std::numeric_limits<double>::quiet_NaN();  // N/m
  double model_damping = std::numeric_limits<double>::quiet_NaN();           // N s/m
};

}  // namespace afcis
