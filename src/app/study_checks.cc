#include "app/study_checks.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <utility>
#include <vector>

#include "base/number_text.h"
#include "results/catalog.h"
#include "sim/trace.h"
#include "engine/compare_spec.h"
#include "engine/fit_spec.h"
#include "engine/frequency_spec.h"
#include "engine/pareto_spec.h"
#include "study/study_error.h"
#include "study/study_kind_name.h"
#include "engine/sweep_spec.h"
#include "engine/tune_spec.h"
#include "analysis/frequency_response.h"
#include "analysis/sine_response.h"

namespace afcis {
namespace {

double TraceBytes(const SimulationConfig& c) {
  return static_cast<double>(c.SampleCount() + 1) * kTraceColumns * 8.0;
}

double StepsPerSimulation(const SimulationConfig& c) {
  return static_cast<double>(c.SampleCount()) * c.simulation.substeps;
}

// A tune's scenarios x evaluations, and the traces its threads hold at once;
// each scenario with its own duration, rate and substeps.
RunEstimate TuneEstimate(const TuneSpec& spec, int jobs, double subproblems) {
  RunEstimate e;
  const double scenarios = static_cast<double>(spec.scenarios.size());
  double steps_per_evaluation = 0, bytes_per_evaluation = 0;
  for (const NamedStudy& s : spec.scenarios) {
    steps_per_evaluation += StepsPerSimulation(s.study.config);
    bytes_per_evaluation += TraceBytes(s.study.config);
    e.max_samples = std::max(e.max_samples, s.study.config.SampleCount() + 1);
  }
  const double evaluations = subproblems * static_cast<double>(spec.search.max_evals) * spec.search.starts;
  e.simulations = evaluations * scenarios + scenarios;  // + the passive baseline of each scenario
  e.steps = (evaluations + 1) * steps_per_evaluation;
  e.bytes = jobs * bytes_per_evaluation;
  return e;
}

// The variants, each with its own duration and rate, and the automatic passive car.
RunEstimate CompareEstimate(const CompareSpec& spec, const Study& study) {
  RunEstimate e;
  std::vector<const SimulationConfig*> configs{&study.config};
  for (const NamedStudy& v : spec.variants) configs.push_back(&v.study.config);
  for (const SimulationConfig* c : configs) {
    e.simulations += 1;
    e.steps += StepsPerSimulation(*c);
    e.bytes += TraceBytes(*c);
    e.max_samples = std::max(e.max_samples, c->SampleCount() + 1);
  }
  return e;
}

// The sine roads and the ISO 8608 check stream their rows into accumulators
// (sine_response.h, iso_road_rms.h): no trace is held, each sine record is as
// long as PlanSineRecord makes it, and each frequency running (one per job)
// holds a DFT basis of its record (16 bytes a sample) per variant. Returns the
// steps directly (records differ).
RunEstimate FrequencyEstimate(const FrequencySpec& spec, const SimulationConfig& config, int jobs) {
  RunEstimate e;
  const double variants = static_cast<double>(spec.variants.size());
  const double rate = config.controller.rate, substeps = config.simulation.substeps;
  double bases = 0;  // samples of the longest record, summed over the variants (each its own rate)
  if (spec.Sine()) {
    SineSettings settings;
    settings.amplitude = spec.amplitude;
    settings.settle = spec.settle;
    for (const NamedStudy& v : spec.variants) {
      const double v_rate = v.study.config.controller.rate, v_substeps = v.study.config.simulation.substeps;
      double longest = 0;
      for (double f : LogSpacedFrequencies(spec.low, spec.high, spec.count)) {
        if (!(f > 0 && f < 0.5 * v_rate)) continue;  // ReadFrequencySpec refuses these
        const SineRecord r = PlanSineRecord(f, v_rate, settings);
        e.steps += static_cast<double>(r.settle_samples + r.record_samples) * v_substeps;
        longest = std::max(longest, static_cast<double>(r.record_samples));
      }
      bases += longest;
    }
    e.simulations = variants * spec.count;
  }
  e.simulations += variants;  // the ISO 8608 check
  e.steps += variants * (spec.settle + config.simulation.duration) * rate * substeps;
  const double running = std::min<double>(std::max(1, jobs), spec.count);
  e.bytes = variants * spec.count * 1024.0 +  // the responses per frequency
            running * bases * 16.0;  // the DFT bases of the records running
  return e;
}

// The sections of kDeferredSections each kind reads. Any other is refused: the
// run would ignore it without a word (a [tune] budget in a sweep study,
// `--set tune.max_evals=30` on a fit).
std::vector<std::string_view> SectionsReadBy(StudyKind kind) {
  switch (kind) {
    case StudyKind::kSimulate: return {};
    case StudyKind::kCompare: return {"variants", "compare", "constraints", "reproduction"};
    case StudyKind::kTune: return {"objective", "constraints", "tune"};
    case StudyKind::kSweep: return {"sweep", "objective", "constraints"};
    case StudyKind::kFit: return {"fit"};
    case StudyKind::kFrequency: return {"frequency", "variants"};
    case StudyKind::kPareto: return {"pareto", "tune", "objective", "constraints"};
  }
  return {};
}

// The first value under `node` (a section, a table of an array): where the
// section was written, or the --set that made it.
std::pair<const toml::node*, std::string> FirstValue(const toml::node& node, std::string path) {
  if (const toml::table* t = node.as_table(); t && !t->empty())
    return FirstValue(t->begin()->second, path + "." + std::string(t->begin()->first.str()));
  if (const toml::array* a = node.as_array(); a && !a->empty() && (a->front().is_table() || a->front().is_array()))
    return FirstValue(a->front(), path + ".0");
  return {&node, path};
}

void CheckSectionsRead(const Study& study) {
  const std::vector<std::string_view> read = SectionsReadBy(study.meta.kind);
  for (const auto& [key, node] : study.document) {
    const std::string_view name = key.str();
    if (std::find(kDeferredSections.begin(), kDeferredSections.end(), name) == kDeferredSections.end() ||
        std::find(read.begin(), read.end(), name) != read.end())
      continue;
    std::string list;
    for (std::string_view r : read) list += (list.empty() ? "" : ", ") + ("[" + std::string(r) + "]");
    const auto [value, path] = FirstValue(node, std::string(name));
    throw StudyError(NodeSubject(*value, path, study.source.string()) + ": [" + std::string(name) +
                     "] is not read by a kind = \"" + std::string(StudyKindName(study.meta.kind)) + "\" study (" +
                     (list.empty() ? std::string("it reads none of the other kinds' sections") : "it reads " + list) +
                     "): remove it, or set study.kind to the kind it is for");
  }
}

// Bytes of one stored sweep row as the report reads it back: the EvaluationRow
// with its parameters and metrics JSON (a key and up to 24 characters of number
// each, 32 B of allocation per text), and its points.csv line twice (the stream
// and the string written from it). 200000 rows of 3 variables and 3 metrics
// measured 428 B a row (peak RSS of `afcis run`, 50000 vs 200000 points).
double SweepRowBytes(const SweepSpec& spec) {
  double parameters = 2, metrics = 2, csv = 24;
  for (const SweepVariable& v : spec.variables) {
    double text = 24;
    if (!v.choices.empty()) {
      text = 0;
      for (const std::string& c : v.choices) text = std::max(text, static_cast<double>(c.size()) + 2);
    }
    parameters += static_cast<double>(v.path.size()) + 4 + text;
    csv += text + 1;
  }
  for (const MetricInfo& m : spec.metrics) {
    metrics += static_cast<double>(m.name.size()) + 4 + 24;
    csv += 25;
  }
  if (spec.objective) csv += 25;
  return static_cast<double>(sizeof(EvaluationRow)) + 2 * 32 + parameters + metrics + 2 * csv;
}

// A sweep holds: the traces and the rows of the chunks its threads simulate;
// the design's state (DesignStateBytes: kilobytes for grid, sobol and random,
// 4 B per variable per point for lhs: the design itself is never materialised);
// a resumed run's stored point indices (8 B each, read once); and, at the end,
// every stored row read back for points.csv and the summary (the part of
// sweep_command.cc below "Everything below reads the catalogue").
RunEstimate SweepEstimate(const SweepSpec& spec, const Study& study, int jobs) {
  RunEstimate e;
  const double points = static_cast<double>(DesignPointCount(spec.design, spec.variables));
  e.simulations = points * (spec.objective ? 2 : 1);
  const double row = SweepRowBytes(spec);
  const double in_flight = std::min(points, static_cast<double>(spec.chunk)) * (sizeof(SimulationConfig) + row);
  e.bytes = jobs * (TraceBytes(study.config) + in_flight) + DesignStateBytes(spec.design, spec.variables) +
            8 * points + points * row;
  return e;
}

// Whole counts in full up to 10^12 ("50000"), beyond that as 1.23e+15.
std::string Count(double n) {
  if (n >= 1e12) return SignificantText(n, 3);
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", n);
  return text;
}

std::string Bytes(double b) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (b >= 1024 && u < 4) b /= 1024, ++u;
  return SignificantText(b, 3) + " " + units[u];
}

// "3 simulations of 1001 samples"; a frequency study's sine records differ in length.
std::string SimulationsText(const Study& study, const RunEstimate& e) {
  if (study.meta.kind == StudyKind::kFrequency) return Count(e.simulations) + " simulations of different lengths";
  const long own = study.config.SampleCount() + 1;
  if (e.max_samples > own) return Count(e.simulations) + " simulations of up to " + std::to_string(e.max_samples) + " samples";
  return Count(e.simulations) + " simulations of " + std::to_string(own) + " samples";
}

}  // namespace

