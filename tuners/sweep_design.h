// Sweep designs: points in the unit cube [0, 1)^d, mapped to study values.
//   grid:   the full factorial of `count` levels per variable, level j of n at
//           j / (n - 1) (both bounds included; n = 1 gives the midpoint);
//   lhs:    Latin hypercube, `samples` points, one per stratum in every dimension;
//   sobol:  the first `samples` points of the Sobol sequence (Boost's Joe-Kuo
//           direction numbers), skipping the all-zero first point;
//   random: `samples` uniform points.
// A categorical variable takes `choices.size()` levels; in grid it is one more
// factor, otherwise the unit coordinate u picks choice floor(u * n).
// Every design is a pure function of its settings and seed: point i is the same
// whatever the thread count, the chunking or the order points finish in.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace afcis {

enum class SweepMethod { kGrid, kLhs, kSobol, kRandom };

struct SweepVariable {
  std::string path;
  double lower = 0, upper = 1;
  int count = 2;          // grid levels, >= 1
  bool log_scale = false;
  std::vector<std::string> choices;  // non-empty: categorical
};

struct SweepDesign {
  SweepMethod method = SweepMethod::kGrid;
  long samples = 100;  // lhs, sobol, random
  std::uint64_t seed = 1;
};

// Number of points the design produces.
long DesignPointCount(const SweepDesign& design, const std::vector<SweepVariable>& variables);

// Coordinates in [0, 1] of every point, [point][variable]. For categorical
// variables the coordinate is (choice index + 0.5) / choices.size().
std::vector<std::vector<double>> DesignPoints(const SweepDesign& design,
                                              const std::vector<SweepVariable>& variables);

// The study value of a numeric variable at coordinate u (linear or log).
double ValueAt(const SweepVariable& v, double u);
// The choice index of a categorical variable at coordinate u.
std::size_t ChoiceAt(const SweepVariable& v, double u);

}  // namespace afcis
