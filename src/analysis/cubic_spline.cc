#include "analysis/cubic_spline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace afcis {

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n != y_.size())
    throw std::invalid_argument("CubicSpline: " + std::to_string(n) + " abscissae but " +
                                std::to_string(y_.size()) + " values");
  if (n < 4)
    throw std::invalid_argument("CubicSpline: " + std::to_string(n) +
                                " points: a not-a-knot spline needs at least 4");
  std::vector<double> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    if (!(h[i] > 0.0) || !std::isfinite(h[i]))
      throw std::invalid_argument("CubicSpline: abscissae must be finite and strictly increasing");
  }
  // Tridiagonal system in M_1..M_n-2 (row r is knot r + 1), the end rows with
  // the not-a-knot relations M_0 = (1 + h0/h1) M_1 - (h0/h1) M_2 and its mirror
  // substituted; then the Thomas algorithm (the reduced rows stay diagonally dominant).
  const std::size_t rows = n - 2;
  std::vector<double> a(rows), b(rows), c(rows), d(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t i = r + 1;
    a[r] = h[i - 1];
    b[r] = 2.0 * (h[i - 1] + h[i]);
    c[r] = h[i];
    d[r] = 6.0 * ((y_[i + 1] - y_[i]) / h[i] - (y_[i] - y_[i - 1]) / h[i - 1]);
  }
  const double lq = h[0] / h[1];
  b[0] += h[0] * (1.0 + lq);
  c[0] -= h[0] * lq;
  const double rq = h[n - 2] / h[n - 3];
  b[rows - 1] += h[n - 2] * (1.0 + rq);
  a[rows - 1] -= h[n - 2] * rq;
  for (std::size_t r = 1; r < rows; ++r) {
    const double w = a[r] / b[r - 1];
    b[r] -= w * c[r - 1];
    d[r] -= w * d[r - 1];
  }
  m_.assign(n, 0.0);
  m_[rows] = d[rows - 1] / b[rows - 1];
  for (std::size_t r = rows - 1; r-- > 0;) m_[r + 1] = (d[r] - c[r] * m_[r + 2]) / b[r];
  m_[0] = (1.0 + lq) * m_[1] - lq * m_[2];
  m_[n - 1] = (1.0 + rq) * m_[n - 2] - rq * m_[n - 3];
}

std::size_t CubicSpline::Interval(double t) const {
  const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, t);
  return static_cast<std::size_t>(it - x_.begin()) - 1;
}

double CubicSpline::operator()(double t) const {
  const std::size_t i = Interval(t);
  const double h = x_[i + 1] - x_[i];
  const double p = x_[i + 1] - t;
  const double q = t - x_[i];
  return (m_[i] * p * p * p + m_[i + 1] * q * q * q) / (6.0 * h) +
         (y_[i] / h - m_[i] * h / 6.0) * p + (y_[i + 1] / h - m_[i + 1] * h / 6.0) * q;
}

double CubicSpline::Derivative(double t) const {
  const std::size_t i = Interval(t);
  const double h = x_[i + 1] - x_[i];
  const double p = x_[i + 1] - t;
  const double q = t - x_[i];
  return (m_[i + 1] * q * q - m_[i] * p * p) / (2.0 * h) + (y_[i + 1] - y_[i]) / h -
         (m_[i + 1] - m_[i]) * h / 6.0;
}

}  // namespace afcis
