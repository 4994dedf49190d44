#include "engine/pareto_spec.h"

#include <cmath>

#include "base/number_text.h"
#include "study/section_reader.h"
#include "study/study_error.h"

namespace afcis {
namespace {

constexpr std::string_view kMethodNames[] = {"epsilon", "nsga2", "moead"};
constexpr const char* kPopulationKeys[] = {"islands", "population", "generations", "epoch", "migrants"};

std::string MetricList() {
  std::string names;
  for (const MetricInfo& m : kMetricTable) names += (names.empty() ? "" : ", ") + std::string(m.name);
  return names;
}

std::vector<MetricInfo> ReadObjectives(SectionReader& r, const std::string& file) {
  const toml::node* node = r.Node("objectives");
  if (!node)
    throw StudyError(file + ": [pareto] needs objectives = [\"rms_body_acc\", \"max_susp_defl\"] (2 or 3 metric names)");
  const toml::array* array = node->as_array();
  if (!array) r.Fail(*node, "objectives", "must be an array of 2 or 3 metric names");
  if (array->size() < 2 || array->size() > 3)
    r.Fail(*node, "objectives", "must name 2 or 3 metrics, not " + std::to_string(array->size()));
  std::vector<MetricInfo> objectives;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::string key = "objectives[" + std::to_string(i) + "]";
    const auto* name = element.as_string();
    const std::optional<MetricInfo> metric = name ? FindMetric(name->get()) : std::nullopt;
    if (!metric) r.Fail(element, key, "not a metric; metrics: " + MetricList());
    for (const MetricInfo& m : objectives)
      if (m.name == metric->name) r.Fail(element, key, "named twice");
    objectives.push_back(*metric);
  }
  return objectives;
}

std::vector<double> ReadReference(SectionReader& r, std::size_t k) {
  const toml::node* node = r.Node("reference");
  if (!node) return {};
  const toml::array* array = node->as_array();
  const std::string rule = "must be " + std::to_string(k) + " finite numbers, one per objective";
  if (!array || array->size() != k) r.Fail(*node, "reference", rule);
  std::vector<double> reference;
  for (const toml::node& element : *array) {
    const std::optional<double> v = element.value<double>();
    if (!v || !std::isfinite(*v)) r.Fail(*node, "reference", rule);
    reference.push_back(*v);
  }
  return reference;
}

void ReadPopulation(SectionReader& r, ParetoSpec& spec, const toml::table& table) {
  PopulationSettings& p = spec.population;
  if (spec.method == ParetoMethod::kEpsilon) {
    for (const char* key : kPopulationKeys)
      if (const toml::node* n = r.Node(key)) r.Fail(*n, key, "applies to method = \"nsga2\" or \"moead\" only");
    return;
  }
  p.algorithm = spec.method == ParetoMethod::kNsga2 ? PopulationAlgorithm::kNsga2 : PopulationAlgorithm::kMoead;
  p.islands = static_cast<int>(r.Integer("islands", p.islands, 1, 1024));
  p.population = static_cast<int>(r.Integer("population", std::max(8, (spec.points + 3) / 4 * 4), 3, 100000));
  if (spec.method == ParetoMethod::kNsga2 && (p.population % 4 != 0 || p.population < 8))
    r.Fail(*table.get("population"), "population", "NSGA-II needs a multiple of 4, at least 8");
  p.generations = static_cast<int>(r.Integer("generations", p.generations, 1, 1000000));
  p.epoch = static_cast<int>(r.Integer("epoch", p.epoch, 1, 1000000));
  p.migrants = static_cast<int>(r.Integer("migrants", p.migrants, 0, 100000));
  if (p.migrants >= p.population)
    r.Fail(*table.get("migrants"), "migrants", "must be < population = " + std::to_string(p.population));
}

// [objective] keys that a Pareto study takes from [pareto].
void RefuseObjectiveKeys(const Study& study) {
  for (const char* key : {"weights", "normalise", "aggregate"}) {
    const std::string path = std::string("objective.") + key;
    if (const auto view = study.document.at_path(path))
      throw StudyError(NodeSubject(*view.node(), path, study.source.string()) +
                       ": a pareto study takes its objectives, normalise and aggregate from [pareto]");
  }
}

void CheckSearch(const Study& study, ParetoSpec& spec) {
  const std::string file = study.source.string();
  SearchSettings& s = spec.tune.search;
  const auto algorithm = study.document.at_path("tune.algorithm");
  if (!algorithm) s.algorithm = "LN_COBYLA";
  if (spec.method == ParetoMethod::kEpsilon && !SupportsInequalityConstraints(s.algorithm))
    throw StudyError(NodeSubject(*algorithm.node(), "tune.algorithm", file) +
                     ": the epsilon method needs an NLopt algorithm with inequality constraints: LN_COBYLA, "
                     "GN_ISRES, GN_ORIG_DIRECT, GN_ORIG_DIRECT_L, GN_AGS, AUGLAG");
  if (s.max_time > 0)
    throw StudyError(NodeSubject(*study.document.at_path("tune.max_time").node(), "tune.max_time", file) +
                     ": must be 0 in a pareto study (a time limit makes the front depend on the machine's speed); "
                     "bound each subproblem by max_evals");
}

}  // namespace

std::string_view MethodName(ParetoMethod method) { return kMethodNames[static_cast<int>(method)]; }

ParetoSpec ReadParetoSpec(const Study& study) {
  const std::string file = study.source.string();
  const auto pareto_view = study.document.at_path("pareto");
  if (!pareto_view || !pareto_view.is_table())
    throw StudyError(file + ": kind = \"pareto\" needs a [pareto] section with objectives = [...]");
  const auto tune_view = study.document.at_path("tune");
  if (!tune_view || !tune_view.is_table())
    throw StudyError(file + ": kind = \"pareto\" needs a [tune] section with [[tune.variables]] (the search space)");
  const toml::table& table = *pareto_view.as_table();
  SectionReader r(&table, "pareto", file);
  ParetoSpec spec;
  spec.objectives = ReadObjectives(r, file);
  spec.normalise = r.Bool("normalise", true);
  spec.aggregate = r.Text("aggregate", "mean", {"mean", "max"}) == "max" ? Aggregate::kMax : Aggregate::kMean;
  const std::string method = r.Text("method", "epsilon", {"epsilon", "nsga2", "moead"});
  spec.method = method == "nsga2" ? ParetoMethod::kNsga2 : method == "moead" ? ParetoMethod::kMoead : ParetoMethod::kEpsilon;
  spec.points = static_cast<int>(r.Integer("points", spec.points, 2, 100000));
  spec.reference = ReadReference(r, spec.objectives.size());
  ReadPopulation(r, spec, table);
  r.Finish();

  RefuseObjectiveKeys(study);
  spec.tune = ReadTuneSpec(study);
  CheckSearch(study, spec);
  spec.population.seed = spec.tune.search.seed;
  spec.population.penalty_weight = spec.tune.search.penalty_weight;
  return spec;
}

ObjectiveSpec ObjectiveOf(const ParetoSpec& spec, std::size_t j) {
  ObjectiveSpec o;
  o.terms = {{spec.objectives.at(j), 1.0}};
  o.normalise = spec.normalise;
  o.aggregate = spec.aggregate;
  o.divergence_penalty = spec.tune.objective.divergence_penalty;
  if (j == 0) o.constraints = spec.tune.objective.constraints;
  return o;
}

}  // namespace afcis
