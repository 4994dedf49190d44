#include "tuners/hydraulic_parameters.h"

namespace afcis {

bool Fittable(FitMode mode, TraceColumn column) {
  if (mode == FitMode::kActuator)
    return column == TraceColumn::kForce || column == TraceColumn::kPressure ||
           column == TraceColumn::kSpool;
  // Not the road and reference (inputs), nor M' (the controller's own estimate).
  return column != TraceColumn::kTime && column != TraceColumn::kRoad &&
         column != TraceColumn::kReference && column != TraceColumn::kMassEstimate;
}

const char* HydraulicParameterName(HydraulicParameter p) {
  switch (p) {
    case HydraulicParameter::kAlpha:
      return "alpha";
    case HydraulicParameter::kBeta:
      return "beta";
    case HydraulicParameter::kGamma:
      return "gamma";
    case HydraulicParameter::kValveTimeConstant:
      return "valve_time_constant";
    case HydraulicParameter::kValveGain:
      break;
  }
  return "valve_gain";
}

const char* HydraulicParameterUnit(HydraulicParameter p) {
  switch (p) {
    case HydraulicParameter::kAlpha:
      return "N/m^5";
    case HydraulicParameter::kBeta:
      return "1/s";
    case HydraulicParameter::kGamma:
      return "N/(m^(5/2) kg^(1/2))";
    case HydraulicParameter::kValveTimeConstant:
      return "s";
    case HydraulicParameter::kValveGain:
      break;
  }
  return "m/A";
}

std::optional<HydraulicParameter> HydraulicParameterFromName(std::string_view name) {
  for (HydraulicParameter p : kHydraulicParameters)
    if (name == HydraulicParameterName(p)) return p;
  return std::nullopt;
}

const char* FitModeName(FitMode mode) {
  return mode == FitMode::kActuator ? "actuator" : "vehicle";
}
const char* FitLossName(FitLoss loss) {
  return loss == FitLoss::kNone ? "none" : loss == FitLoss::kHuber ? "huber" : "cauchy";
}
const char* FitJacobianName(FitJacobian jacobian) {
  return jacobian == FitJacobian::kAutodiff ? "autodiff" : "numeric";
}

std::vector<std::string_view> FittableSignals(FitMode mode) {
  std::vector<std::string_view> names;
  for (const auto& spec : kTraceSchema<double>)
    if (Fittable(mode, spec.column)) names.push_back(spec.name);
  return names;
}

}  // namespace afcis
