// Why a simulation stopped early (docs/model.md section 5): the state turned
// non-finite, the load pressure left |pl| <= kPressureBoundFactor * Ps, or
// CVODE failed; kNoDesign: the point had no valid design and was not simulated.
// Steppers and checks return kNone when all is well.
#pragma once

#include <string_view>

namespace afcis {

// |pl| beyond this many supply pressures is divergence (FaultName says "10 Ps").
inline constexpr double kPressureBoundFactor = 10.0;

enum class SimulationFault {
  kNone,
  kNonFiniteState,
  kPressureBound,
  kCvodeTooMuchWork,
  kCvodeTooMuchAccuracy,
  kCvodeErrorTestFailures,
  kCvodeConvergenceFailures,
  kCvodeLinearSetup,
  kCvodeLinearSolve,
  kCvodeRightHandSide,
  kCvodeReinit,
  kCvodeOther,
  kNoDesign,  // not simulated: a derived design value is invalid at this point
};

// The fault in words, as reports and summary.json give it ("" for kNone).
constexpr std::string_view FaultName(SimulationFault fault) {
  switch (fault) {
    case SimulationFault::kNone: return "";
    case SimulationFault::kNonFiniteState: return "non-finite state";
    case SimulationFault::kPressureBound: return "|pl| > 10 Ps";
    case SimulationFault::kCvodeTooMuchWork: return "CVODE: too much work (CV_TOO_MUCH_WORK)";
    case SimulationFault::kCvodeTooMuchAccuracy: return "CVODE: accuracy not achievable (CV_TOO_MUCH_ACC)";
    case SimulationFault::kCvodeErrorTestFailures: return "CVODE: repeated error test failures (CV_ERR_FAILURE)";
    case SimulationFault::kCvodeConvergenceFailures: return "CVODE: repeated convergence failures (CV_CONV_FAILURE)";
    case SimulationFault::kCvodeLinearSetup: return "CVODE: linear solver setup failed (CV_LSETUP_FAIL)";
    case SimulationFault::kCvodeLinearSolve: return "CVODE: linear solve failed (CV_LSOLVE_FAIL)";
    case SimulationFault::kCvodeRightHandSide: return "CVODE: right-hand side failed (CV_RHSFUNC_FAIL)";
    case SimulationFault::kCvodeReinit: return "CVODE: re-initialisation failed";
    case SimulationFault::kNoDesign: return "no valid design at this point (a derived shaper value out of range)";
    case SimulationFault::kCvodeOther: break;
  }
  return "CVODE: solver failure";
}

}  // namespace afcis
