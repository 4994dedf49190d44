#include "engine/fit_spec.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>

#include "base/join.h"
#include "base/number_text.h"
#include "study/csv_table.h"
#include "study/section_reader.h"
#include "study/study_error.h"
#include "study/study_keys.h"

namespace afcis {
namespace {

constexpr double kUniformTolerance = 1e-9;  // relative, on every time step

std::vector<std::string> ParameterNames() {
  std::vector<std::string> names;
  for (HydraulicParameter p : kHydraulicParameters) names.emplace_back(HydraulicParameterName(p));
  return names;
}

template <typename Range>
std::string Quoted(const Range& names) {
  std::vector<std::string> q;
  for (const auto& n : names) q.push_back("\"" + std::string(n) + "\"");
  return Join(q);
}

class FitReader {
 public:
  explicit FitReader(const Study& study) : study_(study), file_(study.source.string()) {}

  FitSpec Read() {
    const toml::node* node = study_.document.get("fit");
    if (node == nullptr)
      throw StudyError(file_ +
                       ": study.kind = \"fit\" needs a [fit] section (traces, parameters; "
                       "see `afcis validate` and src/app/fit_command.h)");
    if (!node->is_table())
      throw StudyError(NodeSubject(*node, "fit", file_) + ": must be a table [fit]");
    table_ = node->as_table();
    SectionReader r(table_, "fit", file_);
    FitSpec spec;
    spec.mode = r.Text("mode", "actuator", {"actuator", "vehicle"}) == "vehicle"
                    ? FitMode::kVehicle
                    : FitMode::kActuator;
    spec.traces = Traces(r, "traces", spec.mode, /*required=*/true);
    spec.holdout = Traces(r, "holdout", spec.mode, /*required=*/false);
    spec.parameters = Parameters(r);
    spec.signals = Signals(r, spec.mode);
    const std::string loss = r.Text("loss", "none", {"none", "huber", "cauchy"});
    spec.loss = loss == "huber"    ? FitLoss::kHuber
                : loss == "cauchy" ? FitLoss::kCauchy
                                   : FitLoss::kNone;
    spec.loss_scale = r.Number("loss_scale", 0.05, 0, 1e6, "(signal RMS)", /*lower_open=*/true);
    spec.jacobian = r.Text("jacobian", "autodiff", {"autodiff", "numeric"}) == "numeric"
                        ? FitJacobian::kNumeric
                        : FitJacobian::kAutodiff;
    spec.lower_factor = r.Number("lower_factor", 1e-2, 0, 1, "", /*lower_open=*/true);
    spec.upper_factor = r.Number("upper_factor", 1e2, 1, 1e6, "");
    spec.max_iterations = static_cast<int>(r.Integer("max_iterations", 100, 1, 10000));
    for (const char* key : {"substeps", "initial_state"}) {
      const toml::node* n = r.Node(key);
      if (n != nullptr && spec.mode == FitMode::kVehicle)
        r.Fail(*n, key,
               "applies to mode = \"actuator\" only (vehicle mode re-simulates with the trace "
               "study's simulation.substeps, from rest)");
    }
    spec.substeps = static_cast<int>(r.Integer("substeps", 2, 1, 1000));
    spec.initial_from_trace = r.Text("initial_state", "trace", {"trace", "rest"}) == "trace";
    r.Finish();
    return spec;
  }

 private:
  [[noreturn]] void Fail(const toml::node& node, const std::string& path,
                         const std::string& rule) const {
    throw StudyError(NodeSubject(node, path, file_) + ": " + rule);
  }

  std::vector<FitTraceSource> Traces(SectionReader& r, const char* key, FitMode mode, bool required) {
    const std::string path = std::string("fit.") + key;
    const std::string entry_form =
        "\"data/a.csv\" or { path = \"data/a.csv\"" +
        std::string(mode == FitMode::kVehicle ? ", study = \"data/gen_a.toml\"" : "") + " }";
    const toml::node* node = r.Node(key);
    std::vector<FitTraceSource> out;
    if (node == nullptr) {
      if (required)
        throw StudyError(NodeSubject(*table_, "fit", file_) + ": " + path +
                         " is required: an array of reference trace files, each " + entry_form);
      return out;
    }
    const toml::array* array = node->as_array();
    if (array == nullptr || (required && array->empty()))
      Fail(*node, path,
           std::string(required ? "must be a non-empty array" : "must be an array") +
               " of trace files, each " + entry_form);
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& entry = *array->get(i);
      FitTraceSource src;
      src.node = &entry;
      src.where = path + "[" + std::to_string(i) + "]";
      if (const auto* s = entry.as_string()) {
        src.label = s->get();
      } else if (const auto* t = entry.as_table()) {
        SectionReader e(t, src.where, file_);
        src.label = e.Text("path", "");
        if (src.label.empty()) Fail(entry, src.where, "needs path = \"...\" (the trace file)");
        const toml::node* study = e.Node("study");
        if (study != nullptr && mode != FitMode::kVehicle)
          e.Fail(*study, "study",
                 "applies to mode = \"vehicle\" only (actuator mode is driven by the trace's "
                 "own measured inputs)");
        if (const std::string s = e.Text("study", ""); !s.empty()) src.study = study_.base_dir / s;
        e.Finish();
      } else {
        Fail(entry, src.where, "must be a trace file: " + entry_form);
      }
      if (src.label.empty()) Fail(entry, src.where, "must not be empty (a trace file)");
      src.file = study_.base_dir / src.label;
      out.push_back(std::move(src));
    }
    return out;
  }

