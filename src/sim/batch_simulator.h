// B independent RK4 simulations advanced together, for sweeps and multi-start
// tuning. One simulation is a chain of dependent RK4 stages, bound by the
// latency of its right-hand side (the sqrt in dpl/dt); B lanes side by side in
// structure-of-arrays form fill the pipeline instead: each value is a vector of
// W lanes (the target's widest: 2 on baseline x86-64, 4 with AVX, 8 with
// AVX-512, narrower where that leaves at least two chunks) and the B / W chunks
// of a stage are independent chains.
//
// Every lane performs the same IEEE operations in the same order as the scalar
// kernel (QuarterCar::Derivative, Rk4Step, AfcController::Command,
// RunSampledLoop), so each lane's rows and outcome are bit-for-bit those of
// Simulate on that lane's configuration; the scalar branches become per-lane
// selects, which pick a value and never change one. That needs the same
// contraction of a*b + c into FMAs in both paths, i.e. none: the default build
// targets baseline x86-64, which has no FMA; with AFCIS_NATIVE the compiler
// contracts (GCC's C++ default is -ffp-contract=fast even with -std=c++20)
// unless -ffp-contract=off is also given.
//
// What lanes share and what they may vary:
//   shared: the road (the caller passes one Road; the lanes' road sections are
//     not read), controller.rate, simulation.duration and substeps, integrator
//     rk4, and whether the actuator is present (passive or not);
//   per lane: every vehicle, actuator and controller number, tyre contact,
//     controller type pd / pd_afc, reference type, the mass estimator and the
//     impulse sequence. The RLS estimator (control/mass_estimator.h) runs on the
//     chunk's lanes as vectors, with the dead band and the clamp as selects; the
//     perceptron of a lane is the scalar MassEstimator<double> itself, updated
//     once per sample on that lane's measurements (its tanh are scalar calls).
// Not batched: CVODE and sensor models (noise, filter); BatchIncompatibility says
// why, and the caller runs those through Simulate.
//
// A lane whose state turns non-finite or whose |pl| exceeds 10 Ps stops at that
// sample, exactly as in the scalar kernel: its outcome records the time and
// reason, it gets no further rows, and its state is zeroed so that the dead lane
// computes on ordinary numbers, never on NaN or denormals.
//
// Keep in step with the scalar kernel: a parameter added to QuarterCar or
// AfcController must be added here too; batch_simulator_test checks every lane
// against Simulate.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>

#include "control/mass_estimator.h"
#include "sim/rk4.h"
#include "sim/sampled_loop.h"
#include "sim/simulation_config.h"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace afcis {

// Lane counts the benchmarks and tests use; B may be any multiple of 2.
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

// The widest double vector of the target: 8 lanes with AVX-512, 4 with AVX,
// otherwise 2 (SSE2 is baseline x86-64; elsewhere the compiler splits it).
#if defined(__AVX512F__)
inline constexpr int kNativeLanes = 8;
#elif defined(__AVX__)
inline constexpr int kNativeLanes = 4;
#else
inline constexpr int kNativeLanes = 2;
#endif

// W lanes of double (GCC/Clang vector extension: +, -, *, comparisons and ?:
// act lane by lane with the scalar IEEE semantics) and the comparison result.
template <int W>
struct VectorTypes;
template <>
struct VectorTypes<2> {
  typedef double Value __attribute__((vector_size(16)));
  typedef std::int64_t Mask __attribute__((vector_size(16)));
};
template <>
struct VectorTypes<4> {
  typedef double Value __attribute__((vector_size(32)));
  typedef std::int64_t Mask __attribute__((vector_size(32)));
};
template <>
struct VectorTypes<8> {
  typedef double Value __attribute__((vector_size(64)));
  typedef std::int64_t Mask __attribute__((vector_size(64)));
};
template <int W>
using Vec = typename VectorTypes<W>::Value;
template <int W>
using Mask = typename VectorTypes<W>::Mask;
template <int W>
using ChunkState = std::array<Vec<W>, kStateSize>;

