#include "control/mass_estimator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace afcis {
namespace {

void Require(bool ok, const char* what, double value, const char* rule) {
  if (!ok)
    throw std::invalid_argument(std::string("mass estimator: ") + what + " = " +
                                std::to_string(value) + ": must be " + rule);
}

}  // namespace

void CheckMassEstimator(const ControllerParams& p) {
  const MassEstimatorParams& e = p.estimator;
  Require(std::isfinite(p.mass_estimate) && p.mass_estimate > 0,
          "controller.mass_estimate (theta_0, kg)", p.mass_estimate, "finite and > 0");
  Require(std::isfinite(p.model_spring_stiffness) && p.model_spring_stiffness > 0,
          "controller.model_spring_stiffness (ks_n, N/m)", p.model_spring_stiffness,
          "finite and > 0: the controller's model of the spring, set from vehicle.spring_stiffness "
          "(MatchControllerModel)");
  Require(std::isfinite(p.model_damping) && p.model_damping >= 0,
          "controller.model_damping (bs_n, N s/m)", p.model_damping,
          "finite and >= 0: the controller's model of the damper, set from vehicle.damping "
          "(MatchControllerModel)");
  if (e.type == MassEstimatorType::kRls) {
    Require(e.forgetting > 0 && e.forgetting <= 1, "controller.estimator_forgetting", e.forgetting,
            "in (0, 1]");
    Require(std::isfinite(e.p0) && e.p0 > 0, "controller.estimator_p0 (s^4/m^2)", e.p0,
            "finite and > 0");
  } else if (e.type == MassEstimatorType::kNn) {
    Require(e.hidden >= 1 && e.hidden <= kMaxHidden, "controller.nn_hidden", e.hidden, "in [1, 64]");
    Require(std::isfinite(e.rate) && e.rate > 0, "controller.nn_rate", e.rate, "finite and > 0");
  }
}

}  // namespace afcis
