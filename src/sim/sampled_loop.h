// The sampled-data loop shared by every integrator (docs/model.md sections 2, 5, 6).
// At t_k = k / rate, k = 0..N: read the measurements of x(t_k), compute i_k
// (the mass estimator, if any, updates with sample k first), log row k, then
// integrate to t_{k+1} with i_k held. A state that turns non-finite, or
// |pl| > 10 Ps, stops the run at that sample (diverged).
// zr(t_{k+1}) comes from the stepper when it has it (the end of its last RK4
// stage), so a costly road (iso8608: 200 cosines) is not evaluated twice there.
#pragma once

#include <cmath>

#include "control/afc_controller.h"
#include "model/quarter_car.h"
#include "sim/shaped_reference.h"
#include "sim/simulation_fault.h"
#include "sim/trace.h"

namespace afcis {

struct SimulationOutcome {
  bool diverged = false;
  double divergence_time = 0.0;  // s: the sample at which the run stopped
  SimulationFault fault = SimulationFault::kNone;  // why it stopped (FaultName)
  long rows = 0;                 // rows logged
};

template <typename T>
SimulationFault CheckState(const State<T>& x, double pressure_bound) {
  using std::abs;
  using std::isfinite;
  for (const T& v : x)
    if (!isfinite(v)) return SimulationFault::kNonFiniteState;
  if (abs(x[kPl]) > T(pressure_bound)) return SimulationFault::kPressureBound;
  return SimulationFault::kNone;
}

// zr(t1) after stepper.Advance(..., t0, t1, ...).
template <typename Stepper, typename RoadT>
double RoadHeightAfterAdvance(const Stepper& stepper, const RoadT& road, double t1) {
  if constexpr (requires { stepper.EndHeight(); }) {
    return stepper.EndHeight();
  } else {
    return road.Height(t1);
  }
}

// Stepper: SimulationFault Advance(State<T>&, const T& current, double t0, double t1,
// double zr_t0), kNone on success; optionally double EndHeight(), zr(t1) of the
// last Advance. Observer: callable with const TraceRow<T>&.
template <typename T, typename RoadT, typename Stepper, typename Observer>
SimulationOutcome RunSampledLoop(const QuarterCar<T>& plant, AfcController<T>& controller,
                                 const RoadT& road, const ImpulseSequence& shaper,
                                 ReferenceType reference, double rate, long last_sample,
                                 Stepper& stepper, Observer&& observe) {
  SimulationOutcome outcome;
  const double pressure_bound = kPressureBoundFactor * plant.actuator().supply_pressure;
  State<T> x{};
  double zr = road.Height(0.0);
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) / rate;
    const ReferenceSample ref = EvaluateReference(road, shaper, reference, t);
    const T acc = plant.BodyAcceleration(x);
    const T force = plant.ActuatorForce(x);
    const T susp_defl = x[kZs] - x[kZu];
    const T current = controller.Command(
        T(ref.position), T(ref.velocity),
        Measurement<T>{x[kZs], x[kVs], acc, force, susp_defl, x[kVs] - x[kVu]});
    observe(TraceRow<T>{T(t), T(zr), x[kZs], x[kVs], x[kZu], x[kVu], x[kPl], x[kXv], acc,
                        force, current, T(ref.position), susp_defl, x[kZu] - T(zr),
                        controller.mass_estimate()});
    outcome.rows = k + 1;
    if (k == last_sample) break;
    const double t_next = static_cast<double>(k + 1) / rate;
    SimulationFault fault = stepper.Advance(x, current, t, t_next, zr);
    if (fault == SimulationFault::kNone) fault = CheckState(x, pressure_bound);
    if (fault != SimulationFault::kNone) {
      outcome.diverged = true;
      outcome.divergence_time = t_next;
      outcome.fault = fault;
      break;
    }
    zr = RoadHeightAfterAdvance(stepper, road, t_next);
  }
  return outcome;
}

}  // namespace afcis
