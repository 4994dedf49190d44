// B independent RK4 simulations advanced together, for sweeps and multi-start
// tuning. One simulation is a chain of dependent RK4 stages, bound by the
// latency of its right-hand side (the sqrt in dpl/dt); B lanes side by side in
// structure-of-arrays form fill the pipeline instead, so B runs cost far less
// than B times one.
//
// Every lane performs the same IEEE operations in the same order as the scalar
// kernel (QuarterCar::Derivative, Rk4Step, AfcController::Command,
// RunSampledLoop), so each lane's rows and outcome are bit-for-bit those of
// Simulate on that lane's configuration; branches become per-lane selects
// (std::experimental::simd masks), which pick a value and never change one.
// That needs no contraction of a*b + c into an FMA in either path: the default
// build targets baseline x86-64, which has no FMA; with AFCIS_NATIVE the
// compiler contracts (GCC's C++ default is -ffp-contract=fast even with
// -std=c++20) unless -ffp-contract=off is also given.
//
// What lanes share and what they may vary:
//   shared: the road (the caller passes one Road; the lanes' road sections are
//     not read), controller.rate, simulation.duration and substeps, integrator
//     rk4, and whether the actuator is present (passive or not);
//   per lane: every vehicle, actuator and controller number, tyre contact,
//     controller type pd / pd_afc, reference type, and the impulse sequence.
// Not batched: CVODE and sensor models (noise, filter); BatchIncompatibility says
// why, and the caller runs those through Simulate.
//
// A lane whose state turns non-finite or whose |pl| exceeds 10 Ps stops at that
// sample, exactly as in the scalar kernel: its outcome records the time and
// reason, it gets no further rows, and its state is zeroed so that the dead lane
// cannot slow the others (NaN or denormal arithmetic).
//
// Keep in step with the scalar kernel: a parameter added to QuarterCar or
// AfcController must be added here too; batch_simulator_test checks every lane
// against Simulate.
#pragma once

#include <algorithm>
#include <array>
#include <experimental/simd>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>

#include "sim/rk4.h"
#include "sim/sampled_loop.h"
#include "sim/simulation_config.h"

namespace afcis {

// Lane counts the benchmarks and tests use; any B >= 1 works.
inline constexpr int kBatchLanes4 = 4;
inline constexpr int kBatchLanes8 = 8;

// Why `config` cannot run in a batch at all (nullopt: it can).
std::optional<std::string> BatchUnsupported(const SimulationConfig& config);

// Why `lane` cannot share a batch with `first` (the batch's lane 0), or nullopt.
// Includes BatchUnsupported of either. The road is not compared: the caller
// passes the road every lane runs on.
std::optional<std::string> BatchIncompatibility(const SimulationConfig& first,
                                                const SimulationConfig& lane);

namespace batch_internal {

template <int B>
using Lanes = std::experimental::fixed_size_simd<double, B>;
template <int B>
using LaneMask = typename Lanes<B>::mask_type;
template <int B>
using BatchState = std::array<Lanes<B>, kStateSize>;

// Lane l of v.
template <int B>
Lanes<B> Gather(std::span<const SimulationConfig> lanes, double (*get)(const SimulationConfig&)) {
  Lanes<B> v;
  for (int l = 0; l < B; ++l)
    v[l] = get(lanes[l < static_cast<int>(lanes.size()) ? l : 0]);
  return v;
}

// QuarterCar<double> with every parameter a lane vector.
template <int B>
class BatchPlant {
 public:
  using V = Lanes<B>;