  std::vector<HydraulicParameter> Parameters(SectionReader& r) {
    const std::string allowed = Quoted(ParameterNames());
    const toml::node* node = r.Node("parameters");
    if (node == nullptr)
      throw StudyError(NodeSubject(*table_, "fit", file_) +
                       ": fit.parameters is required: a non-empty array of " + allowed);
    const toml::array* array = node->as_array();
    if (array == nullptr || array->empty())
      Fail(*node, "fit.parameters", "must be a non-empty array of distinct names from " + allowed);
    std::vector<HydraulicParameter> out;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& entry = *array->get(i);
      const std::string where = "fit.parameters[" + std::to_string(i) + "]";
      const auto* s = entry.as_string();
      const auto p = s ? HydraulicParameterFromName(s->get()) : std::nullopt;
      if (!p) Fail(entry, where, "must be one of " + allowed);
      for (HydraulicParameter q : out)
        if (q == *p) Fail(entry, where, "listed twice (the names must be distinct)");
      const double start = ParameterValue(study_.config.actuator, *p);
      if (!(start > 0.0))
        Fail(entry, where,
             "actuator." + s->get() + " = " + FormatNumber(start) +
                 " cannot start a fit in log space: set actuator." + s->get() + " > 0");
      out.push_back(*p);
    }
    return out;
  }

  std::vector<std::pair<TraceColumn, double>> Signals(SectionReader& r, FitMode mode) {
    const std::vector<std::string_view> signals = FittableSignals(mode);
    const std::vector<std::string> allowed(signals.begin(), signals.end());
    const std::string rule =
        "must be one of " + Quoted(allowed) + " (mode = \"" + FitModeName(mode) + "\")";
    const toml::node* one = r.Node("signal");
    const toml::node* many = r.Node("signals");
    if (one != nullptr && many != nullptr)
      Fail(*many, "fit.signals", "give either signal = \"...\" or [[fit.signals]], not both");
    if (many == nullptr) {
      const std::string name = r.Text("signal", "force_n");
      const auto column = FindTraceColumn(name);
      if (!column || std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        Fail(*one, "fit.signal", rule);
      return {{*column, 1.0}};
    }
    const toml::array* array = many->as_array();
    if (array == nullptr || array->empty() || !array->is_array_of_tables())
      Fail(*many, "fit.signals",
           "must be [[fit.signals]] tables with name = \"force_n\" and an optional weight");
    std::vector<std::pair<TraceColumn, double>> out;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::string where = "fit.signals[" + std::to_string(i) + "]";
      SectionReader e(array->get(i)->as_table(), where, file_);
      const std::string name = e.Text("name", "", allowed);
      if (name.empty()) Fail(*array->get(i), where, "needs name = \"...\": " + rule.substr(5));
      const TraceColumn column = *FindTraceColumn(name);
      for (const auto& [c, w] : out)
        if (c == column)
          Fail(*array->get(i)->as_table()->get("name"), where + ".name",
               "listed twice (each signal once)");
      const double weight = e.Number("weight", 1.0, 0, 1e12, "", /*lower_open=*/true);
      e.Finish();
      out.emplace_back(column, weight);
    }
    return out;
  }

  const Study& study_;
  std::string file_;
  const toml::table* table_ = nullptr;
};

// Throws StudyError at the first step that differs from the mean step.
void CheckUniform(const CsvTable& t, std::size_t column, const std::filesystem::path& file) {
  const std::vector<double>& v = t.values[column];
  const double dt = (v.back() - v.front()) / static_cast<double>(v.size() - 1);
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double step = v[k] - v[k - 1];
    if (std::abs(step - dt) <= kUniformTolerance * dt) continue;
    throw StudyError(file.string() + ":" + std::to_string(k + CsvTable::kFirstDataLine) +
                     ": column " + std::to_string(column + 1) + " \"" + t.columns[column] +
                     "\" = " + ShortestText(v[k]) + ": not uniformly sampled: the step from " +
                     ShortestText(v[k - 1]) + " is " + ShortestText(step) + " s, the mean step is " +
                     ShortestText(dt) + " s (a fit needs every step within 1e-9 relative of it)");
  }
}

class TraceLoader {
 public:
  TraceLoader(const Study& study, const FitSpec& spec) : study_(study), spec_(spec) {}

