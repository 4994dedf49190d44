// Sampled-data PD + AFC controller with an inner proportional force loop
// (docs/model.md section 2). At each sample t_k:
//   e = r - zs, de = dr - vs,  F_pd = kp e + kd de
//   Q' = fa - M' as                      (estimated disturbance, paper eq. 4)
//   M' = mass_estimate, or with an online estimator (pd_afc) its estimate after
//        this sample's update (control/mass_estimator.h)
//   F_cmd = F_pd + Q' (pd_afc) or F_pd (pd)
//   i_k = clamp(kf (F_cmd - fa), -i_max, +i_max)
// The inner loop realises the paper's weighting function W(s) (assumption).
#pragma once

#include <cmath>
#include <random>

#include "control/controller_params.h"
#include "control/mass_estimator.h"

namespace afcis {

template <typename T>
struct Measurement {
  T body_disp;  // zs, m
  T body_vel;   // vs, m/s
  T body_acc;   // as, m/s^2
  T force;      // fa, N
  T susp_defl;  // d = zs - zu, m: ride height, which the sensor model leaves ideal
  T susp_vel;   // dv = vs - vu, m/s: likewise
};

template <typename T>
class AfcController {
 public:
  AfcController(const ControllerParams& params, double current_limit)
      : params_(params),
        current_limit_(current_limit),
        estimator_(params),
        noise_(params.sensor.seed),
        filter_gain_(params.sensor.filter_time_constant > 0.0
                         ? 1.0 - std::exp(-1.0 / (params.rate *
                                                  params.sensor.filter_time_constant))
                         : 1.0) {}

  // Current command i_k (A) for the reference r, dr and the ideal measurement.
  T Command(const T& r, const T& dr, const Measurement<T>& ideal) {
    if (params_.type == ControllerType::kPassive) return T(0);
    const Measurement<T> m = Sense(ideal);
    const T f_pd = params_.kp * (r - m.body_disp) + params_.kd * (dr - m.body_vel);
    T f_cmd = f_pd;
    if (estimator_.active()) {
      const T& mass = estimator_.Update(m.body_acc, m.force, m.susp_defl, m.susp_vel);
      f_cmd += m.force - mass * m.body_acc;
    } else if (params_.type == ControllerType::kPdAfc) {
      f_cmd += m.force - params_.mass_estimate * m.body_acc;
    }
    T current = params_.force_gain * (f_cmd - m.force);
    if (current > T(current_limit_)) current = T(current_limit_);
    if (current < T(-current_limit_)) current = T(-current_limit_);
    return current;
  }

  // M' of the last command (mass_estimate without an online estimator), kg.
  T mass_estimate() const {
    return estimator_.active() ? estimator_.estimate() : T(params_.mass_estimate);
  }

 private:
  Measurement<T> Sense(const Measurement<T>& ideal) {
    const SensorParams& s = params_.sensor;
    if (s.acc_noise_std == 0.0 && s.force_noise_std == 0.0 && filter_gain_ == 1.0) return ideal;
    Measurement<T> raw = ideal;
    if (s.acc_noise_std > 0.0) raw.body_acc += s.acc_noise_std * gauss_(noise_);
    if (s.force_noise_std > 0.0) raw.force += s.force_noise_std * gauss_(noise_);
    if (!filter_started_) {
      filtered_ = raw;
      filter_started_ = true;
    } else {
      filtered_.body_disp += filter_gain_ * (raw.body_disp - filtered_.body_disp);
      filtered_.body_vel += filter_gain_ * (raw.body_vel - filtered_.body_vel);
      filtered_.body_acc += filter_gain_ * (raw.body_acc - filtered_.body_acc);
      filtered_.force += filter_gain_ * (raw.force - filtered_.force);
    }
    Measurement<T> sensed = filtered_;
    sensed.susp_defl = ideal.susp_defl;
    sensed.susp_vel = ideal.susp_vel;
    return sensed;
  }

  ControllerParams params_;
  double current_limit_;
  MassEstimator<T> estimator_;
  std::mt19937_64 noise_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double filter_gain_;
  bool filter_started_ = false;
  Measurement<T> filtered_{};
};

}  // namespace afcis
