#include "tuners/nlopt_search.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

#include "base/interrupted.h"
#include "base/parallel_for.h"

namespace afcis {
namespace {

using OptPtr = std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)>;

// NLopt's generator seed for start s: seed + kStartSeedStride * s (a prime, so
// neighbouring starts of neighbouring seeds do not collide).
constexpr unsigned long kStartSeedStride = 7919;
// First step of the local algorithms, in normalised coordinates (a tenth of each range).
constexpr double kInitialStep = 0.1;
// Slack NLopt allows on a native inequality constraint g <= 0 (g is scaled by |max|).
constexpr double kConstraintTolerance = 1e-9;

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

nlopt_algorithm AlgorithmOf(const std::string& name) {
  const int a = nlopt_algorithm_from_string(name.c_str());
  if (a < 0 || !IsSupportedAlgorithm(name))
    throw std::invalid_argument(
        "tune.algorithm = \"" + name +
        "\": not a derivative-free NLopt algorithm; use e.g. LN_BOBYQA, LN_COBYLA, LN_SBPLX, "
        "LN_NELDERMEAD, GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, GN_ESCH, G_MLSL_LDS, AUGLAG");
  return static_cast<nlopt_algorithm>(a);
}

void Check(nlopt_result r, const char* what) {
  if (r < 0) throw std::invalid_argument(std::string("NLopt: ") + what + ": " + NloptResultMessage(r));
}

double ToX(const SearchVariable& v, double u) {
  return v.log_scale ? v.lower * std::pow(v.upper / v.lower, u) : v.lower + u * (v.upper - v.lower);
}

double ToU(const SearchVariable& v, double x) {
  return v.log_scale ? std::log(x / v.lower) / std::log(v.upper / v.lower)
                     : (x - v.lower) / (v.upper - v.lower);
}

// One start's state, reached from NLopt's C callbacks through user data.
struct StartContext {
  const SearchProblem* problem = nullptr;
  const std::vector<SearchVariable>* variables = nullptr;
  const SearchSettings* settings = nullptr;
  const std::atomic<bool>* interrupted = nullptr;
  const std::function<void(const EvaluationRecord&)>* on_evaluation = nullptr;
  bool native = false;
  int start = 0;
  nlopt_opt opt = nullptr;
  std::vector<EvaluationRecord> history;
  std::exception_ptr error;
  bool was_interrupted = false;
  bool proposal_fault = false;
  // The last evaluation, shared by the objective and constraint callbacks
  // (NLopt calls them at the same point one after the other).
  std::vector<double> last_u;
};

// Thrown when the optimiser proposes a coordinate that is not a number.
struct ProposalFault {};

const EvaluationRecord& EvaluateAt(StartContext& c, const double* u, unsigned n) {
  if (!c.history.empty() && std::equal(u, u + n, c.last_u.begin())) return c.history.back();
  if (std::any_of(u, u + n, [](double v) { return std::isnan(v); })) throw ProposalFault{};
  EvaluationRecord rec;
  rec.start = c.start;
  rec.index = static_cast<long>(c.history.size());
  for (unsigned i = 0; i < n; ++i) rec.x.push_back(ToX((*c.variables)[i], std::clamp(u[i], 0.0, 1.0)));
  const ProblemValue* recalled = c.problem->recall ? c.problem->recall(c.start, rec.index, rec.x) : nullptr;
  rec.recalled = recalled != nullptr;
  rec.value = recalled ? *recalled : c.problem->evaluate(rec.x);
  if (static_cast<int>(rec.value.constraints.size()) != c.problem->constraint_count)
    throw std::logic_error("search: the problem returned the wrong number of constraints");
  double violation = 0;
  for (double g : rec.value.constraints) violation += std::max(0.0, g);
  rec.feasible = !rec.value.diverged && violation <= 0.0;
  rec.merit = rec.value.objective + (c.native ? 0.0 : c.settings->penalty_weight * violation);
  c.last_u.assign(u, u + n);
  c.history.push_back(std::move(rec));
  if (*c.on_evaluation) (*c.on_evaluation)(c.history.back());
  return c.history.back();
}

double ObjectiveCallback(unsigned n, const double* u, double*, void* data) {
  auto& c = *static_cast<StartContext*>(data);
  try {
    if (c.interrupted && c.interrupted->load()) {
      c.was_interrupted = true;
      nlopt_force_stop(c.opt);
      return c.history.empty() ? HUGE_VAL : c.history.back().merit;
    }
    const EvaluationRecord& rec = EvaluateAt(c, u, n);
    return c.native ? rec.value.objective : rec.merit;
  } catch (const ProposalFault&) {
    c.proposal_fault = true;
    nlopt_force_stop(c.opt);
    return HUGE_VAL;
  } catch (...) {
    c.error = std::current_exception();
    nlopt_force_stop(c.opt);
    return HUGE_VAL;
  }
}

void ConstraintCallback(unsigned m, double* result, unsigned n, const double* u, double*,
                        void* data) {
  auto& c = *static_cast<StartContext*>(data);
  try {
    const EvaluationRecord& rec = EvaluateAt(c, u, n);
    for (unsigned i = 0; i < m; ++i) result[i] = rec.value.constraints[i];
  } catch (const ProposalFault&) {
    c.proposal_fault = true;
    nlopt_force_stop(c.opt);
    for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
  } catch (...) {
    c.error = std::current_exception();
    nlopt_force_stop(c.opt);
    for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
  }
}

OptPtr MakeOptimizer(nlopt_algorithm algorithm, unsigned n, const SearchSettings& s) {
  OptPtr opt(nlopt_create(algorithm, n), &nlopt_destroy);
  if (!opt) throw std::runtime_error("NLopt: nlopt_create failed");
  Check(nlopt_set_lower_bounds1(opt.get(), 0.0), "lower bounds");
  Check(nlopt_set_upper_bounds1(opt.get(), 1.0), "upper bounds");
  if (s.ftol_rel > 0) Check(nlopt_set_ftol_rel(opt.get(), s.ftol_rel), "ftol_rel");
  if (s.xtol_rel > 0) Check(nlopt_set_xtol_abs1(opt.get(), s.xtol_rel), "xtol_rel");
  return opt;
}

// a < b with NaN above every number (a NaN objective must never stay the best).
bool Lower(double a, double b) { return std::isnan(b) ? !std::isnan(a) : a < b; }

// Better: feasible before infeasible, then lower objective (feasible) or merit.
bool Better(const EvaluationRecord& a, const EvaluationRecord& b) {
  if (a.feasible != b.feasible) return a.feasible;
  return a.feasible ? Lower(a.value.objective, b.value.objective) : Lower(a.merit, b.merit);
}

}  // namespace

