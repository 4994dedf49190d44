// Sweep designs: counts and bounds, and the contract that lets studies,
// resumes and results/ files survive the move from a materialised design to
// DesignGenerator: every point of every method is bit for bit the point the
// materialised generator of commit 6a3abeb gave (kept below as the reference,
// and pinned by fixed values it printed, so that the reference cannot drift
// with the code).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <boost/random/sobol.hpp>
#include <chrono>
#include <cstdint>
#include <random>
#include <set>

#include "app/study_checks.h"
#include "study/study_file.h"
#include "tuners/nlopt_search.h"
#include "tuners/sweep_design.h"

namespace afcis {
namespace {

using Points = std::vector<std::vector<double>>;

// The materialised DesignPoints of commit 6a3abeb, verbatim but for its name.
Points MaterialisedReference(const SweepDesign& design, const std::vector<SweepVariable>& variables) {
  const int dim = static_cast<int>(variables.size());
  const long n = DesignPointCount(design, variables);
  Points points;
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
        for (int d = dim - 1; d >= 0; --d) {
          const long levels = variables[d].choices.empty() ? variables[d].count
                                                           : static_cast<long>(variables[d].choices.size());
          if (++level[d] < levels) break;
          level[d] = 0;
        }
      }
      break;
    }
    case SweepMethod::kLhs: points = LatinHypercube(static_cast<int>(n), dim, design.seed); break;
    case SweepMethod::kSobol: {
      boost::random::sobol_engine<std::uint32_t, 32> gen(dim);
      while (static_cast<long>(points.size()) < n) {
        std::vector<double> p(dim);
        for (int d = 0; d < dim; ++d) p[d] = static_cast<double>(gen()) * 0x1.0p-32;
        if (std::any_of(p.begin(), p.end(), [](double x) { return x != 0.0; })) points.push_back(std::move(p));
      }
      break;
    }
    case SweepMethod::kRandom: {
      std::mt19937_64 gen(design.seed);
      for (long i = 0; i < n; ++i) {
        std::vector<double> p(dim);
        for (int d = 0; d < dim; ++d) p[d] = static_cast<double>(gen() >> 11) * 0x1.0p-53;
        points.push_back(std::move(p));
      }
      break;
    }
  }
  return points;
}

Points Generated(const DesignGenerator& g, long begin, long end) {
  Points out;
  g.ForEach(begin, end, [&](long i, const std::vector<double>& u) {
    EXPECT_EQ(i, begin + static_cast<long>(out.size()));
    out.push_back(u);
  });
  return out;
}

// Bit for bit (== would take -0.0 for 0.0).
void ExpectSameBits(const Points& a, const Points& b, long offset, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size()) << what;
    for (std::size_t d = 0; d < a[i].size(); ++d)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a[i][d]), std::bit_cast<std::uint64_t>(b[i][d]))
          << what << ": point " << offset + static_cast<long>(i) << " variable " << d;
  }
}

Points All(const SweepDesign& design, const std::vector<SweepVariable>& variables) {
  const DesignGenerator g(design, variables);
  return Generated(g, 0, g.size());
}

TEST(SweepDesign, GridHasTheProductOfItsLevelsAndHitsTheBounds) {
  const std::vector<SweepVariable> vars{{"a", 1, 3, 3, false, {}}, {"b", 10, 1000, 3, true, {}},
                                        {"c", 0, 0, 1, false, {"x", "y"}}};
  const SweepDesign grid{SweepMethod::kGrid, 0, 1};
  EXPECT_EQ(DesignPointCount(grid, vars), 18);
  const auto pts = All(grid, vars);
  ASSERT_EQ(pts.size(), 18u);
  std::set<double> a, b;
  std::set<std::size_t> c;
  for (const auto& p : pts) {
    a.insert(ValueAt(vars[0], p[0]));
    b.insert(ValueAt(vars[1], p[1]));
    c.insert(ChoiceAt(vars[2], p[2]));
  }
  EXPECT_EQ(a, (std::set<double>{1, 2, 3}));
  EXPECT_EQ(b.size(), 3u);
  EXPECT_DOUBLE_EQ(*b.begin(), 10);
  EXPECT_NEAR(*std::next(b.begin()), 100, 1e-9);  // log scale: the geometric midpoint
  EXPECT_DOUBLE_EQ(*b.rbegin(), 1000);
  EXPECT_EQ(c, (std::set<std::size_t>{0, 1}));
}

