#include "engine/tune_spec.h"

#include "study/section_reader.h"
#include "study/study_error.h"
#include "study/study_keys.h"
#include "engine/variable_range.h"

namespace afcis {
namespace {

const toml::table* TableAt(const Study& study, std::string_view path) {
  const auto view = study.document.at_path(path);
  if (!view) return nullptr;
  if (!view.is_table())
    throw StudyError(NodeSubject(*view.node(), path, study.source.string()) + ": must be a table [" +
                     std::string(path) + "]");
  return view.as_table();
}

std::vector<std::string> MetricNames() {
  std::vector<std::string> names;
  for (const MetricInfo& m : kMetricTable) names.emplace_back(m.name);
  return names;
}

}  // namespace

ObjectiveSpec ReadObjectiveSpec(const Study& study) {
  const std::string file = study.source.string();
  ObjectiveSpec spec;
  SectionReader obj(TableAt(study, "objective"), "objective", file);
  if (const toml::node* w = obj.Node("weights")) {
    const toml::table* weights = w->as_table();
    if (!weights || weights->empty())
      obj.Fail(*w, "weights", "must be a table of metric = weight, e.g. { rms_body_acc = 1.0 }");
    SectionReader wr(weights, "objective.weights", file);
    for (const auto& [key, value] : *weights) {
      const auto metric = FindMetric(key.str());
      if (!metric) {
        std::string names;
        for (const std::string& n : MetricNames()) names += (names.empty() ? "" : ", ") + n;
        wr.Fail(value, key.str(), "not a metric; metrics: " + names);
      }
      spec.terms.push_back({*metric, wr.Number(key.str(), 0, 0, 1e9, "")});
    }
  } else {
    spec.terms.push_back({*FindMetric("rms_body_acc"), 1.0});
  }
  spec.normalise = obj.Bool("normalise", true);
  spec.aggregate = obj.Text("aggregate", "mean", {"mean", "max"}) == "max" ? Aggregate::kMax
                                                                           : Aggregate::kMean;
  spec.divergence_penalty = obj.Number("divergence_penalty", 1e3, 0, 1e300, "", true);
  obj.Node("scenarios");  // read by ReadScenarios
  obj.Finish();

  if (const auto view = study.document.at_path("constraints")) {
    const toml::array* array = view.as_array();
    if (!array || !array->is_array_of_tables())
      throw StudyError(NodeSubject(*view.node(), "constraints", file) +
                       ": must be [[constraints]] tables with metric and max");
    for (std::size_t i = 0; i < array->size(); ++i) {
      SectionReader c(array->at(i).as_table(), "constraints[" + std::to_string(i) + "]", file);
      const std::string name = c.Text("metric", "", MetricNames());
      const std::optional<double> max = c.OptionalNumber("max");
      if (name.empty() || !max)
        throw StudyError(NodeSubject(*array->at(i).as_table(), "constraints[" + std::to_string(i) + "]", file) +
                         ": needs metric = \"...\" and max = <number> (metric <= max)");
      c.Finish();
      spec.constraints.push_back({*FindMetric(name), *max});
    }
  }
  return spec;
}

std::vector<NamedStudy> ReadScenarios(const Study& study) {
  std::vector<NamedStudy> scenarios = ReadNamedStudies(study, "objective.scenarios");
  if (scenarios.empty()) scenarios.push_back({"nominal", nlohmann::json::object(), study});
  return scenarios;
}

TuneSpec ReadTuneSpec(const Study& study) {
  const std::string file = study.source.string();
  TuneSpec spec;
  spec.objective = ReadObjectiveSpec(study);
  spec.scenarios = ReadScenarios(study);

  const toml::table* tune_table = TableAt(study, "tune");
  if (!tune_table)
    throw StudyError(file + ": kind = \"tune\" needs a [tune] section with [[tune.variables]]");
  SectionReader tune(tune_table, "tune", file);
  SearchSettings& s = spec.search;
  s.algorithm = tune.Text("algorithm", s.algorithm);
  if (!IsSupportedAlgorithm(s.algorithm))
    tune.Fail(*tune_table->get("algorithm"), "algorithm",
              "not a derivative-free NLopt algorithm; use e.g. LN_BOBYQA, LN_COBYLA, LN_SBPLX, "
              "LN_NELDERMEAD, GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, GN_ESCH, G_MLSL_LDS, AUGLAG");
  s.local_algorithm = tune.Text("local_algorithm", s.local_algorithm);
  if (!s.local_algorithm.starts_with("LN_"))
    tune.Fail(*tune_table->get("local_algorithm"), "local_algorithm",
              "must be a local derivative-free NLopt algorithm (LN_...), e.g. LN_BOBYQA");
  s.max_evals = tune.Integer("max_evals", s.max_evals, 1, 100000000);
  s.max_time = tune.Number("max_time", s.max_time, 0, 1e7, "s");
  s.ftol_rel = tune.Number("ftol_rel", s.ftol_rel, 0, 1, "");
  s.xtol_rel = tune.Number("xtol_rel", s.xtol_rel, 0, 1, "");
  s.starts = static_cast<int>(tune.Integer("starts", s.starts, 1, 100000));
  s.seed = static_cast<std::uint64_t>(tune.Integer("seed", 1, 0, 1L << 53));
  s.penalty_weight = tune.Number("penalty_weight", s.penalty_weight, 0, 1e12, "");

  const toml::array* array = &VariableTables(tune, "tune", file, "path, lower, upper");
  tune.Finish();
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string where = "tune.variables[" + std::to_string(i) + "]";
    const toml::table& entry = *array->at(i).as_table();
    SectionReader v(&entry, where, file);
    SearchVariable var;
    var.name = v.Text("path", "");
    RejectRepeatedPath(paths, var.name, entry, where, file);
    paths.push_back(var.name);
    const KeySpec& key = VariableKey(entry, where, study, var.name, /*numeric_only=*/true,
                                     "must name a numeric study key, e.g. \"controller.kp\"");
    const VariableRange range =
        ReadVariableRange(v, entry, where, file, var.name, key, /*allow_equal=*/false);
    var.lower = range.lower;
    var.upper = range.upper;
    var.log_scale = range.log_scale;
    var.initial = v.Number("initial", GetNumber(study.config, var.name), var.lower, var.upper,
                           key.unit);
    if (var.initial < var.lower || var.initial > var.upper)
      throw StudyError(NodeSubject(entry, where, file) + ": the study's " + var.name + " = " +
                       FormatNumber(var.initial) + " is outside [lower, upper]; set initial");
    v.Finish();
    spec.variables.push_back(var);
  }
  return spec;
}

PointValues SearchPoint(const std::vector<SearchVariable>& variables, std::span<const double> x) {
  PointValues point;
  point.reserve(variables.size());
  for (std::size_t i = 0; i < variables.size(); ++i) point.push_back({variables[i].name, x[i], {}});
  return point;
}

}  // namespace afcis