bool IsSupportedAlgorithm(const std::string& name) {
  if (nlopt_algorithm_from_string(name.c_str()) < 0) return false;
  return StartsWith(name, "LN_") || StartsWith(name, "GN_") || name == "AUGLAG" ||
         name == "AUGLAG_EQ" || name == "G_MLSL" || name == "G_MLSL_LDS";
}

bool SupportsInequalityConstraints(const std::string& name) {
  return name == "LN_COBYLA" || name == "GN_ISRES" || name == "GN_ORIG_DIRECT" ||
         name == "GN_ORIG_DIRECT_L" || name == "GN_AGS" || StartsWith(name, "AUGLAG") ||
         name == "LN_AUGLAG";
}

bool NeedsLocalOptimizer(const std::string& name) {
  return StartsWith(name, "AUGLAG") || name == "G_MLSL" || name == "G_MLSL_LDS";
}

std::string NloptResultMessage(int code) {
  switch (code) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopped: objective reached stopval";
    case NLOPT_FTOL_REACHED: return "converged: ftol_rel reached";
    case NLOPT_XTOL_REACHED: return "converged: xtol_rel reached";
    case NLOPT_MAXEVAL_REACHED: return "stopped: max_evals reached";
    case NLOPT_MAXTIME_REACHED: return "stopped: max_time reached";
    case NLOPT_FAILURE: return "failed: generic NLopt failure";
    case NLOPT_INVALID_ARGS: return "failed: invalid arguments (bounds, algorithm or settings)";
    case NLOPT_OUT_OF_MEMORY: return "failed: out of memory";
    case NLOPT_ROUNDOFF_LIMITED: return "stopped: roundoff limited progress (result usable)";
    case NLOPT_FORCED_STOP: return "stopped: forced stop (interrupt or error)";
    default: return "unknown NLopt result " + std::to_string(code);
  }
}

