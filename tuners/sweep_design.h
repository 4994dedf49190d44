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
//
// A design is never materialised: DesignGenerator computes any range of points
// on demand from small state (DesignStateBytes), so a sweep of 10^8 points
// holds only the points of the chunks in flight.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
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

// Number of points the design produces. Throws std::invalid_argument for a
// grid beyond 2^40 points or an lhs beyond 2^31 - 1 (its strata are int).
long DesignPointCount(const SweepDesign& design, const std::vector<SweepVariable>& variables);

// Bytes a DesignGenerator of this design holds (its state, not the points):
//   grid, sobol: a few hundred bytes;
//   random: one copy of the generator (2.5 KB) per kCheckpointSpacing points;
//   lhs: the strata permutations, one uint32 per variable per point (4 B x d x n),
//        plus one generator copy per kCheckpointSpacing points per variable.
double DesignStateBytes(const SweepDesign& design, const std::vector<SweepVariable>& variables);

// Point i of a design, with the numbers the former materialised design gave
// (tests/sweep_design_test.cc keeps the two equal). Built once (random and lhs
// run through their random stream once to take checkpoints); afterwards const
// and safe to call from several threads at once.
class DesignGenerator {
 public:
  // Points between two saved states of the random stream: a seek replays at
  // most this many points' draws (~0.3 ms for 3 variables).
  static constexpr long kCheckpointSpacing = 65536;

  DesignGenerator(const SweepDesign& design, std::vector<SweepVariable> variables);

  long size() const { return n_; }
  int dimension() const { return dim_; }
  std::size_t StateBytes() const;

  // Calls visit(i, u) for i = begin .. end - 1 in order, u the coordinates of
  // point i in [0, 1] (for grid categorical variables (choice index + 0.5) /
  // choices.size()). u is one buffer reused for every point: no allocation per point.
  void ForEach(long begin, long end, const std::function<void(long i, const std::vector<double>& u)>& visit) const;

  // Coordinates of point i.
  std::vector<double> Point(long i) const;

 private:
  void ForEachGrid(long begin, long end, const std::function<void(long, const std::vector<double>&)>& visit) const;
  void ForEachLhs(long begin, long end, const std::function<void(long, const std::vector<double>&)>& visit) const;

  SweepDesign design_;
  std::vector<SweepVariable> variables_;
  long n_ = 0;
  int dim_ = 0;
  // random: the stream's state before point c * kCheckpointSpacing;
  // lhs: variable d's state before the jitter of point c * kCheckpointSpacing at
  // checkpoints_[d * per_variable + c].
  std::vector<std::mt19937_64> checkpoints_;
  // lhs: the stratum of point i in variable d at strata_[d * n + i].
  std::vector<std::uint32_t> strata_;
};

// The study value of a numeric variable at coordinate u (linear or log).
double ValueAt(const SweepVariable& v, double u);
// The choice index of a categorical variable at coordinate u.
std::size_t ChoiceAt(const SweepVariable& v, double u);

}  // namespace afcis
