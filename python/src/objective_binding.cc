// afcis.Objective: the composite objective of a tune study over its
// [[tune.variables]], as `afcis run` gives it to NLopt (engine/tune_problem.h):
//   f(x) = J (objective.*),  g(x) = constraint values (<= 0 feasible),
//   merit(x) = J + penalty_weight * sum_c max(0, g_c)   (algorithms without
//   native constraints). A diverged run scores divergence_penalty and g = +1.
// With unit=True, x are the search's normalised coordinates u in [0, 1]^n
// (clamped as the CLI clamps them): x = lower + u (upper - lower), or
// lower (upper / lower)^u for a log variable. Evaluations release the GIL and
// may run from several threads; the last point's value is kept, so scipy's
// f(x) then g(x) at one x simulates once.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

#include "engine/tune_problem.h"
#include "bindings.h"
#include "py_study.h"
#include "study/study_error.h"

namespace afcis::python {

namespace py = pybind11;

namespace {

double ToX(const SearchVariable& v, double u) {
  return v.log_scale ? v.lower * std::pow(v.upper / v.lower, u) : v.lower + u * (v.upper - v.lower);
}

double ToU(const SearchVariable& v, double x) {
  return v.log_scale ? std::log(x / v.lower) / std::log(v.upper / v.lower) : (x - v.lower) / (v.upper - v.lower);
}

class PyObjective {
 public:
  PyObjective(const PyStudy& s, bool unit) : study_(s.Get()), unit_(unit) {
    py::gil_scoped_release release;  // the passive baselines are simulated here
    tune_ = std::make_unique<TuneProblem>(*study_, std::nullopt, 1);
  }

  ~PyObjective() { constructed_ = 0; }

  const std::vector<SearchVariable>& variables() const { return Checked().tune_->spec.variables; }
  bool unit() const { return Checked().unit_; }
  const TuneProblem& tune() const { return *Checked().tune_; }
  long evaluations() const {
    Checked();
    std::lock_guard lock(mutex_);
    return evaluations_;
  }

  // The study's values of the point x (in unit mode: u, clamped to [0, 1]).
  std::vector<double> StudyValues(const py::handle& x) const {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);
    if (!a || a.ndim() > 1 || static_cast<std::size_t>(a.size()) != variables().size())
      throw py::value_error("x must hold " + std::to_string(variables().size()) + " numbers, one per variable");
    std::vector<double> values(a.data(), a.data() + a.size());
    if (unit_)
      for (std::size_t i = 0; i < values.size(); ++i) values[i] = ToX(variables()[i], std::clamp(values[i], 0.0, 1.0));
    return values;
  }

  ProblemValue Evaluate(const py::handle& x) {
    const std::vector<double> values = StudyValues(x);
    {
      std::lock_guard lock(mutex_);
      if (last_ && values == last_x_) return *last_;
    }
    ProblemValue value;
    {
      py::gil_scoped_release release;
      value = tune_->problem.evaluate(values);
    }
    std::lock_guard lock(mutex_);
    ++evaluations_;
    last_x_ = values;
    last_ = value;
    return value;
  }

  double Merit(const ProblemValue& v) const {
    Checked();
    double violation = 0;
    for (double g : v.constraints) violation += std::max(0.0, g);
    return v.objective + tune_->spec.search.penalty_weight * violation;
  }

  static bool Feasible(const ProblemValue& v) {
    return !v.diverged && std::all_of(v.constraints.begin(), v.constraints.end(), [](double g) { return g <= 0.0; });
  }

 private:
  // pybind11 gives an instance that __new__ made without __init__ a C++ object
  // of uninitialised memory (allocated on first use): every member reached from
  // Python checks this mark first, which only the constructor sets (and the
  // destructor clears, so that reused memory does not pass).
  static constexpr std::uint64_t kConstructed = 0x6166636973'4f626aULL;
  const PyObjective& Checked() const {
    if (constructed_ != kConstructed)
      throw py::type_error("afcis.Objective was made by __new__ without __init__: use afcis.objective(study)");
    return *this;
  }

