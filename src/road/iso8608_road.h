// Random road of ISO 8608 class A-H as a sum of sinusoids (docs/model.md section 4):
//   zr(x) = sum_i a_i cos(2 pi n_i x + phi_i),  x = v t,
//   a_i = sqrt(2 * integral of Gd over band i)                  (area-preserving)
//       = sqrt(2 Gd(n0) n0^2 (1/n_i,low - 1/n_i,high)),
//   Gd(n) = Gd(n0) (n / n0)^-2,  n0 = 0.1 cycle/m,
// n_i the centres of `count` equal bands over [band_low, band_high], phases
// uniform on [0, 2 pi) from a seeded 64-bit Mersenne Twister (53-bit mantissa).
// The profile's variance sum_i a_i^2 / 2 is then exactly the integral of Gd over
// [band_low, band_high] (the midpoint amplitudes sqrt(2 Gd(n_i) dn) gave 0.90 of
// it with 200 bands: Gd is steep at the low end).
//
// Evaluated without a cosine per term: the temporal frequencies omega_i =
// 2 pi n_i v = omega_0 + i d_omega are equally spaced, so with q = e^{i d_omega t}
//   zr(t)  =  Re( e^{i omega_0 t} sum_i c_i q^i ),  c_i = a_i e^{i phi_i},
//   zr'(t) = -Im( e^{i omega_0 t} sum_i omega_i c_i q^i ),
//   zr''(t) = -Re( e^{i omega_0 t} sum_i omega_i^2 c_i q^i ),
// polynomials in q evaluated by Horner's rule in four interleaved chains (in
// q^4): two sincos and about 8 flops per term instead of a cos (or sin) per term.
// |q| = 1, so the rounding error stays near count * eps * sum_i a_i (tested
// against the direct sum).
//
// The road starts from rest: the sum z_iso is faded in over fade_in = T_f seconds,
//   zr = w z_iso,  zr' = w z_iso' + w' z_iso,  zr'' = w z_iso'' + 2 w' z_iso' + w'' z_iso,
//   w = (1 - cos(pi t / T_f)) / 2 for 0 <= t < T_f, 0 before, 1 after,
// so zr(0) = zr'(0) = 0 and w is C1 at both ends (w' = 0 there). Without it
// the road starts with a step of z_iso(0), centimetres on class C or rougher,
// that the tyre load and contact metrics then report. T_f = 0: z_iso as it is.
#pragma once

#include <cstdint>
#include <vector>

namespace afcis {

struct Iso8608Params {
  char road_class = 'C';    // 'A'..'H'
  double speed = 20.0;      // m/s, > 0
  double band_low = 0.011;  // cycle/m, > 0
  double band_high = 2.83;  // cycle/m, > band_low
  int count = 200;          // sinusoids, 1..100000
  std::uint64_t seed = 1;
  double fade_in = 1.0;     // s, >= 0: T_f of the fade-in from rest (0: none)
  bool operator==(const Iso8608Params&) const = default;
};

// Gd(n0) for a class letter, m^3 (the geometric mean of ISO 8608's class range).
double Iso8608ReferenceDensity(char road_class);

// Integral of Gd(n) = Gd(n0) (n0/n)^2 over [n_low, n_high] (cycle/m), m^2.
double Iso8608BandIntegral(char road_class, double n_low, double n_high);

class Iso8608Road {
 public:
  explicit Iso8608Road(const Iso8608Params& p);
  double Height(double t) const;
  double Slope(double t) const;
  // zr''(t), m/s^2 (for the stage-grid table's interpolation of the slope).
  double Curvature(double t) const;

  // The terms, for tests: amplitude a_i (m), omega_i (rad/s), phi_i (rad).
  const std::vector<double>& amplitudes() const { return amplitude_; }
  const std::vector<double>& omegas() const { return omega_; }
  const std::vector<double>& phases() const { return phase_; }

 private:
  // The un-faded sum z_iso and its derivatives at t.
  double SumHeight(double t) const;
  double SumSlope(double t) const;
  double SumCurvature(double t) const;
  // Whether t is before the fade's end (w < 1), and w, w', w'' for 0 < t < T_f.
  bool Fading(double t) const { return fade_in_ > 0.0 && t < fade_in_; }
  struct Fade {
    double w, dw, ddw;  // -, 1/s, 1/s^2
  };
  Fade FadeAt(double t) const;

  // Re and Im of e^{i omega_0 t} sum_i coef_i q^i.
  void Sum(const std::vector<double>& coef_re, const std::vector<double>& coef_im, double t, double& re,
           double& im) const;

  std::vector<double> amplitude_, omega_, phase_;
  double omega0_ = 0, domega_ = 0;   // rad/s
  double fade_in_ = 0;               // s
  std::vector<double> c_re_, c_im_;  // a_i e^{i phi_i}, m
  std::vector<double> d_re_, d_im_;  // omega_i a_i e^{i phi_i}, m/s
  std::vector<double> e_re_, e_im_;  // omega_i^2 a_i e^{i phi_i}, m/s^2
};

}  // namespace afcis