TEST(SweepDesign, SpaceFillingDesignsHaveTheirCountAndStayInBounds) {
  const std::vector<SweepVariable> vars{{"a", -1, 1, 0, false, {}}, {"b", 0.1, 10, 0, true, {}},
                                        {"c", 0, 0, 1, false, {"p", "q", "r"}}};
  for (SweepMethod m : {SweepMethod::kLhs, SweepMethod::kSobol, SweepMethod::kRandom}) {
    const SweepDesign d{m, 64, 9};
    const auto pts = All(d, vars);
    ASSERT_EQ(pts.size(), 64u);
    ASSERT_EQ(DesignPointCount(d, vars), 64);
    std::set<std::size_t> choices;
    for (const auto& p : pts) {
      ASSERT_GE(ValueAt(vars[0], p[0]), -1.0);
      ASSERT_LE(ValueAt(vars[0], p[0]), 1.0);
      ASSERT_GE(ValueAt(vars[1], p[1]), 0.1);
      ASSERT_LE(ValueAt(vars[1], p[1]), 10.0);
      choices.insert(ChoiceAt(vars[2], p[2]));
    }
    EXPECT_EQ(choices.size(), 3u);
    EXPECT_EQ(All(d, vars), pts);  // a pure function of the seed
  }
  // LHS: one point per stratum of every dimension.
  const auto lhs = All({SweepMethod::kLhs, 16, 3}, vars);
  std::set<int> strata;
  for (const auto& p : lhs) strata.insert(static_cast<int>(p[0] * 16));
  EXPECT_EQ(strata.size(), 16u);
  // Sobol: the first points of the base-2 sequence in dimension 1.
  const auto sobol = All({SweepMethod::kSobol, 3, 0}, vars);
  EXPECT_EQ(sobol[0][0], 0.5);
  EXPECT_EQ(sobol[1][0], 0.75);
  EXPECT_EQ(sobol[2][0], 0.25);
}

const SweepVariable kLinear{"controller.kp", 5000, 40000, 4, false, {}};
const SweepVariable kLog{"controller.kd", 10, 1000, 3, true, {}};
const SweepVariable kChoice{"shaper.type", 0, 0, 1, false, {"none", "zv", "zvd"}};
const SweepVariable kSingle{"shaper.frequency", 1.2, 1.2, 1, false, {}};

TEST(SweepDesign, EveryMethodGivesTheMaterialisedDesignsPointsBitForBit) {
  const std::vector<std::vector<SweepVariable>> variable_sets{
      {kLinear}, {kLinear, kLog, kChoice}, {kChoice, kLog, kSingle, kLinear, kLog}};
  for (SweepMethod m : {SweepMethod::kGrid, SweepMethod::kLhs, SweepMethod::kSobol, SweepMethod::kRandom}) {
    // Sizes on both sides of a checkpoint of the random stream.
    for (long samples : {1L, 7L, 1000L, DesignGenerator::kCheckpointSpacing + 3}) {
      for (std::uint64_t seed : {std::uint64_t{0}, std::uint64_t{20081227}}) {
        for (const auto& vars : variable_sets) {
          const SweepDesign design{m, samples, seed};
          const std::string what = "method " + std::to_string(static_cast<int>(m)) + " samples " +
                                   std::to_string(samples) + " seed " + std::to_string(seed) + " d " +
                                   std::to_string(vars.size());
          const Points reference = MaterialisedReference(design, vars);
          const DesignGenerator g(design, vars);
          ASSERT_EQ(g.size(), static_cast<long>(reference.size())) << what;
          ExpectSameBits(Generated(g, 0, g.size()), reference, 0, what);
          // Chunks that start anywhere (a resume, another rank's chunk), backwards.
          const long n = g.size();
          for (long begin : {n - 1, n / 2, n / 3 + 1, std::min(n - 1, DesignGenerator::kCheckpointSpacing - 1), 0L}) {
            const long end = std::min(n, begin + 37);
            ExpectSameBits(Generated(g, begin, end), Points(reference.begin() + begin, reference.begin() + end),
                           begin, what + " chunk");
          }
          ExpectSameBits({g.Point(n - 1)}, {reference.back()}, n - 1, what + " Point");
        }
        if (m == SweepMethod::kGrid) break;  // grid takes no samples or seed
      }
      if (m == SweepMethod::kGrid) break;
    }
  }
}