RunEstimate EstimateRun(const Study& study, int jobs) {
  jobs = std::max(1, jobs);
  RunEstimate e;
  switch (study.meta.kind) {
    case StudyKind::kSimulate:
      e.simulations = 1;
      e.bytes = 2 * TraceBytes(study.config);  // the trace and its noisy copy
      break;
    case StudyKind::kCompare: e = CompareEstimate(ReadCompareSpec(study), study); break;
    case StudyKind::kTune: e = TuneEstimate(ReadTuneSpec(study), jobs, 1); break;
    case StudyKind::kPareto: {
      const ParetoSpec spec = ReadParetoSpec(study);
      const double subproblems = spec.method == ParetoMethod::kEpsilon
                                     ? static_cast<double>(spec.objectives.size()) + spec.points
                                     : 0;
      e = TuneEstimate(spec.tune, jobs, subproblems);
      if (spec.method != ParetoMethod::kEpsilon) {
        const double islands = spec.population.islands, population = spec.population.population;
        const double points = islands * population * (spec.population.generations + 1);
        e.simulations += points * spec.tune.scenarios.size();
        e.steps *= points + 1;  // without subproblems, e.steps is one evaluation's
        // Non-dominated sorting lists, per individual, those it dominates: up
        // to population^2 / 2 indices of 8 bytes per island.
        e.bytes += islands * population * population * 4.0;
      }
      break;
    }
    case StudyKind::kSweep: e = SweepEstimate(ReadSweepSpec(study), study, jobs); break;
    case StudyKind::kFrequency: e = FrequencyEstimate(ReadFrequencySpec(study), study.config, jobs); break;
    case StudyKind::kFit: {
      const FitSpec spec = ReadFitSpec(study);
      // Each iteration: one residual and one Jacobian (dual numbers: ~ one more
      // simulation per fitted parameter) per trace.
      e.simulations = static_cast<double>(spec.max_iterations + 1) *
                      static_cast<double>(spec.traces.size() + spec.holdout.size()) *
                      static_cast<double>(spec.parameters.size() + 1);
      e.bytes = static_cast<double>(spec.traces.size() + spec.holdout.size()) * 2 * TraceBytes(study.config);
      break;
    }
  }
  if (e.steps == 0 && study.meta.kind != StudyKind::kFrequency)
    e.steps = e.simulations * StepsPerSimulation(study.config);
  return e;
}