  BatchPlant(std::span<const SimulationConfig> lanes, bool actuator_present)
      : actuator_present_(actuator_present) {
    const auto get = [&](double (*f)(const SimulationConfig&)) { return Gather<B>(lanes, f); };
    neg_ks_ = get([](const SimulationConfig& c) { return -c.vehicle.spring_stiffness; });
    bs_ = get([](const SimulationConfig& c) { return c.vehicle.damping; });
    kt_ = get([](const SimulationConfig& c) { return c.vehicle.tyre_stiffness; });
    inv_ms_ = get([](const SimulationConfig& c) { return 1.0 / c.vehicle.sprung_mass; });
    inv_mu_ = get([](const SimulationConfig& c) { return 1.0 / c.vehicle.unsprung_mass; });
    // A bilateral lane's bound is -inf: ft < -inf never holds, so it is never clipped.
    min_tyre_force_ = get([](const SimulationConfig& c) {
      return c.vehicle.tyre_contact == TyreContact::kUnilateral
                 ? -c.vehicle.StaticLoad()
                 : -std::numeric_limits<double>::infinity();
    });
    area_ = get([](const SimulationConfig& c) { return c.actuator.area; });
    supply_pressure_ = get([](const SimulationConfig& c) { return c.actuator.supply_pressure; });
    neg_beta_ = get([](const SimulationConfig& c) { return -c.actuator.beta; });
    alpha_area_ = get([](const SimulationConfig& c) { return c.actuator.alpha * c.actuator.area; });
    gamma_ = get([](const SimulationConfig& c) { return c.actuator.gamma; });
    valve_gain_ = get([](const SimulationConfig& c) { return c.actuator.valve_gain; });
    inv_tau_ = get([](const SimulationConfig& c) { return 1.0 / c.actuator.valve_time_constant; });
    pressure_bound_ =
        get([](const SimulationConfig& c) { return 10.0 * c.actuator.supply_pressure; });
  }

  V ActuatorForce(const BatchState<B>& x) const {
    return actuator_present_ ? V(area_ * x[kPl]) : V(0.0);
  }
  V SuspensionForce(const BatchState<B>& x) const {
    return neg_ks_ * (x[kZs] - x[kZu]) - bs_ * (x[kVs] - x[kVu]);
  }
  V BodyAcceleration(const BatchState<B>& x) const {
    return (SuspensionForce(x) + ActuatorForce(x)) * inv_ms_;
  }

  void Derivative(const BatchState<B>& x, const V& current, double zr, BatchState<B>& dx) const {
    namespace stdx = std::experimental;
    const V fa = ActuatorForce(x);
    const V fsd = SuspensionForce(x);
    V ft = kt_ * (V(zr) - x[kZu]);
    stdx::where(ft < min_tyre_force_, ft) = min_tyre_force_;
    dx[kZs] = x[kVs];
    dx[kVs] = (fsd + fa) * inv_ms_;
    dx[kZu] = x[kVu];
    dx[kVu] = (ft - fsd - fa) * inv_mu_;
    if (!actuator_present_) {
      dx[kPl] = V(0.0);
      dx[kXv] = V(0.0);
      return;
    }
    const V xv = x[kXv];
    const V pl = x[kPl];
    V sign(0.0);
    stdx::where(xv > 0.0, sign) = V(1.0);
    stdx::where(xv < 0.0, sign) = V(-1.0);
    const V d = supply_pressure_ - sign * pl;
    // sqrt(-d) = sqrt(|d|) for d < 0; d = 0 or NaN leaves 0, as the scalar branches do.
    const V root = stdx::sqrt(stdx::abs(d));
    V orifice(0.0);
    stdx::where(d > 0.0, orifice) = root;
    stdx::where(d < 0.0, orifice) = -root;
    dx[kPl] = neg_beta_ * pl - alpha_area_ * (x[kVs] - x[kVu]) + gamma_ * xv * orifice;
    dx[kXv] = (valve_gain_ * current - xv) * inv_tau_;
  }

  // Lanes whose state is non-finite, and lanes with |pl| > 10 Ps.
  LaneMask<B> NonFinite(const BatchState<B>& x) const {
    LaneMask<B> bad(false);
    for (const V& v : x) bad = bad || !std::experimental::isfinite(v);
    return bad;
  }
  LaneMask<B> OverPressure(const BatchState<B>& x) const {
    return std::experimental::abs(x[kPl]) > pressure_bound_;
  }

