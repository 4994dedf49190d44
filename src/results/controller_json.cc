#include "results/controller_json.h"

#include <numbers>

#include "control/input_shaper.h"
#include "control/shaper_sensitivity.h"

namespace afcis {
namespace {

using json = nlohmann::json;

const char* ControllerTypeText(ControllerType t) {
  switch (t) {
    case ControllerType::kPassive: return "passive";
    case ControllerType::kPd: return "pd";
    case ControllerType::kPdAfc: return "pd_afc";
  }
  return "?";
}

json ModeJson(const ShaperMode& mode, const ImpulseSequence& sequence) {
  json j{{"type", ShaperTypeName(mode.type)},
         {"frequency_hz", mode.frequency},
         {"damping", mode.damping}};
  if (mode.type == ShaperType::kZvdn) j["order"] = mode.order;
  if (mode.type == ShaperType::kEi) j["tolerance"] = mode.tolerance;
  j["residual_vibration"] =
      ResidualVibration(sequence, 2 * std::numbers::pi * mode.frequency, mode.damping);
  const auto band = InsensitivityBand(sequence, mode.frequency, mode.damping, kInsensitivityTolerance);
  if (band) {
    j["insensitivity_band"] = {{"tolerance", kInsensitivityTolerance},
                               {"low_hz", band->low_ratio * mode.frequency},
                               {"high_hz", band->high_ratio * mode.frequency},
                               {"low_ratio", band->low_ratio},
                               {"high_ratio", band->high_ratio},
                               {"width_ratio", band->high_ratio - band->low_ratio}};
  } else {
    j["insensitivity_band"] = nullptr;
  }
  return j;
}

}  // namespace

json ControllerJson(const SimulationConfig& config) {
  const ControllerParams& c = config.controller;
  json gains{{"type", ControllerTypeText(c.type)},
             {"rate_hz", c.rate},
             {"kp_n_per_m", c.kp},
             {"kd_n_s_per_m", c.kd},
             {"mass_estimate_kg", c.mass_estimate},
             {"force_gain_a_per_n", c.force_gain},
             {"reference", c.reference == ReferenceType::kRoad ? "road" : "zero"}};
  // The online mass estimator (mass_estimate_kg is then its start, theta_0).
  const MassEstimatorParams& e = c.estimator;
  gains["mass_estimator"] = e.type == MassEstimatorType::kFixed ? "fixed"
                            : e.type == MassEstimatorType::kRls ? "rls"
                                                                : "nn";
  if (e.type == MassEstimatorType::kRls) {
    gains["estimator_forgetting"] = e.forgetting;
    gains["estimator_p0_s4_per_m2"] = e.p0;
  } else if (e.type == MassEstimatorType::kNn) {
    gains["nn_hidden"] = e.hidden;
    gains["nn_rate"] = e.rate;
  }
  const ShaperParams& s = config.shaper;
  const ImpulseSequence sequence = DesignShaper(s);
  json impulses = json::array();
  for (const Impulse& i : sequence) impulses.push_back({{"time_s", i.time}, {"amplitude", i.amplitude}});
  json modes = json::array();
  if (s.primary.type != ShaperType::kNone) modes.push_back(ModeJson(s.primary, sequence));
  for (const ShaperMode& m : s.extra_modes)
    if (m.type != ShaperType::kNone) modes.push_back(ModeJson(m, sequence));
  json shaper{{"type", ShaperTypeName(s.primary.type)},
              {"design", s.design == ShaperDesign::kFixed ? "fixed" : "closed_loop"},
              {"impulses", impulses},
              {"modes", modes}};
  return {{"gains", gains}, {"shaper", shaper}};
}

}  // namespace afcis
