// afcis.simulate_many: given points of study keys, every metric per point, as
// `afcis run` computes a sweep: the points become a sweep over those keys (each
// value its own coordinate) and run through EvaluateSweepChunk, the sweep's own
// chunk evaluation (batched kernel on a fixed road, a shared passive baseline
// for an objective where the sweep shares one), chunks of 32 over `jobs`
// threads. Point i depends on i alone, so the numbers are the CLI sweep's,
// bit for bit, for any jobs. Ctrl-C stops handing out chunks (KeyboardInterrupt).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "app/study_checks.h"
#include "app/sweep_command.h"
#include "base/json.h"
#include "base/number_text.h"
#include "base/parallel_for.h"
#include "bindings.h"
#include "engine/study_point.h"
#include "interruptible.h"
#include "py_study.h"
#include "study/study_error.h"
#include "study/study_keys.h"
#include "engine/sweep_spec.h"
#include "engine/tune_spec.h"

namespace afcis::python {

namespace py = pybind11;

namespace {

constexpr long kChunk = 32;  // points per work unit, as a sweep's default chunk

std::string Where(const std::string& path) { return "simulate_many: points[\"" + path + "\"]"; }

// One variable: numeric values become the coordinates of a linear [0, 1]
// variable (ValueAt(v, u) = 0 + u * 1 = u exactly); text values become the
// choices of a categorical one, each point at the centre of its choice's cell.
struct Column {
  SweepVariable variable;
  std::vector<double> u;
};

Column ReadColumn(const Study& study, const std::string& path, const py::handle& values) {
  const KeySpec* key = FindKey(path, study.config.road.type);
  if (!key || path.rfind("study.", 0) == 0 || path.rfind("metrics.", 0) == 0)
    throw StudyError(Where(path) + ": not a study key of the model, e.g. \"controller.kp\"");
  Column col;
  col.variable.path = path;
  col.variable.lower = 0.0;
  col.variable.upper = 1.0;
  const py::module_ numpy = py::module_::import("numpy");
  // Values numpy would read otherwise than they are: a masked array's masked
  // entries (asarray drops the mask), complex numbers (the imaginary part).
  if (numpy.attr("ma").attr("isMaskedArray")(values).cast<bool>() &&
      numpy.attr("ma").attr("is_masked")(values).cast<bool>())
    throw StudyError(Where(path) + ": a masked array with masked values: they are no values (fill or drop them)");
  const py::array as_array = numpy.attr("asarray")(values);
  const char kind = as_array.dtype().kind();
  if (kind == 'c') throw StudyError(Where(path) + ": complex values: a study key takes real numbers");
  if (as_array.ndim() != 1) throw StudyError(Where(path) + ": must be a 1-D sequence of values");
  if (kind == 'U' || kind == 'S' || kind == 'O') {
    std::vector<std::string> texts;
    for (py::handle v : values) texts.push_back(py::str(v).cast<std::string>());
    if (key->Numeric()) {
      // Numbers as text, as points.csv gives a categorical numeric key ("road.seed": "2").
      py::list numbers;
      for (std::size_t i = 0; i < texts.size(); ++i) {
        std::size_t used = 0;
        double x = 0;
        try {
          x = std::stod(texts[i], &used);
        } catch (const std::exception&) {
        }
        // Decimal text only: std::stod also reads "0x10" (16) and "inf".
        if (used == 0 || used != texts[i].size() ||
            texts[i].find_first_not_of("0123456789+-.eE") != std::string::npos)
          throw StudyError(Where(path) + "[" + std::to_string(i) + "] = \"" + texts[i] + "\": " + path +
                           " takes numbers");
        numbers.append(x);
      }
      return ReadColumn(study, path, numbers);
    }
    for (std::size_t i = 0; i < texts.size(); ++i) {
      if (const auto why = key->CheckText(texts[i]))
        throw StudyError(Where(path) + "[" + std::to_string(i) + "] = \"" + texts[i] + "\": " + *why);
      if (std::find(col.variable.choices.begin(), col.variable.choices.end(), texts[i]) ==
          col.variable.choices.end())
        col.variable.choices.push_back(texts[i]);
    }
    const double n = static_cast<double>(col.variable.choices.size());
    for (const std::string& t : texts) {
      const auto at = std::find(col.variable.choices.begin(), col.variable.choices.end(), t);
      col.u.push_back((static_cast<double>(at - col.variable.choices.begin()) + 0.5) / n);
    }
    return col;
  }
  if (!key->Numeric())
    throw StudyError(Where(path) + ": " + path + " takes text (" + key->RangeText() + "), not numbers");
  const auto numbers = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(as_array);
  if (!numbers) throw StudyError(Where(path) + ": values must be numbers");
  for (py::ssize_t i = 0; i < numbers.size(); ++i) {
    const double x = numbers.at(i);
    if (const auto why = key->CheckNumber(x))
      throw StudyError(Where(path) + "[" + std::to_string(i) + "] = " + FormatNumber(x) + ": " + *why);
    col.u.push_back(x);
  }
  return col;
}

struct Points {
  SweepSpec spec;
  std::vector<std::vector<double>> u;  // [point][variable]
};

Points ReadPoints(const Study& study, const py::dict& points) {
  if (points.size() == 0) throw StudyError("simulate_many: points must map at least one study key to values");
  Points p;
  std::vector<Column> columns;
  for (auto [key, values] : points) columns.push_back(ReadColumn(study, py::str(key).cast<std::string>(), values));
  const std::size_t n = columns.front().u.size();
  for (const Column& c : columns)
    if (c.u.size() != n)
      throw StudyError("simulate_many: points[\"" + c.variable.path + "\"] has " + std::to_string(c.u.size()) +
                       " values, points[\"" + columns.front().variable.path + "\"] " + std::to_string(n) +
                       ": every key needs one value per point");
  // Each point holds its coordinates, its catalogue row (parameters and
  // metrics as JSON, about 2 KiB) and its results: refused past the CLI's
  // default memory limit (half the physical memory) before anything is made.
  const double bytes = static_cast<double>(n) * (2048.0 + 64.0 * static_cast<double>(columns.size()));
  if (bytes > static_cast<double>(DefaultMemoryLimit()))
    throw StudyError("simulate_many: " + std::to_string(n) + " points need about " +
                     SignificantText(bytes / (1 << 30), 3) + " GiB of memory, more than the limit of " +
                     SignificantText(static_cast<double>(DefaultMemoryLimit()) / (1 << 30), 3) +
                     " GiB (half the physical memory): pass fewer points per call");
  p.u.assign(n, std::vector<double>(columns.size()));
  for (std::size_t v = 0; v < columns.size(); ++v) {
    p.spec.variables.push_back(columns[v].variable);
    for (std::size_t i = 0; i < n; ++i) p.u[i][v] = columns[v].u[i];
  }
  p.spec.metrics.assign(kMetricTable.begin(), kMetricTable.end());
  if (study.document.contains("objective") || study.document.contains("constraints"))
    p.spec.objective = ReadObjectiveSpec(study);
  p.spec.chunk = kChunk;
  // Bad points before any simulation, as `afcis run` refuses them (Nyquist, bands).
  for (std::size_t i = 0; i < n; ++i) {
    const std::string subject = "simulate_many: point " + std::to_string(i) + " " +
                                PointParametersJson(p.spec.variables, p.u[i]);
    SimulationConfig config;
    try {
      config = ConfigAtPoint(study, SweepPoint(p.spec.variables, p.u[i], study.config.road.type));
    } catch (const StudyError& e) {
      throw StudyError(subject + ": " + e.what());
    } catch (const DesignError& e) {
      throw StudyError(subject + ": " + e.what());
    }
    if (auto conflict = FindKeyConflict(config, study.psd))
      throw StudyError(subject + ": " + conflict->key + " = " + FormatNumber(conflict->value) + ": " +
                       conflict->requirement);
  }
  return p;
}

py::dict Columns(const SweepSpec& spec, const std::vector<EvaluationRow>& rows) {
  const py::ssize_t n = static_cast<py::ssize_t>(rows.size());
  std::vector<py::array_t<double>> metrics;
  for (std::size_t k = 0; k < spec.metrics.size(); ++k) metrics.emplace_back(n);
  py::array_t<double> objective(n), divergence_time(n);
  py::array_t<bool> feasible(n), diverged(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const EvaluationRow& r = rows[i];
    const nlohmann::json m = nlohmann::json::parse(r.metrics);
    for (std::size_t k = 0; k < spec.metrics.size(); ++k) {
      const nlohmann::json& v = m.at(std::string(spec.metrics[k].name));
      metrics[k].mutable_at(i) = v.is_number() ? v.get<double>() : std::nan("");  // JSON has no NaN
    }
    objective.mutable_at(i) = r.objective;
    feasible.mutable_at(i) = r.feasible;
    diverged.mutable_at(i) = r.diverged;
    divergence_time.mutable_at(i) = m.value("divergence_time_s", std::nan(""));
  }
  py::dict out;
  for (std::size_t k = 0; k < spec.metrics.size(); ++k) out[py::str(std::string(spec.metrics[k].name))] = metrics[k];
  if (spec.objective) out["objective"] = objective;
  out["feasible"] = feasible;
  out["diverged"] = diverged;
  out["divergence_time_s"] = divergence_time;
  return out;
}

py::dict SimulateMany(const PyStudy& s, const py::dict& points, std::optional<int> jobs) {
  const std::shared_ptr<const Study> study = s.Get();
  if (jobs && *jobs < 1) throw StudyError("simulate_many: jobs = " + std::to_string(*jobs) + ": must be >= 1");
  const Points p = ReadPoints(*study, points);
  const long n = static_cast<long>(p.u.size());
  std::vector<std::vector<long>> chunks;
  for (long i = 0; i < n; ++i) {
    if (i % kChunk == 0) chunks.emplace_back();
    chunks.back().push_back(i);
  }
  std::vector<std::vector<EvaluationRow>> results(chunks.size());
  RunInterruptible([&](const std::atomic<bool>& stop) {
    ParallelFor(static_cast<long>(chunks.size()), jobs.value_or(DefaultJobs()), [&](long c) {
      if (stop.load(std::memory_order_relaxed)) return;
      results[c] = EvaluateSweepChunk(*study, p.spec, p.u, chunks[c]);
    });
  });
  std::vector<EvaluationRow> rows;
  rows.reserve(static_cast<std::size_t>(n));
  for (auto& chunk_rows : results)
    for (EvaluationRow& r : chunk_rows) rows.push_back(std::move(r));
  return Columns(p.spec, rows);
}

}  // namespace

void RegisterSimulateMany(py::module_& m) {
  m.def("_simulate_many", &SimulateMany, py::arg("study"), py::arg("points"), py::arg("jobs") = py::none());
}

}  // namespace afcis::python
