// The sampled-data closed loop linearised at static equilibrium (x = 0, i = 0,
// zr = 0), exact for small signals:
//   plant      dx/dt = A x + B_i i + B_r zr, with A, B_i, B_r the Jacobian of
//              QuarterCar::Derivative by forward-mode automatic differentiation
//              (ceres::Jet); there d/dxv of gamma xv sgn(D) sqrt|D| is gamma sqrt(Ps)
//              and d/dpl is 0; the unilateral tyre bound is inactive. The passive
//              car keeps the four mechanical states (its pl and xv never move).
//   hold       Phi = e^{A T}, Gamma_i = int_0^T e^{A s} ds B_i (T = 1 / rate), both
//              from one exponential of [[A, B_i], [0, 0]].
//   controller i_k = L m_k + K_r r_k + K_dr dr_k, m = [zs, vs, as, fa] = Cm x with
//              as = d(vs)/dt and fa = A pl written in x (the plant's own functions,
//              differentiated), L = kf [-kp, -kd, -afc M', afc - 1], K_r = kf kp,
//              K_dr = kf kd (afc = 1 for pd_afc, 0 for pd); the current limit inactive.
//   filter     with a sensor low-pass y_k = (1 - g) y_{k-1} + g m_k, g = 1 - e^{-T/tau_f},
//              the state is z_k = [x_k; y_{k-1}] and i_k = L y_k + ...:
//                F = [[Phi + g Gamma_i L Cm, (1 - g) Gamma_i L], [g Cm, (1 - g) I]].
//              Without one, z = x and F = Phi + Gamma_i L Cm.
// z_{k+1} = F z_k + E (K_r r_k + K_dr dr_k) + [Gamma_r zr](over the period), E = [Gamma_i; 0].
// Modes: the eigenvalues lambda of F, s = ln(lambda) / T, frequency |s| / (2 pi),
// damping -Re(s) / |s|; the loop is stable when every |lambda| < 1.
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <optional>
#include <vector>

#include "sim/simulation_config.h"

namespace afcis {

inline constexpr int kResponseOutputs = 4;

struct LinearisedLoop {
  double period = 0.0;     // T, s
  int plant_states = 0;    // 4 (passive) or 6
  Eigen::MatrixXd a;       // plant Jacobian d f / d x
  Eigen::VectorXd b_road;  // d f / d zr
  Eigen::MatrixXd closed_loop;      // F
  Eigen::VectorXd reference_input;  // E
  double k_r = 0.0;   // A/m
  double k_dr = 0.0;  // A s/m
  // Rows over z: zs, as, zs - zu, zu (the tyre deflection zu - zr adds the road's -1).
  Eigen::Matrix<double, kResponseOutputs, Eigen::Dynamic> outputs;
  Eigen::Matrix<double, kResponseOutputs, 1> road_feedthrough;  // [0, 0, 0, -1]
};

// Throws std::invalid_argument for a plant the model refuses (QuarterCar's checks).
LinearisedLoop LineariseLoop(const SimulationConfig& config);

// Gamma_r(omega) = int_0^T e^{A (T - s)} B_r e^{j omega s} ds: the road e^{j omega t}
// over one period from t_k, divided by e^{j omega t_k}; exact, from one exponential
// of the real block matrix [[A, B_r, 0], [0, 0, -omega], [0, omega, 0]] (its top-right
// columns are int e^{A (T-s)} B_r cos(omega s) ds and -int ... sin(omega s) ds).
Eigen::VectorXcd RoadInput(const LinearisedLoop& loop, double omega);

// e^M with the matrix balanced first by a diagonal similarity of powers of two
// (Osborne's iteration, undone exactly): the plant's states differ by 16 orders
// of magnitude in their units (m, Pa), which would make the scaling-and-squaring
// of an unbalanced matrix square 30 times more than it needs to.
Eigen::MatrixXd BalancedExp(const Eigen::MatrixXd& m);
// The powers of two d such that diag(d)^-1 M diag(d) has balanced row and column norms.
Eigen::VectorXd BalanceFactors(const Eigen::MatrixXd& m);

struct LoopMode {
  std::complex<double> lambda;  // eigenvalue of F; one of each conjugate pair (Im >= 0)
  std::complex<double> s;       // ln(lambda) / T, 1/s
  double frequency_hz = 0.0;    // |s| / (2 pi)
  double damping = 0.0;         // -Re(s) / |s|
  double magnitude = 0.0;       // |lambda|
  bool stable = false;          // |lambda| < 1
  // |v_zs| / (|v_zs| + |v_zu|) of the eigenvector: 1 for pure body motion, 0 for pure wheel.
  double body_share = 0.0;
};

// Sorted by frequency, then damping.
std::vector<LoopMode> ClosedLoopModes(const LinearisedLoop& loop);

// The dominant body mode: of the oscillatory (Im s > 0), stable modes in which the
// body moves more than the wheel (body_share > 0.5), the one with the largest
// body_share; nullopt when there is none.
std::optional<LoopMode> DominantBodyMode(const std::vector<LoopMode>& modes);

}  // namespace afcis