std::vector<std::vector<double>> LatinHypercube(int count, int dim, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  auto uniform = [&] { return static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  std::vector<std::vector<double>> points(count, std::vector<double>(dim));
  std::vector<int> cells(count);
  for (int d = 0; d < dim; ++d) {
    std::iota(cells.begin(), cells.end(), 0);
    for (int i = count - 1; i > 0; --i) std::swap(cells[i], cells[gen() % (i + 1)]);
    for (int i = 0; i < count; ++i) points[i][d] = (cells[i] + uniform()) / count;
  }
  return points;
}

namespace {

void Validate(const std::vector<SearchVariable>& variables, const SearchSettings& settings) {
  if (variables.empty()) throw std::invalid_argument("tune: no [[tune.variables]]");
  for (const SearchVariable& v : variables) {
    if (!(v.lower < v.upper))
      throw std::invalid_argument("tune variable " + v.name + ": lower must be < upper");
    if (v.log_scale && !(v.lower > 0))
      throw std::invalid_argument("tune variable " + v.name + ": scale = \"log\" needs lower > 0");
    if (!(v.initial >= v.lower && v.initial <= v.upper))
      throw std::invalid_argument("tune variable " + v.name + ": initial outside [lower, upper]");
  }
  AlgorithmOf(settings.algorithm);
  if (NeedsLocalOptimizer(settings.algorithm)) AlgorithmOf(settings.local_algorithm);
  if (settings.max_evals < 1) throw std::invalid_argument("tune.max_evals must be >= 1");
  if (settings.starts < 1) throw std::invalid_argument("tune.starts must be >= 1");
}

bool NativeConstraints(const SearchProblem& problem, const SearchSettings& settings) {
  return problem.constraint_count > 0 && SupportsInequalityConstraints(settings.algorithm);
}

// The Latin hypercube of starts 1..starts-1, made once per search and shared by
// its starts (each start used to make the whole of it: quadratic in starts).
std::shared_ptr<const std::vector<std::vector<double>>> StartDesign(int count, int dim, std::uint64_t seed) {
  struct Key {
    int count, dim;
    std::uint64_t seed;
    bool operator==(const Key&) const = default;
  };
  static std::mutex mutex;
  static std::optional<Key> key;
  static std::shared_ptr<const std::vector<std::vector<double>>> design;
  std::lock_guard lock(mutex);
  if (!key || !(*key == Key{count, dim, seed})) {
    design = std::make_shared<const std::vector<std::vector<double>>>(LatinHypercube(count, dim, seed));
    key = Key{count, dim, seed};
  }
  return design;
}

}  // namespace

StartRun RunStart(const SearchProblem& problem, const std::vector<SearchVariable>& variables,
                  const SearchSettings& settings, int s, const std::atomic<bool>* interrupted,
                  const std::function<void(const EvaluationRecord&)>& on_evaluation) {
  Validate(variables, settings);
  if (s < 0 || s >= settings.starts) throw std::invalid_argument("search: no start " + std::to_string(s));
  const unsigned n = static_cast<unsigned>(variables.size());
  std::vector<double> u0;
  if (s == 0) {
    for (const SearchVariable& v : variables) u0.push_back(ToU(v, v.initial));
  } else {
    u0 = StartDesign(settings.starts - 1, static_cast<int>(n), settings.seed)->at(s - 1);
  }

  StartContext c;
  c.problem = &problem;
  c.variables = &variables;
  c.settings = &settings;
  c.interrupted = interrupted;
  c.on_evaluation = &on_evaluation;
  c.native = NativeConstraints(problem, settings);
  c.start = s;
  // NLopt's generator is per thread: seed it for this start only.
  nlopt_srand(static_cast<unsigned long>(settings.seed + kStartSeedStride * s));
  OptPtr opt = MakeOptimizer(AlgorithmOf(settings.algorithm), n, settings);
  OptPtr local_opt(nullptr, &nlopt_destroy);
  if (NeedsLocalOptimizer(settings.algorithm)) {
    local_opt = MakeOptimizer(AlgorithmOf(settings.local_algorithm), n, settings);
    Check(nlopt_set_local_optimizer(opt.get(), local_opt.get()), "local optimiser");
  }
  c.opt = opt.get();
  Check(nlopt_set_maxeval(opt.get(), static_cast<int>(settings.max_evals)), "max_evals");
  if (settings.max_time > 0) Check(nlopt_set_maxtime(opt.get(), settings.max_time), "max_time");
  Check(nlopt_set_initial_step1(opt.get(), kInitialStep), "initial step");
  Check(nlopt_set_min_objective(opt.get(), &ObjectiveCallback, &c), "objective");
  if (c.native) {
    const std::vector<double> tol(problem.constraint_count, kConstraintTolerance);
    Check(nlopt_add_inequality_mconstraint(opt.get(), problem.constraint_count, &ConstraintCallback, &c,
                                           tol.data()),
          "constraints");
  }
  std::vector<double> u = u0;
  double f = 0;
  const nlopt_result code = nlopt_optimize(opt.get(), u.data(), &f);
  if (c.error) std::rethrow_exception(c.error);

  StartRun run;
  run.outcome.start = s;
  for (unsigned i = 0; i < n; ++i) run.outcome.x0.push_back(ToX(variables[i], u0[i]));
  run.outcome.nlopt_code = code;
  run.outcome.message = NloptResultMessage(code);
  if (c.proposal_fault) {
    run.outcome.proposal_fault = true;
    run.outcome.message = "stopped: the optimiser proposed a point that is not a number (an evaluation fault; "
                          "the start keeps its evaluations)";
  }
  run.outcome.evaluations = static_cast<long>(c.history.size());
  run.history = std::move(c.history);
  run.interrupted = c.was_interrupted;
  return run;
}

SearchResult Search(const SearchProblem& problem, const std::vector<SearchVariable>& variables,
                    const SearchSettings& settings, const std::atomic<bool>* interrupted,
                    const std::function<void(const EvaluationRecord&)>& on_evaluation,
                    const StartRunner& runner,
                    const std::function<void(const StartRun&)>& on_start_done) {
  Validate(variables, settings);
  std::vector<StartRun> runs;
  if (runner) {
    runs = runner(settings.starts);
  } else {
    runs.resize(settings.starts);
    ParallelFor(settings.starts, settings.jobs, [&](long s) {
      runs[s] = RunStart(problem, variables, settings, static_cast<int>(s), interrupted, on_evaluation);
      if (on_start_done) on_start_done(runs[s]);
    });
  }
  std::sort(runs.begin(), runs.end(),
            [](const StartRun& a, const StartRun& b) { return a.outcome.start < b.outcome.start; });
  if (static_cast<int>(runs.size()) != settings.starts)
    throw std::logic_error("search: the start runner returned the wrong number of starts");

  SearchResult result;
  result.native_constraints = NativeConstraints(problem, settings);
  for (StartRun& run : runs) {
    result.interrupted = result.interrupted || run.interrupted;
    result.starts.push_back(std::move(run.outcome));
    for (EvaluationRecord& rec : run.history) result.history.push_back(std::move(rec));
  }
  if (result.history.empty()) {
    if (result.interrupted) throw Interrupted("search: interrupted before the first evaluation");
    throw std::runtime_error("search: no evaluation was made");
  }
  const EvaluationRecord* best = &result.history.front();
  for (const EvaluationRecord& rec : result.history)
    if (Better(rec, *best)) best = &rec;
  result.best = *best;
  result.best_x = best->x;
  return result;
}

}  // namespace afcis
