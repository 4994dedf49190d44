#include "tuners/sweep_design.h"

#include <algorithm>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace afcis {
namespace {

using Visit = std::function<void(long, const std::vector<double>&)>;

// The draw LatinHypercube (nlopt_search.cc) and the random design have always used.
double Uniform(std::mt19937_64& gen) { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }

long Levels(const SweepVariable& v) { return v.choices.empty() ? v.count : static_cast<long>(v.choices.size()); }

long CheckpointsPerStream(long n) {
  return (n + DesignGenerator::kCheckpointSpacing - 1) / DesignGenerator::kCheckpointSpacing;
}

// Sobol points are read from 32-bit direction numbers: 2^32 - 1 after the origin.
constexpr long kMaxSobolPoints = (1L << 32) - 1;

}  // namespace

long DesignPointCount(const SweepDesign& design, const std::vector<SweepVariable>& variables) {
  if (design.method == SweepMethod::kLhs && design.samples > std::numeric_limits<int>::max())
    throw std::invalid_argument("sweep: lhs takes at most 2147483647 samples");
  if (design.method == SweepMethod::kSobol && design.samples > kMaxSobolPoints)
    throw std::invalid_argument("sweep: sobol takes at most 4294967295 samples");
  if (design.method != SweepMethod::kGrid) return design.samples;
  long n = 1;
  for (const SweepVariable& v : variables) {
    const long levels = Levels(v);
    if (levels > 0 && n > (1L << 40) / levels) throw std::invalid_argument("sweep: grid too large");
    n *= levels;
  }
  return n;
}

double DesignStateBytes(const SweepDesign& design, const std::vector<SweepVariable>& variables) {
  const double n = static_cast<double>(DesignPointCount(design, variables));
  const double dim = static_cast<double>(variables.size());
  const double engine = sizeof(std::mt19937_64);
  const double checkpoints = static_cast<double>(CheckpointsPerStream(static_cast<long>(n)));
  // The object, its copy of the variables and a Sobol engine's direction numbers.
  const double fixed = sizeof(DesignGenerator) + dim * (sizeof(SweepVariable) + 32 * 4 + 64);
  switch (design.method) {
    case SweepMethod::kGrid:
    case SweepMethod::kSobol: return fixed;
    case SweepMethod::kRandom: return fixed + checkpoints * engine;
    case SweepMethod::kLhs: return fixed + dim * (n * sizeof(std::uint32_t) + checkpoints * engine);
  }
  return fixed;
}

DesignGenerator::DesignGenerator(const SweepDesign& design, std::vector<SweepVariable> variables)
    : design_(design),
      variables_(std::move(variables)),
      n_(DesignPointCount(design_, variables_)),
      dim_(static_cast<int>(variables_.size())) {
  const long per = CheckpointsPerStream(n_);
  std::mt19937_64 gen(design_.seed);
  if (design_.method == SweepMethod::kRandom) {
    // One stream, dim draws per point in order.
    checkpoints_.reserve(per);
    for (long c = 0; c < per; ++c) {
      checkpoints_.push_back(gen);
      gen.discard(static_cast<unsigned long long>(std::min(kCheckpointSpacing, n_ - c * kCheckpointSpacing)) * dim_);
    }
  } else if (design_.method == SweepMethod::kLhs) {
    // The stream of LatinHypercube(n, dim, seed): per variable, a Fisher-Yates
    // shuffle of the strata (n - 1 draws), then one jitter draw per point.
    strata_.resize(static_cast<std::size_t>(n_) * dim_);
    checkpoints_.reserve(static_cast<std::size_t>(per) * dim_);
    for (int d = 0; d < dim_; ++d) {
      std::uint32_t* s = strata_.data() + static_cast<std::size_t>(d) * n_;
      std::iota(s, s + n_, 0u);
      for (long i = n_ - 1; i > 0; --i) std::swap(s[i], s[gen() % static_cast<std::uint64_t>(i + 1)]);
      for (long c = 0; c < per; ++c) {
        checkpoints_.push_back(gen);
        gen.discard(static_cast<unsigned long long>(std::min(kCheckpointSpacing, n_ - c * kCheckpointSpacing)));
      }
    }
  }
}