  std::uint64_t constructed_ = kConstructed;
  std::shared_ptr<const Study> study_;
  bool unit_;
  std::unique_ptr<TuneProblem> tune_;
  mutable std::mutex mutex_;
  std::vector<double> last_x_;
  std::optional<ProblemValue> last_;
  long evaluations_ = 0;
};

py::dict EvaluationDict(PyObjective& o, const py::handle& x) {
  const ProblemValue v = o.Evaluate(x);
  py::dict metrics;
  for (std::size_t m = 0; m < kMetricTable.size(); ++m) metrics[py::str(std::string(kMetricTable[m].name))] = v.extras[m];
  py::dict d;
  d["x"] = o.StudyValues(x);
  d["objective"] = v.objective;
  d["constraints"] = py::array_t<double>(v.constraints.size(), v.constraints.data());
  d["merit"] = o.Merit(v);
  d["feasible"] = PyObjective::Feasible(v);
  d["diverged"] = v.diverged;
  d["metrics"] = metrics;  // means over the scenarios
  return d;
}

std::vector<std::pair<double, double>> Bounds(const PyObjective& o) {
  std::vector<std::pair<double, double>> b;
  for (const SearchVariable& v : o.variables()) b.emplace_back(o.unit() ? 0.0 : v.lower, o.unit() ? 1.0 : v.upper);
  return b;
}

// The points the CLI's starts begin at: start 0 at the initial values (as the search maps
// them: ToX(ToU(initial)), which may differ in the last bit), the others from the seeded Latin hypercube.
std::vector<std::vector<double>> StartPoints(const PyObjective& o) {
  const SearchSettings& s = o.tune().spec.search;
  const auto& vars = o.variables();
  std::vector<std::vector<double>> starts;
  std::vector<double> u0;
  for (const SearchVariable& v : vars) u0.push_back(ToU(v, v.initial));
  starts.push_back(u0);
  if (s.starts > 1)
    for (const auto& u : LatinHypercube(s.starts - 1, static_cast<int>(vars.size()), s.seed)) starts.push_back(u);
  if (!o.unit())
    for (auto& p : starts)
      for (std::size_t i = 0; i < p.size(); ++i) p[i] = ToX(vars[i], p[i]);
  return starts;
}

}  // namespace

void RegisterObjective(py::module_& m) {
  py::class_<PyObjective>(m, "Objective", "The composite objective of a tune study (see afcis.objective).")
      .def(py::init<const PyStudy&, bool>(), py::arg("study"), py::kw_only(), py::arg("unit") = false)
      .def("__call__", [](PyObjective& o, const py::handle& x) { return o.Evaluate(x).objective; }, py::arg("x"))
      .def("constraints", [](PyObjective& o, const py::handle& x) {
             const ProblemValue v = o.Evaluate(x);
             return py::array_t<double>(v.constraints.size(), v.constraints.data());
           }, py::arg("x"))
      .def("merit", [](PyObjective& o, const py::handle& x) { return o.Merit(o.Evaluate(x)); }, py::arg("x"))
      .def("feasible", [](PyObjective& o, const py::handle& x) { return PyObjective::Feasible(o.Evaluate(x)); },
           py::arg("x"))
      .def("evaluate", &EvaluationDict, py::arg("x"))
      .def("study_values", [](const PyObjective& o, const py::handle& x) { return o.StudyValues(x); }, py::arg("x"))
      .def("start_points", &StartPoints)
      .def_property_readonly("names", [](const PyObjective& o) {
        std::vector<std::string> names;
        for (const SearchVariable& v : o.variables()) names.push_back(v.name);
        return names;
      })
      .def_property_readonly("bounds", &Bounds)
      .def_property_readonly("x0", [](const PyObjective& o) {
        // The study's initial values (in unit mode their coordinates u).
        std::vector<double> x0;
        for (const SearchVariable& v : o.variables()) x0.push_back(o.unit() ? ToU(v, v.initial) : v.initial);
        return x0;
      })
      .def_property_readonly("log_scale", [](const PyObjective& o) {
        std::vector<bool> log;
        for (const SearchVariable& v : o.variables()) log.push_back(v.log_scale);
        return log;
      })
      .def_property_readonly("unit", &PyObjective::unit)
      .def_property_readonly("constraint_names", [](const PyObjective& o) {
        std::vector<std::string> names;
        for (const MetricConstraint& c : o.tune().spec.objective.constraints)
          names.push_back(std::string(c.metric.name) + " <= " + py::repr(py::float_(c.max)).cast<std::string>());
        return names;
      })
      .def_property_readonly("penalty_weight", [](const PyObjective& o) { return o.tune().spec.search.penalty_weight; })
      .def_property_readonly("algorithm", [](const PyObjective& o) { return o.tune().spec.search.algorithm; })
      .def_property_readonly("evaluations", &PyObjective::evaluations);
}

}  // namespace afcis::python