template <int W>
Vec<W> Splat(double value) {
  Vec<W> v{};
  for (int l = 0; l < W; ++l) v[l] = value;
  return v;
}

// |v| by clearing the sign bit, as std::abs.
template <int W>
Vec<W> Abs(Vec<W> v) {
  return (Vec<W>)((Mask<W>)v & std::numeric_limits<std::int64_t>::max());
}

// Correctly rounded per lane, as std::sqrt; the intrinsics avoid the errno
// check that keeps the compiler from vectorising std::sqrt.
template <int W>
Vec<W> Sqrt(Vec<W> v) {
#if defined(__AVX512F__)
  if constexpr (W == 8) return std::bit_cast<Vec<W>>(_mm512_sqrt_pd(std::bit_cast<__m512d>(v)));
#endif
#if defined(__AVX__)
  if constexpr (W == 4) return std::bit_cast<Vec<W>>(_mm256_sqrt_pd(std::bit_cast<__m256d>(v)));
#endif
#if defined(__SSE2__)
  if constexpr (W == 2) return std::bit_cast<Vec<W>>(_mm_sqrt_pd(std::bit_cast<__m128d>(v)));
#endif
  Vec<W> r{};
  for (int l = 0; l < W; ++l) r[l] = std::sqrt(v[l]);
  return r;
}

template <int W>
bool AnyLane(Mask<W> m) {
  for (int l = 0; l < W; ++l)
    if (m[l]) return true;
  return false;
}

// QuarterCar<double> parameters of W lanes (negations and reciprocals as the
// scalar kernel forms them).
template <int W>
struct ChunkPlant {
  Vec<W> neg_ks, bs, kt, inv_ms, inv_mu, min_tyre_force;
  Vec<W> area, supply_pressure, neg_beta, alpha_area, gamma, valve_gain, inv_tau;
  Vec<W> pressure_bound;
};

// AfcController<double> settings of W lanes (ideal sensors).
template <int W>
struct ChunkController {
  Vec<W> kp, kd, mass_estimate, force_gain, current_limit;
  Mask<W> afc;
};

// MassEstimator<double>'s RLS on W lanes; lanes without RLS (off) hold benign
// values that the selects never pick.
template <int W>
struct ChunkRls {
  Mask<W> on;
  Vec<W> theta, p, lower, upper, lambda, ks, bs;
};

template <int W>
ChunkRls<W> MakeChunkRls(std::span<const SimulationConfig> lanes, int first_lane) {
  ChunkRls<W> e{};
  for (int l = 0; l < W; ++l) {
    const int lane = first_lane + l;
    const ControllerParams* c =
        lane < static_cast<int>(lanes.size()) ? &lanes[lane].controller : nullptr;
    const bool on = c != nullptr && c->type == ControllerType::kPdAfc &&
                    c->estimator.type == MassEstimatorType::kRls;
    if (on) CheckMassEstimator(*c);
    e.on[l] = on ? -1 : 0;
    e.theta[l] = on ? c->mass_estimate : 0.0;
    e.p[l] = on ? c->estimator.p0 : 1.0;
    e.lower[l] = on ? c->mass_estimate / 4.0 : 0.0;
    e.upper[l] = on ? 4.0 * c->mass_estimate : 0.0;
    e.lambda[l] = on ? c->estimator.forgetting : 1.0;
    e.ks[l] = on ? c->model_spring_stiffness : 0.0;
    e.bs[l] = on ? c->model_damping : 0.0;
  }
  return e;
}

// MassEstimator::Update of the RLS lanes that are outside the dead band.
template <int W>
void UpdateRls(ChunkRls<W>& e, const Vec<W>& phi, const Vec<W>& fa, const Vec<W>& d,
               const Vec<W>& dv) {
  const Mask<W> informative = e.on & (Abs<W>(phi) >= kEstimatorDeadBand);
  if (!AnyLane<W>(informative)) return;
  const Vec<W> y = fa - e.ks * d - e.bs * dv;
  const Vec<W> k = e.p * phi / (e.lambda + phi * phi * e.p);
  Vec<W> theta = e.theta + k * (y - phi * e.theta);
  theta = theta < e.lower ? e.lower : theta;
  theta = theta > e.upper ? e.upper : theta;
  e.theta = informative ? theta : e.theta;
  e.p = informative ? (e.p - k * phi * e.p) / e.lambda : e.p;
}

