#include "engine/sweep_spec.h"

#include "base/json.h"
#include "study/section_reader.h"
#include "study/study_error.h"
#include "study/study_keys.h"
#include "engine/tune_spec.h"
#include "engine/variable_range.h"

namespace afcis {

SweepSpec ReadSweepSpec(const Study& study) {
  const std::string file = study.source.string();
  const auto view = study.document.at_path("sweep");
  if (!view || !view.is_table())
    throw StudyError(file + ": kind = \"sweep\" needs a [sweep] section with [[sweep.variables]]");
  SectionReader r(view.as_table(), "sweep", file);
  SweepSpec spec;
  const std::string method = r.Text("method", "grid", {"grid", "lhs", "sobol", "random"});
  spec.design.method = method == "grid"    ? SweepMethod::kGrid
                       : method == "lhs"   ? SweepMethod::kLhs
                       : method == "sobol" ? SweepMethod::kSobol
                                           : SweepMethod::kRandom;
  spec.design.samples = r.Integer("samples", 100, 1, 1L << 40);
  spec.design.seed = static_cast<std::uint64_t>(r.Integer("seed", 1, 0, 1L << 53));
  spec.chunk = r.Integer("chunk", spec.chunk, 1, 1000000);
  if (const toml::node* m = r.Node("metrics")) {
    const toml::array* a = m->as_array();
    if (!a || a->empty()) r.Fail(*m, "metrics", "must be a list of metric names");
    for (const toml::node& e : *a) {
      const auto name = e.value<std::string>();
      const auto info = name ? FindMetric(*name) : std::nullopt;
      if (!info) r.Fail(e, "metrics", "every entry must be a metric name of docs/model.md section 7");
      // A repeated name would give repeated points.csv columns (a million of them take minutes).
      for (const MetricInfo& earlier : spec.metrics)
        if (earlier.name == info->name) r.Fail(e, "metrics", "\"" + *name + "\" is listed twice (each metric once)");
      spec.metrics.push_back(*info);
    }
  } else {
    spec.metrics.assign(kMetricTable.begin(), kMetricTable.end());
  }
  const toml::array* array = &VariableTables(r, "sweep", file, "path and lower/upper or values");
  r.Finish();

  std::vector<std::string> paths;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string where = "sweep.variables[" + std::to_string(i) + "]";
    const toml::table& entry = *array->at(i).as_table();
    SectionReader v(&entry, where, file);
    SweepVariable var;
    var.path = v.Text("path", "");
    RejectRepeatedPath(paths, var.path, entry, where, file);
    paths.push_back(var.path);
    const KeySpec& key =
        VariableKey(entry, where, study, var.path, /*numeric_only=*/false,
                    "must name a study key of the model, e.g. \"controller.mass_estimate\"");
    if (const toml::node* values = v.Node("values")) {
      const toml::array* a = values->as_array();
      if (!a || a->empty()) v.Fail(*values, "values", "must be a non-empty list");
      for (const toml::node& e : *a) {
        std::string text;
        if (auto s = e.value<std::string>()) text = *s;
        else if (auto d = e.value<double>()) text = FormatNumber(*d);
        else v.Fail(e, "values", "entries must be text or numbers");
        const auto why = key.Numeric() ? key.CheckNumber(std::stod(text)) : key.CheckText(text);
        if (why) v.Fail(e, "values", text + ": " + *why);
        var.choices.push_back(text);
      }
    } else {
      if (!key.Numeric())
        v.Fail(entry, "path", var.path + " takes text: give values = [...]");
      const VariableRange range =
          ReadVariableRange(v, entry, where, file, var.path, key, /*allow_equal=*/true);
      var.lower = range.lower;
      var.upper = range.upper;
      var.log_scale = range.log_scale;
      var.count = static_cast<int>(v.Integer("count", 5, 1, 1000000));
    }
    v.Finish();
    spec.variables.push_back(var);
  }
  if (study.document.contains("objective") || study.document.contains("constraints"))
    spec.objective = ReadObjectiveSpec(study);
  return spec;
}

PointValues SweepPoint(const std::vector<SweepVariable>& variables, const std::vector<double>& u,
                       RoadType road) {
  PointValues point;
  point.reserve(variables.size());
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const SweepVariable& v = variables[i];
    if (v.choices.empty()) {
      point.push_back({v.path, ValueAt(v, u[i]), {}});
      continue;
    }
    const std::string& choice = v.choices[ChoiceAt(v, u[i])];
    const KeySpec* key = FindKey(v.path, road);
    if (key && key->Numeric()) point.push_back({v.path, std::stod(choice), {}});
    else point.push_back({v.path, 0, choice});
    if (v.path == "road.type") road = RoadTypeFromName(choice).value_or(road);  // for later keys
  }
  return point;
}

std::string PointParametersJson(const std::vector<SweepVariable>& variables, const std::vector<double>& u) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const SweepVariable& v = variables[i];
    if (v.choices.empty()) j[v.path] = ValueAt(v, u[i]);
    else j[v.path] = v.choices[ChoiceAt(v, u[i])];
  }
  return j.dump();
}

}  // namespace afcis
