// The public API's calls on the workbench: the study reader, the kernel and
// the section-7 metrics as python/src/simulate_binding.cc runs them, and
// RunStudy as `afcis run` runs it. A StudyError (bad input) leaves as
// std::invalid_argument, its message unchanged.
#include "api/bridge.h"

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "app/run_command.h"
#include "app/simulate_command.h"
#include "app/study_checks.h"
#include "base/parallel_for.h"
#include "objectives/metrics.h"
#include "sim/simulator.h"
#include "study/study_error.h"
#include "study/study_file.h"
#include "study/study_kind_name.h"

namespace afcis::inline api::bridge {

struct StudyData {
  ::afcis::Study study;
};

namespace {

template <typename F>
auto WithInputErrors(F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const StudyError& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace

std::shared_ptr<const StudyData> LoadData(const std::filesystem::path& file,
                                          const std::vector<std::string>& overrides) {
  return WithInputErrors(
      [&] { return std::make_shared<const StudyData>(StudyData{::afcis::LoadStudy(file, overrides)}); });
}

std::string NameOf(const StudyData& study) { return study.study.meta.name; }
std::string KindOf(const StudyData& study) { return StudyKindName(study.study.meta.kind); }
std::filesystem::path SourceOf(const StudyData& study) { return study.study.source; }

Result SimulateData(const StudyData& data) {
  return WithInputErrors([&] {
    const ::afcis::Study& study = data.study;
    Result r;
    r.study = study.meta.name;
    const auto start = std::chrono::steady_clock::now();
    const TraceResult run = SimulateTrace(study.config);
    const Metrics metrics = TraceMetricsOf(study, run.trace);
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const MetricInfo& info : kMetricTable) r.metrics[std::string(info.name)] = metrics.*info.member;
    r.diverged = run.outcome.diverged;
    if (r.diverged) {
      r.reason = FaultName(run.outcome.fault);
      r.divergence_time_s = run.outcome.divergence_time;
    }
    for (const auto& spec : kTraceSchema<double>) {
      std::vector<double>& column = r.trace[std::string(spec.name)];
      column.reserve(run.trace.size());
      for (const TraceRow<double>& row : run.trace) column.push_back(row.*spec.member);
    }
    return r;
  });
}

RunOutput RunData(const StudyData& data, const std::filesystem::path& out_dir, const RunSettings& settings) {
  return WithInputErrors([&] {
    const ::afcis::Study& study = data.study;
    if (settings.jobs < 0 || settings.jobs > 4096)
      throw StudyError("Run: jobs = " + std::to_string(settings.jobs) + ": must be in [0, 4096] (0: all cores)");
    RunOptions options;
    options.out = out_dir;
    options.results_root = settings.results;
    options.jobs = settings.jobs > 0 ? settings.jobs : DefaultJobs();
    options.memory_limit = DefaultMemoryLimit();  // as the CLI without --max-memory
    options.resume = settings.resume;
    options.seed = settings.seed;
    options.quiet = settings.quiet;
    options.command_line = "afcis::Run(" + study.source.string() + ")";
    const RunSummary summary = RunStudy(study, options, settings.stop);
    RunOutput out{summary.run_id, summary.run_dir, summary.status, ""};
    std::ifstream in(summary.run_dir / "summary.json");
    std::ostringstream text;
    text << in.rdbuf();
    out.summary_json = text.str();
    return out;
  });
}

std::string UnitOf(const std::string& metric) {
  const std::optional<MetricInfo> info = FindMetric(metric);
  if (!info) throw std::invalid_argument("\"" + metric + "\" is no metric (docs/model.md section 7)");
  return std::string(info->unit);
}

}  // namespace afcis::api::bridge
