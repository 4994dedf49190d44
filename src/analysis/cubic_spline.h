// Interpolating cubic spline with not-a-knot end conditions, for measured
// inputs that a fit evaluates between samples (the piston velocity of an
// actuator-mode fit). On [x_i, x_i+1], h_i = x_i+1 - x_i, with M_i = S''(x_i):
//   S(x) = M_i (x_i+1 - x)^3 / (6 h_i) + M_i+1 (x - x_i)^3 / (6 h_i)
//        + (y_i / h_i - M_i h_i / 6) (x_i+1 - x) + (y_i+1 / h_i - M_i+1 h_i / 6) (x - x_i),
//   h_i-1 M_i-1 + 2 (h_i-1 + h_i) M_i + h_i M_i+1 = 6 ((y_i+1 - y_i)/h_i - (y_i - y_i-1)/h_i-1),
// and S''' continuous at x_1 and x_n-2 (not-a-knot), so that the spline of
// samples of any cubic polynomial is that polynomial: interpolation error
// O(h^4) up to the ends (a natural spline, S'' = 0 at the ends, is only O(h^2) there).
#pragma once

#include <cstddef>
#include <vector>

namespace afcis {

class CubicSpline {
 public:
  // x strictly increasing, x.size() == y.size() >= 4; throws std::invalid_argument.
  CubicSpline(std::vector<double> x, std::vector<double> y);

  // S(t); outside [x_0, x_n-1] the end cubics are extended.
  double operator()(double t) const;
  // S'(t).
  double Derivative(double t) const;

  std::size_t size() const { return x_.size(); }

 private:
  std::size_t Interval(double t) const;

  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> m_;  // second derivatives at the knots
};

}  // namespace afcis