// Values the materialised generator of commit 6a3abeb printed (printf "%a") for
// the design {method, 100000 samples, seed 20081227} over {kLinear, kLog, kChoice},
// points 0, 65537 (past the first checkpoint) and 99999. Grid: {kLinear, kLog, kChoice},
// points 0, 17 and 35.
TEST(SweepDesign, PointsMatchTheValuesTheMaterialisedDesignGave) {
  const std::vector<SweepVariable> vars{kLinear, kLog, kChoice};
  struct Case {
    SweepMethod method;
    long index;
    double u[3];
  };
  const Case cases[] = {
      {SweepMethod::kGrid, 0, {0x0p+0, 0x0p+0, 0x1.5555555555555p-3}},
      {SweepMethod::kGrid, 17, {0x1.5555555555555p-2, 0x1p+0, 0x1.aaaaaaaaaaaabp-1}},
      {SweepMethod::kGrid, 35, {0x1p+0, 0x1p+0, 0x1.aaaaaaaaaaaabp-1}},
      {SweepMethod::kLhs, 0, {0x1.96c69abcc020ep-1, 0x1.4fc2812f9543fp-3, 0x1.46a02807b35e9p-3}},
      {SweepMethod::kLhs, 65537, {0x1.115897ef5c9acp-2, 0x1.b59eba12e1155p-2, 0x1.040d88b15f53p-1}},
      {SweepMethod::kLhs, 99999, {0x1.ea50b12e454e2p-2, 0x1.69424550250c5p-4, 0x1.e4b493cd1877ep-10}},
      {SweepMethod::kSobol, 0, {0x1p-1, 0x1p-1, 0x1p-1}},
      {SweepMethod::kSobol, 65537, {0x1.8003p-1, 0x1.fffcp-3, 0x1.c6acp-3}},
      {SweepMethod::kSobol, 99999, {0x1.f45p-5, 0x1.b8a8p-4, 0x1.e31dp-1}},
      {SweepMethod::kRandom, 0, {0x1.9b2304d4a27dep-2, 0x1.e681077f73718p-1, 0x1.3278ce05a2c3ep-2}},
      {SweepMethod::kRandom, 65537, {0x1.7931d9db9576ep-2, 0x1.d9ea4af058db3p-1, 0x1.fd4a932edf11ep-2}},
      {SweepMethod::kRandom, 99999, {0x1.c99143d819d42p-1, 0x1.0a97cec8b2f59p-1, 0x1.b51cc88180d02p-1}},
  };
  for (const Case& c : cases) {
    const DesignGenerator g({c.method, 100000, 20081227}, vars);
    const std::vector<double> u = g.Point(c.index);
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(u[d]), std::bit_cast<std::uint64_t>(c.u[d]))
          << "method " << static_cast<int>(c.method) << " point " << c.index << " variable " << d;
  }
}

// The state a generator keeps is what DesignStateBytes (the memory estimate)
// says: kilobytes for random and sobol whatever the size, 4 B per variable per
// point for lhs, never the 8 B x d x n (plus a vector per point) of the points.
TEST(SweepDesign, StateIsWhatTheEstimateSaysAndNotThePoints) {
  const std::vector<SweepVariable> vars{kLinear, kLog, kChoice};
  const long n = 1000000;
  for (SweepMethod m : {SweepMethod::kGrid, SweepMethod::kLhs, SweepMethod::kSobol, SweepMethod::kRandom}) {
    const SweepDesign design{m, n, 3};
    const DesignGenerator g(design, vars);
    const double estimate = DesignStateBytes(design, vars);
    EXPECT_GE(estimate, static_cast<double>(g.StateBytes())) << static_cast<int>(m);
    EXPECT_LE(estimate, 1.1 * static_cast<double>(g.StateBytes()) + 4096) << static_cast<int>(m);
  }
  EXPECT_LT(DesignStateBytes({SweepMethod::kRandom, n, 3}, vars), 64e3);
  EXPECT_LT(DesignStateBytes({SweepMethod::kSobol, 100000000, 3}, vars), 4e3);
  EXPECT_NEAR(DesignStateBytes({SweepMethod::kLhs, n, 3}, vars), 3 * 4.0 * n, 0.02 * 3 * 4.0 * n);
}


// The memory estimate of a sweep (study_checks.cc) counts the design's state,
// not 10^8 point vectors: a random or sobol design adds kilobytes whatever its
// size, an lhs design its 4 B per variable per point; the rest grows with the
// rows the report reads back. 6.1 GB was the materialised design of 10^8
// points of 3 variables (issue 13 item 11).
TEST(SweepDesign, MemoryEstimateCountsTheDesignsStateNotItsPoints) {
  auto estimate = [](const std::string& method, long samples) {
    const Study study = ParseStudy(
        "[study]\nname = \"big\"\nkind = \"sweep\"\n[sweep]\nmethod = \"" + method +
            "\"\nsamples = " + std::to_string(samples) +
            "\nmetrics = [\"rms_body_acc\"]\n"
            "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 40000.0\n"
            "[[sweep.variables]]\npath = \"controller.mass_estimate\"\nlower = 145.0\nupper = 435.0\nscale = \"log\"\n"
            "[[sweep.variables]]\npath = \"shaper.type\"\nvalues = [\"none\", \"zv\", \"zvd\"]\n",
        "big.toml", ".");
    return EstimateRun(study, 1).bytes;
  };
  const double per_row_random = (estimate("random", 100000000) - estimate("random", 1000000)) / 99e6;
  const double per_row_sobol = (estimate("sobol", 100000000) - estimate("sobol", 1000000)) / 99e6;
  const double per_row_lhs = (estimate("lhs", 100000000) - estimate("lhs", 1000000)) / 99e6;
  EXPECT_NEAR(per_row_random - per_row_sobol, 2504.0 / 65536, 0.01);  // random: a 2.5 KB checkpoint per 65536 points
  EXPECT_NEAR(per_row_lhs - per_row_sobol, 3 * (4.0 + 2504.0 / 65536), 0.01);  // lhs: a uint32 stratum and checkpoints per variable
  EXPECT_GT(per_row_sobol, 200.0);  // the rows read back: a few hundred bytes each (measured 428 B)
  EXPECT_LT(per_row_sobol, 1000.0);
}


}  // namespace
}  // namespace afcis
