#include "tuners/sweep_design.h"

#include <algorithm>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <random>
#include <stdexcept>

#include "tuners/nlopt_search.h"

namespace afcis {
namespace {

double Uniform(std::mt19937_64& gen) { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }

}  // namespace

long DesignPointCount(const SweepDesign& design, const std::vector<SweepVariable>& variables) {
  if (design.method != SweepMethod::kGrid) return design.samples;
  long n = 1;
  for (const SweepVariable& v : variables) {
    const long levels = v.choices.empty() ? v.count : static_cast<long>(v.choices.size());
    if (levels > 0 && n > (1L << 40) / levels) throw std::invalid_argument("sweep: grid too large");
    n *= levels;
  }
  return n;
}

std::vector<std::vector<double>> DesignPoints(const SweepDesign& design,
                                              const std::vector<SweepVariable>& variables) {
  const int dim = static_cast<int>(variables.size());
  const long n = DesignPointCount(design, variables);
  std::vector<std::vector<double>> points;
  points.reserve(n);
  switch (design.method) {
    case SweepMethod::kGrid: {
      std::vector<long> level(dim, 0);
      for (long i = 0; i < n; ++i) {
        std::vector<double> p(dim);
        for (int d = 0; d < dim; ++d) {
          const SweepVariable& v = variables[d];
          if (!v.choices.empty()) {
            p[d] = (level[d] + 0.5) / static_cast<double>(v.choices.size());
          } else {
            p[d] = v.count == 1 ? 0.5 : static_cast<double>(level[d]) / (v.count - 1);
          }
        }
        points.push_back(std::move(p));
        // Last variable fastest.
        for (int d = dim - 1; d >= 0; --d) {
          const long levels = variables[d].choices.empty() ? variables[d].count
                                                           : static_cast<long>(variables[d].choices.size());
          if (++level[d] < levels) break;
          level[d] = 0;
        }
      }
      break;
    }
    case SweepMethod::kLhs:
      points = LatinHypercube(static_cast<int>(n), dim, design.seed);
      break;
    case SweepMethod::kSobol: {
      boost::random::sobol_engine<std::uint32_t, 32> gen(dim);
      while (static_cast<long>(points.size()) < n) {
        std::vector<double> p(dim);
        for (int d = 0; d < dim; ++d) p[d] = static_cast<double>(gen()) * 0x1.0p-32;
        if (std::any_of(p.begin(), p.end(), [](double x) { return x != 0.0; }))
          points.push_back(std::move(p));  // skip the all-zero origin
      }
      break;
    }
    case SweepMethod::kRandom: {
      std::mt19937_64 gen(design.seed);
      for (long i = 0; i < n; ++i) {
        std::vector<double> p(dim);
        for (int d = 0; d < dim; ++d) p[d] = Uniform(gen);
        points.push_back(std::move(p));
      }
      break;
    }
  }
  return points;
}

double ValueAt(const SweepVariable& v, double u) {
  return v.log_scale ? v.lower * std::pow(v.upper / v.lower, u) : v.lower + u * (v.upper - v.lower);
}

std::size_t ChoiceAt(const SweepVariable& v, double u) {
  return std::min(v.choices.size() - 1, static_cast<std::size_t>(u * v.choices.size()));
}

}  // namespace afcis