// The chunk's M' at this sample: its RLS lanes as vectors, then its perceptron
// lanes (nn[l], alive[l]: the chunk's own) one by one.
template <int W>
void UpdateMassEstimates(ChunkRls<W>& rls, bool any_rls, MassEstimator<double>* nn, bool any_nn,
                         const bool* alive, const ChunkState<W>& x, const Vec<W>& acc,
                         const Vec<W>& force, const Vec<W>& susp_defl, ChunkController<W>& k) {
  if (!any_rls && !any_nn) return;
  const Vec<W> susp_vel = x[kVs] - x[kVu];
  if (any_rls) {
    UpdateRls<W>(rls, acc, force, susp_defl, susp_vel);
    k.mass_estimate = rls.on ? rls.theta : k.mass_estimate;
  }
  for (int l = 0; l < W && any_nn; ++l)
    if (alive[l] && nn[l].active())
      k.mass_estimate[l] = nn[l].Update(acc[l], force[l], susp_defl[l], susp_vel[l]);
}

template <int W>
ChunkPlant<W> MakeChunkPlant(std::span<const SimulationConfig> lanes, int first_lane) {
  ChunkPlant<W> p;
  for (int l = 0; l < W; ++l) {
    const int source = first_lane + l < static_cast<int>(lanes.size()) ? first_lane + l : 0;
    const VehicleParams& v = lanes[source].vehicle;
    const ActuatorParams<double>& a = lanes[source].actuator;
    p.neg_ks[l] = -v.spring_stiffness;
    p.bs[l] = v.damping;
    p.kt[l] = v.tyre_stiffness;
    p.inv_ms[l] = 1.0 / v.sprung_mass;
    p.inv_mu[l] = 1.0 / v.unsprung_mass;
    // Bilateral: -inf, so ft < bound never holds and ft is never clipped.
    p.min_tyre_force[l] = v.tyre_contact == TyreContact::kUnilateral
                              ? -v.StaticLoad()
                              : -std::numeric_limits<double>::infinity();
    p.area[l] = a.area;
    p.supply_pressure[l] = a.supply_pressure;
    p.neg_beta[l] = -a.beta;
    p.alpha_area[l] = a.alpha * a.area;
    p.gamma[l] = a.gamma;
    p.valve_gain[l] = a.valve_gain;
    p.inv_tau[l] = 1.0 / a.valve_time_constant;
    p.pressure_bound[l] = kPressureBoundFactor * a.supply_pressure;
  }
  return p;
}

template <int W>
ChunkController<W> MakeChunkController(std::span<const SimulationConfig> lanes, int first_lane) {
  ChunkController<W> k;
  for (int l = 0; l < W; ++l) {
    const int source = first_lane + l < static_cast<int>(lanes.size()) ? first_lane + l : 0;
    const ControllerParams& c = lanes[source].controller;
    k.kp[l] = c.kp;
    k.kd[l] = c.kd;
    k.mass_estimate[l] = c.mass_estimate;
    k.force_gain[l] = c.force_gain;
    k.current_limit[l] = lanes[source].actuator.current_limit;
    k.afc[l] = c.type == ControllerType::kPdAfc ? -1 : 0;
  }
  return k;
}

template <int W>
Vec<W> ActuatorForce(const ChunkPlant<W>& p, bool present, const ChunkState<W>& x) {
  return present ? p.area * x[kPl] : Vec<W>{};
}
template <int W>
Vec<W> SuspensionForce(const ChunkPlant<W>& p, const ChunkState<W>& x) {
  return p.neg_ks * (x[kZs] - x[kZu]) - p.bs * (x[kVs] - x[kVu]);
}
template <int W>
Vec<W> BodyAcceleration(const ChunkPlant<W>& p, bool present, const ChunkState<W>& x) {
  return (SuspensionForce(p, x) + ActuatorForce(p, present, x)) * p.inv_ms;
}