  ReferenceTrace Load(const FitTraceSource& src) {
    try {
      return LoadUnchecked(src);
    } catch (const StudyError& e) {
      throw StudyError(NodeSubject(*src.node, src.where, study_.source.string()) + ": " + e.what());
    }
  }

  std::vector<std::string> warnings;

 private:
  const Study& StudyFor(const FitTraceSource& src) {
    if (!src.study) return study_;
    const std::string key = src.study->lexically_normal().string();
    auto it = studies_.find(key);
    if (it == studies_.end()) it = studies_.emplace(key, LoadStudy(*src.study)).first;
    return it->second;
  }

  ReferenceTrace LoadUnchecked(const FitTraceSource& src) {
    const CsvTable t = ReadCsvTable(src.file);
    const std::string file = src.file.string();
    const std::size_t time = t.Column("time_s");
    if (t.RowCount() < 4)
      throw StudyError(file + ": " + std::to_string(t.RowCount()) +
                       " data rows: a fit needs at least 4 samples");
    CheckStrictlyIncreasing(t, time, src.file);
    CheckUniform(t, time, src.file);
    ReferenceTrace r;
    r.label = src.label;
    r.time = t.values[time];
    for (const auto& [column, weight] : spec_.signals) {
      MeasuredSignal s;
      s.column = column;
      s.weight = weight;
      s.values = t.values[t.Column(TraceColumnName(column))];
      double sum2 = 0;
      for (double v : s.values) sum2 += v * v;
      if (!(sum2 > 0.0))
        throw StudyError(file + ": column \"" + std::string(TraceColumnName(column)) +
                         "\" is zero in every row: nothing to fit (its RMS scales the residuals)");
      r.signals.push_back(std::move(s));
    }
    if (spec_.mode == FitMode::kActuator) {
      r.current = t.values[t.Column("current_a")];
      if (auto pv = t.FindColumn("piston_vel_mps")) {
        r.piston_velocity = t.values[*pv];
      } else {
        const auto vs = t.FindColumn("body_vel_mps");
        const auto vu = t.FindColumn("wheel_vel_mps");
        if (!vs || !vu)
          throw StudyError(file +
                           ": no piston velocity: needs a piston_vel_mps column, or "
                           "body_vel_mps and wheel_vel_mps (the columns are " +
                           Join(t.columns) + ")");
        r.piston_velocity.resize(t.RowCount());
        for (std::size_t k = 0; k < t.RowCount(); ++k)
          r.piston_velocity[k] = t.values[*vs][k] - t.values[*vu][k];
      }
      if (spec_.initial_from_trace) {
        if (auto p = t.FindColumn("pressure_pa"))
          r.initial_pressure = t.values[*p][0];
        else if (auto f = t.FindColumn("force_n"))
          r.initial_pressure = t.values[*f][0] / study_.config.actuator.area;
        if (auto x = t.FindColumn("spool_m")) r.initial_spool = t.values[*x][0];
      }
      return r;
    }
    const Study& source = StudyFor(src);
    r.config = source.config;
    const std::string name = source.source.string();
    if (r.config.controller.type == ControllerType::kPassive)
      throw StudyError(name +
                       ": controller.type = \"passive\" has no actuator: a vehicle-mode "
                       "fit needs \"pd\" or \"pd_afc\"");
    const long n = r.config.SampleCount();
    const double rate = r.config.controller.rate;
    const double dt = (r.time.back() - r.time.front()) / static_cast<double>(r.time.size() - 1);
    if (static_cast<long>(r.time.size()) != n + 1 || std::abs(r.time.front()) > 1e-9 / rate ||
        std::abs(dt * rate - 1.0) > kUniformTolerance)
      throw StudyError(file + ": " + std::to_string(r.time.size()) + " rows from t = " +
                       ShortestText(r.time.front()) + " s, step " + ShortestText(dt) + " s; " + name +
                       " simulates " + std::to_string(n + 1) + " samples from 0 s, step 1 / " +
                       "controller.rate = " + ShortestText(1.0 / rate) +
                       " s (simulation.duration = " + ShortestText(r.config.simulation.duration) +
                       " s): a vehicle-mode trace needs that sample grid");
    if (r.config.simulation.integrator != Integrator::kRk4)
      warnings.push_back(src.label + ": " + name +
                         " integrates with cvode; the fit re-simulates with RK4 (" +
                         std::to_string(r.config.simulation.substeps) + " substeps)");
    return r;
  }

  const Study& study_;
  const FitSpec& spec_;
  std::map<std::string, Study> studies_;
};

}  // namespace

FitSpec ReadFitSpec(const Study& study) { return FitReader(study).Read(); }

FitTraces LoadFitTraces(const Study& study, const FitSpec& spec) {
  TraceLoader loader(study, spec);
  FitTraces out;
  for (const FitTraceSource& s : spec.traces) out.traces.push_back(loader.Load(s));
  for (const FitTraceSource& s : spec.holdout) out.holdout.push_back(loader.Load(s));
  out.warnings = loader.warnings;
  return out;
}

}  // namespace afcis