std::uint64_t DefaultMemoryLimit() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2
                               : std::uint64_t{4} << 30;
}

void CheckStudyBeforeRun(const Study& study, int jobs, std::uint64_t memory_limit) {
  const std::string file = study.source.string();
  CheckSectionsRead(study);
  // EstimateRun reads (and so checks) every section of the kind.
  const RunEstimate e = EstimateRun(study, jobs);
  if (study.meta.kind == StudyKind::kFit) LoadFitTraces(study, ReadFitSpec(study));
  if (study.meta.kind == StudyKind::kSweep && study.document.at_path("objective.scenarios"))
    throw StudyError(NodeSubject(*study.document.at_path("objective.scenarios").node(), "objective.scenarios", file) +
                     ": a sweep evaluates each point on the study's own road; scenarios apply to "
                     "tune and pareto studies (make the road a sweep variable instead)");
  if (e.bytes > static_cast<double>(memory_limit))
    throw StudyError(file + ": this run needs about " + Bytes(e.bytes) + " of memory (" +
                     SimulationsText(study, e) + "), more than the limit of " +
                     Bytes(static_cast<double>(memory_limit)) +
                     " (half the physical memory by default): make the study smaller or raise --max-memory");
}

std::string EstimateText(const Study& study, const RunEstimate& e, std::uint64_t memory_limit) {
  return "# estimate: at most " + SimulationsText(study, e) + ", " + Count(e.steps) +
         " integrator steps, about " + Bytes(e.bytes) + " of memory (limit " +
         Bytes(static_cast<double>(memory_limit)) + ")\n";
}

}  // namespace afcis
