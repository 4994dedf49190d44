// The Pareto front of a set of objective vectors (all minimised), its
// hypervolume and its knee.
//   a dominates b:  a_j <= b_j for every j and a_j < b_j for some j
//   front:          the points no other point dominates (of identical vectors,
//                   the first only)
//   hypervolume:    the measure of { y : some front point p has p <= y < reference },
//                   by pagmo's exact algorithms (hv2d, hv3d); a point not below the
//                   reference in every objective adds nothing
//   knee:           with each objective scaled to [0, 1] over the front, the end points
//                   e_j (the least value of objective j; ties by the next objectives)
//                   span a line (k = 2) or a plane
//                   (k = 3); the knee is the front point farthest from it on the side
//                   of the ideal point (0, ..., 0); if no point lies on that side, the
//                   point farthest on the other.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace afcis {

bool Dominates(std::span<const double> a, std::span<const double> b);

// Indices of the front in `points`, in input order.
std::vector<std::size_t> NonDominated(const std::vector<std::vector<double>>& points);

// 2 or 3 objectives; throws std::invalid_argument for another dimension, a
// point of another size than the reference, or a non-finite value.
double Hypervolume(const std::vector<std::vector<double>>& points, const std::vector<double>& reference);

// Index of the knee in `front` (non-dominated points, 2 or 3 objectives, at
// least one point); ties go to the lower index.
std::size_t Knee(const std::vector<std::vector<double>>& front);

// The knee chosen among the front points that dominate `baseline` (the
// passive car's objectives): Knee of that subset, as an index into `front`;
// Knee(front) when no point dominates it. A design worse than doing nothing
// is no compromise to recommend.
std::size_t KneeBeating(const std::vector<std::vector<double>>& front, const std::vector<double>& baseline);

}  // namespace afcis