// QuarterCar::Derivative; its branches become selects. Always inlined: a call
// per chunk and stage moves every operand through memory (about 25 % slower).
template <int W>
[[gnu::always_inline]] inline void Derivative(const ChunkPlant<W>& p, bool present,
                                              const ChunkState<W>& x, const Vec<W>& current,
                                              double zr, ChunkState<W>& dx) {
  const Vec<W> zero{};
  const Vec<W> fa = ActuatorForce(p, present, x);
  const Vec<W> fsd = SuspensionForce(p, x);
  Vec<W> ft = p.kt * (zr - x[kZu]);
  ft = ft < p.min_tyre_force ? p.min_tyre_force : ft;
  dx[kZs] = x[kVs];
  dx[kVs] = (fsd + fa) * p.inv_ms;
  dx[kZu] = x[kVu];
  dx[kVu] = (ft - fsd - fa) * p.inv_mu;
  if (!present) {
    dx[kPl] = zero;
    dx[kXv] = zero;
    return;
  }
  const Vec<W> xv = x[kXv];
  const Vec<W> pl = x[kPl];
  const Vec<W> sign = xv > 0.0 ? Splat<W>(1.0) : (xv < 0.0 ? Splat<W>(-1.0) : zero);
  const Vec<W> d = p.supply_pressure - sign * pl;
  // sqrt(-d) = sqrt(|d|) for d < 0; d = 0 or NaN gives 0, as the scalar branches do.
  const Vec<W> root = Sqrt<W>(Abs<W>(d));
  const Vec<W> orifice = d > 0.0 ? root : (d < 0.0 ? -root : zero);
  dx[kPl] = p.neg_beta * pl - p.alpha_area * (x[kVs] - x[kVu]) + p.gamma * xv * orifice;
  dx[kXv] = (p.valve_gain * current - xv) * p.inv_tau;
}

// AfcController::Command with ideal sensors, for active lanes.
template <int W>
Vec<W> Command(const ChunkController<W>& k, const Vec<W>& r, const Vec<W>& dr,
               const Vec<W>& body_disp, const Vec<W>& body_vel, const Vec<W>& body_acc,
               const Vec<W>& force) {
  const Vec<W> f_pd = k.kp * (r - body_disp) + k.kd * (dr - body_vel);
  const Vec<W> f_cmd = k.afc ? f_pd + (force - k.mass_estimate * body_acc) : f_pd;
  Vec<W> current = k.force_gain * (f_cmd - force);
  current = current > k.current_limit ? k.current_limit : current;
  current = current < -k.current_limit ? -k.current_limit : current;
  return current;
}

// Lanes with a non-finite state component (x - x is 0 exactly when x is finite),
// and lanes with |pl| above 10 Ps.
template <int W>
Mask<W> NonFinite(const ChunkState<W>& x) {
  Mask<W> bad{};
  for (const Vec<W>& v : x) bad |= (v - v) != 0.0;
  return bad;
}
template <int W>
Mask<W> OverPressure(const ChunkPlant<W>& p, const ChunkState<W>& x) {
  return Abs<W>(x[kPl]) > p.pressure_bound;
}