 private:
  bool actuator_present_;
  V neg_ks_, bs_, kt_, inv_ms_, inv_mu_, min_tyre_force_;
  V area_, supply_pressure_, neg_beta_, alpha_area_, gamma_, valve_gain_, inv_tau_;
  V pressure_bound_;
};

// Rk4Step on every lane.
template <int B>
void BatchRk4Step(const BatchPlant<B>& plant, BatchState<B>& x, const Lanes<B>& current,
                  double zr_start, double zr_mid, double zr_end, double h) {
  const double half_h = 0.5 * h;
  const double sixth_h = h / 6.0;
  const BatchState<B> x0 = x;
  BatchState<B> k, y, sum;
  plant.Derivative(x0, current, zr_start, k);
  for (int i = 0; i < kStateSize; ++i) {
    sum[i] = k[i];
    y[i] = x0[i] + half_h * k[i];
  }
  plant.Derivative(y, current, zr_mid, k);
  for (int i = 0; i < kStateSize; ++i) {
    sum[i] = sum[i] + 2.0 * k[i];
    y[i] = x0[i] + half_h * k[i];
  }
  plant.Derivative(y, current, zr_mid, k);
  for (int i = 0; i < kStateSize; ++i) {
    sum[i] = sum[i] + 2.0 * k[i];
    y[i] = x0[i] + h * k[i];
  }
  plant.Derivative(y, current, zr_end, k);
  for (int i = 0; i < kStateSize; ++i) x[i] = x0[i] + sixth_h * (sum[i] + k[i]);
}

// AfcController<double>::Command with ideal sensors, every gain a lane vector.
template <int B>
class BatchController {
 public:
  using V = Lanes<B>;

  explicit BatchController(std::span<const SimulationConfig> lanes) {
    const auto get = [&](double (*f)(const SimulationConfig&)) { return Gather<B>(lanes, f); };
    passive_ = lanes[0].controller.type == ControllerType::kPassive;
    kp_ = get([](const SimulationConfig& c) { return c.controller.kp; });
    kd_ = get([](const SimulationConfig& c) { return c.controller.kd; });
    mass_estimate_ = get([](const SimulationConfig& c) { return c.controller.mass_estimate; });
    force_gain_ = get([](const SimulationConfig& c) { return c.controller.force_gain; });
    current_limit_ = get([](const SimulationConfig& c) { return c.actuator.current_limit; });
    afc_ = get([](const SimulationConfig& c) {
             return c.controller.type == ControllerType::kPdAfc ? 1.0 : 0.0;
           }) == 1.0;
  }

  V Command(const V& r, const V& dr, const V& body_disp, const V& body_vel, const V& body_acc,
            const V& force) const {
    namespace stdx = std::experimental;
    if (passive_) return V(0.0);
    const V f_pd = kp_ * (r - body_disp) + kd_ * (dr - body_vel);
    V f_cmd = f_pd;
    stdx::where(afc_, f_cmd) = f_cmd + (force - mass_estimate_ * body_acc);
    V current = force_gain_ * (f_cmd - force);
    stdx::where(current > current_limit_, current) = current_limit_;
    stdx::where(current < -current_limit_, current) = -current_limit_;
    return current;
  }

 private:
  bool passive_ = false;
  V kp_, kd_, mass_estimate_, force_gain_, current_limit_;
  LaneMask<B> afc_;
};

void CheckBatch(std::span<const SimulationConfig> lanes, std::span<const ImpulseSequence> shapers,
                int capacity);

template <int B, typename RoadT, typename Observer>
std::array<SimulationOutcome, B> RunBatch(std::span<const SimulationConfig> lanes,
                                          const RoadT& road,
                                          std::span<const ImpulseSequence> shapers,
                                          Observer& observe) {
  using V = Lanes<B>;
  const int used = static_cast<int>(lanes.size());
  const SimulationConfig& first = lanes[0];
  const double rate = first.controller.rate;
  const long last_sample = first.SampleCount();
  const int substeps = first.simulation.substeps;
  const BatchPlant<B> plant(lanes, first.controller.type != ControllerType::kPassive);
  const BatchController<B> controller(lanes);

  // Lanes with the same impulse sequence and reference type share one evaluation.
  std::array<int, B> reference_source{};
  for (int l = 0; l < used; ++l) {
    reference_source[l] = l;
    for (int m = 0; m < l; ++m) {
      if (lanes[m].controller.reference == lanes[l].controller.reference &&
          shapers[m].size() == shapers[l].size() &&
          std::equal(shapers[m].begin(), shapers[m].end(), shapers[l].begin(),
                     [](const Impulse& a, const Impulse& b) {
                       return a.time == b.time && a.amplitude == b.amplitude;
                     })) {
        reference_source[l] = m;
        break;
      }
    }
  }

  std::array<SimulationOutcome, B> outcomes{};
  std::array<bool, B> alive{};
  for (int l = 0; l < used; ++l) alive[l] = true;
  int alive_count = used;

  BatchState<B> x;
  for (V& v : x) v = V(0.0);
  double zr = road.Height(0.0);
  alignas(64) std::array<double, B> ref_position{}, ref_velocity{};
  alignas(64) std::array<std::array<double, B>, kTraceColumns> columns{};
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) / rate;
    for (int l = 0; l < used; ++l) {
      if (reference_source[l] != l) {
        ref_position[l] = ref_position[reference_source[l]];
        ref_velocity[l] = ref_velocity[reference_source[l]];
        continue;
      }
      const ReferenceSample ref = EvaluateReference(road, shapers[l], lanes[l].controller.reference, t);
      ref_position[l] = ref.position;
      ref_velocity[l] = ref.velocity;
    }
    const V r(ref_position.data(), std::experimental::vector_aligned);
    const V dr(ref_velocity.data(), std::experimental::vector_aligned);
    const V acc = plant.BodyAcceleration(x);
    const V force = plant.ActuatorForce(x);
    const V current = controller.Command(r, dr, x[kZs], x[kVs], acc, force);

