#include "tuners/pareto_front.h"

#include <pagmo/utils/hypervolume.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace afcis {
namespace {

void CheckDimension(std::size_t k) {
  if (k != 2 && k != 3)
    throw std::invalid_argument("pareto front: " + std::to_string(k) + " objectives; 2 or 3 expected");
}

}  // namespace

bool Dominates(std::span<const double> a, std::span<const double> b) {
  bool better = false;
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (a[j] > b[j]) return false;
    better = better || a[j] < b[j];
  }
  return better;
}

std::vector<std::size_t> NonDominated(const std::vector<std::vector<double>>& points) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool kept = true;
    for (std::size_t j = 0; j < points.size() && kept; ++j)
      kept = j == i || !(Dominates(points[j], points[i]) || (j < i && points[j] == points[i]));
    if (kept) front.push_back(i);
  }
  return front;
}

double Hypervolume(const std::vector<std::vector<double>>& points, const std::vector<double>& reference) {
  CheckDimension(reference.size());
  std::vector<std::vector<double>> inside;
  for (const std::vector<double>& p : points) {
    if (p.size() != reference.size())
      throw std::invalid_argument("hypervolume: a point of " + std::to_string(p.size()) +
                                  " objectives against a reference of " + std::to_string(reference.size()));
    bool below = true;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (!std::isfinite(p[j]) || !std::isfinite(reference[j]))
        throw std::invalid_argument("hypervolume: a non-finite objective or reference value");
      below = below && p[j] < reference[j];
    }
    if (below) inside.push_back(p);
  }
  if (inside.empty()) return 0.0;
  const pagmo::hypervolume hv(inside, true);
  return hv.compute(reference);
}

std::size_t Knee(const std::vector<std::vector<double>>& front) {
  if (front.empty()) throw std::invalid_argument("knee: empty front");
  const std::size_t k = front.front().size();
  CheckDimension(k);
  // Objectives scaled to [0, 1] over the front (a constant objective to 0).
  std::vector<std::array<double, 3>> s(front.size(), {0, 0, 0});
  for (std::size_t j = 0; j < k; ++j) {
    double lo = front[0][j], hi = front[0][j];
    for (const std::vector<double>& p : front) lo = std::min(lo, p[j]), hi = std::max(hi, p[j]);
    for (std::size_t i = 0; i < front.size(); ++i)
      s[i][j] = hi > lo ? (front[i][j] - lo) / (hi - lo) : 0.0;
  }
  // End point j: the least f_j, ties broken by f_{j+1}, ... (cyclically).
  std::array<std::size_t, 3> ends{0, 0, 0};
  for (std::size_t j = 0; j < k; ++j)
    for (std::size_t i = 1; i < front.size(); ++i)
      for (std::size_t t = 0; t < k; ++t) {
        const std::size_t o = (j + t) % k;
        if (front[i][o] != front[ends[j]][o]) {
          if (front[i][o] < front[ends[j]][o]) ends[j] = i;
          break;
        }
      }
  const std::array<double, 3>& a = s[ends[0]];
  std::array<double, 3> normal{1, 1, k == 3 ? 1.0 : 0.0};
  if (k == 2) {
    const double dx = s[ends[1]][0] - a[0], dy = s[ends[1]][1] - a[1];
    if (dx != 0 || dy != 0) normal = {-dy, dx, 0};
  } else {
    const std::array<double, 3>& b = s[ends[1]];
    const std::array<double, 3>& c = s[ends[2]];
    const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const std::array<double, 3> v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const std::array<double, 3> n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    if (n[0] != 0 || n[1] != 0 || n[2] != 0) normal = n;
  }
  // Signed distance, positive on the side of the ideal point (the origin).
  const double norm = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  const double toward_ideal = normal[0] * a[0] + normal[1] * a[1] + normal[2] * a[2];
  const double sign = toward_ideal < 0 ? -1.0 : 1.0;
  std::vector<double> d(front.size());
  for (std::size_t i = 0; i < front.size(); ++i)
    d[i] = sign * (normal[0] * (a[0] - s[i][0]) + normal[1] * (a[1] - s[i][1]) + normal[2] * (a[2] - s[i][2])) / norm;
  std::size_t best = 0;
  const bool ideal_side = *std::max_element(d.begin(), d.end()) > 0;
  for (std::size_t i = 1; i < front.size(); ++i) {
    const double di = ideal_side ? d[i] : std::abs(d[i]);
    const double db = ideal_side ? d[best] : std::abs(d[best]);
    if (di > db) best = i;
  }
  return best;
}

std::size_t KneeBeating(const std::vector<std::vector<double>>& front, const std::vector<double>& baseline) {
  std::vector<std::vector<double>> better;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < front.size(); ++i)
    if (Dominates(front[i], baseline)) {
      better.push_back(front[i]);
      index.push_back(i);
    }
  return better.empty() ? Knee(front) : index[Knee(better)];
}

}  // namespace afcis