// Rk4Step on C chunks of W lanes. Each stage runs over every chunk before the
// next stage, so the chunks' independent chains overlap in the pipeline.
template <int W, int C>
void BatchRk4Step(const std::array<ChunkPlant<W>, C>& plant, bool present,
                  std::array<ChunkState<W>, C>& x, const std::array<Vec<W>, C>& current,
                  double zr_start, double zr_mid, double zr_end, double h) {
  const double half_h = 0.5 * h;
  const double sixth_h = h / 6.0;
  const std::array<ChunkState<W>, C>& x0 = x;  // read until the last update
  std::array<ChunkState<W>, C> k, y, sum;
  for (int c = 0; c < C; ++c) {
    Derivative(plant[c], present, x0[c], current[c], zr_start, k[c]);
    for (int i = 0; i < kStateSize; ++i) {
      sum[c][i] = k[c][i];
      y[c][i] = x0[c][i] + half_h * k[c][i];
    }
  }
  for (int c = 0; c < C; ++c) {
    Derivative(plant[c], present, y[c], current[c], zr_mid, k[c]);
    for (int i = 0; i < kStateSize; ++i) {
      sum[c][i] = sum[c][i] + 2.0 * k[c][i];
      y[c][i] = x0[c][i] + half_h * k[c][i];
    }
  }
  for (int c = 0; c < C; ++c) {
    Derivative(plant[c], present, y[c], current[c], zr_mid, k[c]);
    for (int i = 0; i < kStateSize; ++i) {
      sum[c][i] = sum[c][i] + 2.0 * k[c][i];
      y[c][i] = x0[c][i] + h * k[c][i];
    }
  }
  for (int c = 0; c < C; ++c) {
    Derivative(plant[c], present, y[c], current[c], zr_end, k[c]);
    for (int i = 0; i < kStateSize; ++i) x[c][i] = x0[c][i] + sixth_h * (sum[c][i] + k[c][i]);
  }
}

void CheckBatch(std::span<const SimulationConfig> lanes, std::span<const ImpulseSequence> shapers,
                int capacity);

// Lanes with the same reference type and impulse sequence share one evaluation:
// source[l] is the first such lane.
template <int B>
std::array<int, B> ReferenceSources(std::span<const SimulationConfig> lanes,
                                    std::span<const ImpulseSequence> shapers) {
  std::array<int, B> source{};
  for (int l = 0; l < static_cast<int>(lanes.size()); ++l) {
    source[l] = l;
    for (int m = 0; m < l; ++m) {
      const bool same = lanes[m].controller.reference == lanes[l].controller.reference &&
                        std::equal(shapers[m].begin(), shapers[m].end(), shapers[l].begin(),
                                   shapers[l].end(), [](const Impulse& a, const Impulse& b) {
                                     return a.time == b.time && a.amplitude == b.amplitude;
                                   });
      if (same) {
        source[l] = m;
        break;
      }
    }
  }
  return source;
}

// Chunk width: the native width, but at least two chunks where B allows, so
// that two independent chains overlap (one chain would be latency-bound again).
template <int B>
constexpr int ChunkWidth() {
  int w = kNativeLanes;
  while (w > 2 && (B % w != 0 || B / w < 2)) w /= 2;
  return w;
}