    const V row_values[kTraceColumns] = {
        V(t),   V(zr),   x[kZs],  x[kVs], x[kZu],           x[kVu],          x[kPl],
        x[kXv], acc,     force,   current, r,               x[kZs] - x[kZu], x[kZu] - V(zr)};
    for (int c = 0; c < kTraceColumns; ++c)
      row_values[c].copy_to(columns[c].data(), std::experimental::vector_aligned);
    for (int l = 0; l < used; ++l) {
      if (!alive[l]) continue;
      const auto col = [&](int c) { return columns[c][l]; };
      observe(l, TraceRow<double>{col(0), col(1), col(2), col(3), col(4), col(5), col(6), col(7),
                                  col(8), col(9), col(10), col(11), col(12), col(13)});
      outcomes[l].rows = k + 1;
    }
    if (k == last_sample) break;

    const double t_next = static_cast<double>(k + 1) / rate;
    const double h = (t_next - t) / substeps;
    double zr0 = zr;
    for (int j = 0; j < substeps; ++j) {
      const double ts = t + j * h;
      const double zr_mid = road.Height(ts + 0.5 * h);
      const double zr_end = road.Height(j + 1 == substeps ? t_next : ts + h);
      BatchRk4Step(plant, x, current, zr0, zr_mid, zr_end, h);
      zr0 = zr_end;
    }
    const LaneMask<B> non_finite = plant.NonFinite(x);
    const LaneMask<B> over_pressure = plant.OverPressure(x);
    if (std::experimental::any_of(non_finite || over_pressure)) {
      for (int l = 0; l < used; ++l) {
        if (!alive[l] || !(non_finite[l] || over_pressure[l])) continue;
        outcomes[l].diverged = true;
        outcomes[l].divergence_time = t_next;
        outcomes[l].reason = non_finite[l] ? "non-finite state" : "|pl| > 10 Ps";
        alive[l] = false;
        --alive_count;
      }
      for (V& v : x) std::experimental::where(non_finite || over_pressure, v) = V(0.0);
      if (alive_count == 0) break;
    }
    zr = zr0;
  }
  return outcomes;
}

}  // namespace batch_internal

// Simulates lanes[l] (1 <= lanes.size() <= B) with the impulse sequence
// shapers[l] on `road`; observe(l, const TraceRow<double>&) is called for every
// logged row of every lane still running, lanes in order within a sample.
// Throws std::invalid_argument when the lanes cannot share a batch
// (BatchIncompatibility) or the sizes do not match.
template <int B, typename Observer>
std::array<SimulationOutcome, B> SimulateBatch(std::span<const SimulationConfig> lanes,
                                               const Road& road,
                                               std::span<const ImpulseSequence> shapers,
                                               Observer&& observe) {
  batch_internal::CheckBatch(lanes, shapers, B);
  return std::visit(
      [&](const auto& r) { return batch_internal::RunBatch<B>(lanes, r, shapers, observe); },
      road);
}

}  // namespace afcis