std::size_t DesignGenerator::StateBytes() const {
  std::size_t bytes = sizeof(*this) + checkpoints_.capacity() * sizeof(std::mt19937_64) +
                      strata_.capacity() * sizeof(std::uint32_t);
  for (const SweepVariable& v : variables_) bytes += sizeof v + v.path.capacity();
  return bytes;
}

std::vector<double> DesignGenerator::Point(long i) const {
  std::vector<double> out;
  ForEach(i, i + 1, [&](long, const std::vector<double>& u) { out = u; });
  return out;
}

void DesignGenerator::ForEach(long begin, long end, const Visit& visit) const {
  if (begin < 0 || end > n_ || begin > end) throw std::out_of_range("sweep design: points outside the design");
  if (begin == end) return;
  switch (design_.method) {
    case SweepMethod::kGrid: ForEachGrid(begin, end, visit); return;
    case SweepMethod::kLhs: ForEachLhs(begin, end, visit); return;
    case SweepMethod::kSobol: {
      // Point i is the engine's output i: Boost's engine starts after the
      // origin (the only all-zero element, as dimension 1 is van der Corput's
      // sequence), so the former "skip the all-zero point" never skipped one.
      boost::random::sobol_engine<std::uint32_t, 32> gen(dim_);
      gen.discard(static_cast<std::uintmax_t>(begin) * dim_);  // O(32 dim): a Gray-code seek
      std::vector<double> u(dim_);
      for (long i = begin; i < end; ++i) {
        for (int d = 0; d < dim_; ++d) u[d] = static_cast<double>(gen()) * 0x1.0p-32;
        visit(i, u);
      }
      return;
    }
    case SweepMethod::kRandom: {
      std::mt19937_64 gen = checkpoints_[begin / kCheckpointSpacing];
      gen.discard(static_cast<unsigned long long>(begin % kCheckpointSpacing) * dim_);
      std::vector<double> u(dim_);
      for (long i = begin; i < end; ++i) {
        for (int d = 0; d < dim_; ++d) u[d] = Uniform(gen);
        visit(i, u);
      }
      return;
    }
  }
}

void DesignGenerator::ForEachGrid(long begin, long end, const Visit& visit) const {
  // Level of each variable at `begin`, last variable fastest.
  std::vector<long> level(dim_, 0);
  for (long rest = begin, d = dim_ - 1; d >= 0; --d) {
    level[d] = rest % Levels(variables_[d]);
    rest /= Levels(variables_[d]);
  }
  std::vector<double> u(dim_);
  for (long i = begin; i < end; ++i) {
    for (int d = 0; d < dim_; ++d) {
      const SweepVariable& v = variables_[d];
      if (!v.choices.empty()) {
        u[d] = (level[d] + 0.5) / static_cast<double>(v.choices.size());
      } else {
        u[d] = v.count == 1 ? 0.5 : static_cast<double>(level[d]) / (v.count - 1);
      }
    }
    visit(i, u);
    for (int d = dim_ - 1; d >= 0; --d) {
      if (++level[d] < Levels(variables_[d])) break;
      level[d] = 0;
    }
  }
}

void DesignGenerator::ForEachLhs(long begin, long end, const Visit& visit) const {
  const long per = CheckpointsPerStream(n_);
  std::vector<std::mt19937_64> jitter;
  jitter.reserve(dim_);
  for (int d = 0; d < dim_; ++d) {
    jitter.push_back(checkpoints_[static_cast<std::size_t>(d) * per + begin / kCheckpointSpacing]);
    jitter.back().discard(static_cast<unsigned long long>(begin % kCheckpointSpacing));
  }
  const double count = static_cast<double>(n_);
  std::vector<double> u(dim_);
  for (long i = begin; i < end; ++i) {
    for (int d = 0; d < dim_; ++d)
      u[d] = (strata_[static_cast<std::size_t>(d) * n_ + i] + Uniform(jitter[d])) / count;
    visit(i, u);
  }
}

double ValueAt(const SweepVariable& v, double u) {
  return v.log_scale ? v.lower * std::pow(v.upper / v.lower, u) : v.lower + u * (v.upper - v.lower);
}

std::size_t ChoiceAt(const SweepVariable& v, double u) {
  return std::min(v.choices.size() - 1, static_cast<std::size_t>(u * v.choices.size()));
}

}  // namespace afcis