// RunSampledLoop with an Rk4Stepper, B lanes in C chunks of W.
template <int B, typename RoadT, typename Observer>
std::array<SimulationOutcome, B> RunBatch(std::span<const SimulationConfig> lanes,
                                          const RoadT& road,
                                          std::span<const ImpulseSequence> shapers,
                                          Observer& observe) {
  constexpr int W = ChunkWidth<B>();
  constexpr int C = B / W;
  static_assert(B >= 2 && C * W == B, "B: a multiple of 2 lanes");
  const int used = static_cast<int>(lanes.size());
  const SimulationConfig& first = lanes[0];
  const double rate = first.controller.rate;
  const long last_sample = first.SampleCount();
  const int substeps = first.simulation.substeps;
  const bool present = first.controller.type != ControllerType::kPassive;
  std::array<ChunkPlant<W>, C> plant;
  std::array<ChunkController<W>, C> controller;
  for (int c = 0; c < C; ++c) {
    plant[c] = MakeChunkPlant<W>(lanes, c * W);
    controller[c] = MakeChunkController<W>(lanes, c * W);
  }
  std::array<ChunkRls<W>, C> rls;
  std::array<bool, C> chunk_rls{}, chunk_nn{};
  std::array<MassEstimator<double>, B> nn;  // the perceptron lanes' own estimators
  for (int c = 0; c < C; ++c) {
    rls[c] = MakeChunkRls<W>(lanes, c * W);
    chunk_rls[c] = AnyLane<W>(rls[c].on);
  }
  for (int l = 0; l < used; ++l) {
    if (lanes[l].controller.estimator.type != MassEstimatorType::kNn) continue;
    nn[l] = MassEstimator<double>(lanes[l].controller);
    if (nn[l].active()) chunk_nn[l / W] = true;
  }
  const std::array<int, B> reference_source = ReferenceSources<B>(lanes, shapers);

  std::array<SimulationOutcome, B> outcomes{};
  std::array<bool, B> alive{};
  for (int l = 0; l < used; ++l) alive[l] = true;
  int alive_count = used;

  std::array<ChunkState<W>, C> x{};
  std::array<Vec<W>, C> current{};
  std::array<double, B> ref_position{}, ref_velocity{};
  double zr = road.Height(0.0);
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) / rate;
    for (int l = 0; l < used; ++l) {
      const int s = reference_source[l];
      if (s == l) {
        const ReferenceSample ref =
            EvaluateReference(road, shapers[l], lanes[l].controller.reference, t);
        ref_position[l] = ref.position;
        ref_velocity[l] = ref.velocity;
      } else {
        ref_position[l] = ref_position[s];
        ref_velocity[l] = ref_velocity[s];
      }
    }
    for (int c = 0; c < C; ++c) {
      Vec<W> r{}, dr{};
      for (int l = 0; l < W; ++l) {
        r[l] = ref_position[c * W + l];
        dr[l] = ref_velocity[c * W + l];
      }
      const ChunkState<W>& xc = x[c];
      const Vec<W> acc = BodyAcceleration(plant[c], present, xc);
      const Vec<W> force = ActuatorForce(plant[c], present, xc);
      const Vec<W> susp_defl = xc[kZs] - xc[kZu];
      UpdateMassEstimates<W>(rls[c], chunk_rls[c], &nn[c * W], chunk_nn[c], &alive[c * W], xc, acc,
                             force, susp_defl, controller[c]);
      current[c] = present ? Command(controller[c], r, dr, xc[kZs], xc[kVs], acc, force) : Vec<W>{};
      const Vec<W> tyre_defl = xc[kZu] - zr;
      for (int l = 0; l < W; ++l) {
        const int lane = c * W + l;
        if (!alive[lane]) continue;
        observe(lane, TraceRow<double>{t, zr, xc[kZs][l], xc[kVs][l], xc[kZu][l], xc[kVu][l],
                                       xc[kPl][l], xc[kXv][l], acc[l], force[l], current[c][l],
                                       r[l], susp_defl[l], tyre_defl[l],
                                       controller[c].mass_estimate[l]});
        outcomes[lane].rows = k + 1;
      }
    }
    if (k == last_sample) break;

    const double t_next = static_cast<double>(k + 1) / rate;
    const double h = (t_next - t) / substeps;
    double zr0 = zr;
    for (int j = 0; j < substeps; ++j) {
      const double ts = t + j * h;
      const double zr_mid = road.Height(ts + 0.5 * h);
      const double zr_end = road.Height(j + 1 == substeps ? t_next : ts + h);
      BatchRk4Step<W, C>(plant, present, x, current, zr0, zr_mid, zr_end, h);
      zr0 = zr_end;
    }
    for (int c = 0; c < C; ++c) {
      const Mask<W> non_finite = NonFinite<W>(x[c]);
      const Mask<W> stopped = non_finite | OverPressure<W>(plant[c], x[c]);
      if (!AnyLane<W>(stopped)) continue;
      for (int l = 0; l < W; ++l) {
        const int lane = c * W + l;
        if (!stopped[l] || !alive[lane]) continue;
        outcomes[lane].diverged = true;
        outcomes[lane].divergence_time = t_next;
        outcomes[lane].fault =
            non_finite[l] ? SimulationFault::kNonFiniteState : SimulationFault::kPressureBound;
        alive[lane] = false;
        --alive_count;
      }
      for (Vec<W>& v : x[c]) v = stopped ? Vec<W>{} : v;
    }
    if (alive_count == 0) break;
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
      [&](const auto& r) { return batch_internal::RunBatch<B>(lanes, r, shapers, observe); }, road);
}

}  // namespace afcis
