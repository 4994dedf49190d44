#include "app/run_command.h"

#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cstdio>

#include "base/fnv_hash.h"
#include "base/interrupted.h"
#include "base/number_text.h"
#include "results/atomic_file.h"
#include "study/resolved_study.h"
#include "results/catalog.h"
#include "results/plot_manifest.h"
#include "results/run_folder.h"
#include "app/compare_command.h"
#include "app/fit_command.h"
#include "app/frequency_command.h"
#include "app/pareto_command.h"
#include "app/report_markdown.h"
#include "app/run_context.h"
#include "app/simulate_command.h"
#include "app/study_checks.h"
#include "study/study_error.h"
#include "study/study_kind_name.h"
#include "results/summary_json.h"
#include "app/sweep_command.h"
#include "app/tune_command.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

// Makes `dir` (its parents as needed) unless it exists: false when it does.
bool MakeNewFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir.parent_path(), ec);
  return ::mkdir(dir.c_str(), 0755) == 0 || errno != EEXIST;  // another error: PrepareOutputDirectory says it
}

// The seed the run uses: --seed, else the study's [tune] or [sweep] seed.
std::uint64_t EffectiveSeed(const Study& study, const RunOptions& options) {
  if (options.seed) return *options.seed;
  for (const char* path : {"tune.seed", "sweep.seed"})
    if (auto seed = study.document.at_path(path).value<std::int64_t>()) return *seed;
  return 1;
}

// One simulation; a diverged one makes the run "diverged" (exit 1), its metrics
// those of the rows before it stopped.
nlohmann::json SimulateKind(const Study& study, const RunContext& ctx, Catalog& catalog, long run) {
  const SimulateResult r = RunSimulate(study, ctx.run_dir);
  catalog.AddEvaluations(run, {{0, 0, "{}", r.metrics.rms_body_acc, !r.outcome.diverged,
                                r.outcome.diverged, MetricsJson(r.metrics).dump()}});
  // The simulate summary (metrics, comfort, controller, warnings); RunStudy adds the common keys.
  nlohmann::json summary = r.summary;
  summary["diverged"] = r.outcome.diverged;
  return summary;
}

}  // namespace

namespace {

// A catalogue that cannot be opened for writing is bad input (exit 2), found
// before anything is written.
Catalog OpenCatalog(const fs::path& file) {
  try {
    return Catalog(file);
  } catch (const std::runtime_error& e) {
    throw StudyError("--results " + file.parent_path().string() + ": " + e.what());
  }
}

// From run.lock on: releases it however the run ends, and marks a run that
// ends by an exception "failed" once it has a catalogue row. On a full disk that
// mark may fail too: the first error is the one to tell, and the row stays
// "running", which --resume continues as it does "failed".
class RunEndGuard {
 public:
  RunEndGuard(Catalog& catalog, const long& run, fs::path dir) : catalog_(catalog), run_(run), dir_(std::move(dir)) {}
  RunEndGuard(const RunEndGuard&) = delete;
  RunEndGuard& operator=(const RunEndGuard&) = delete;
  ~RunEndGuard() {
    if (!finished_ && run_ != 0) {
      try {
        catalog_.FinishRun(run_, "failed");
      } catch (const std::exception&) {
      }
    }
    ReleaseRunLock(dir_);
  }
  void Finished() { finished_ = true; }

 private:
  Catalog& catalog_;
  const long& run_;  // 0 until the row exists
  fs::path dir_;
  bool finished_ = false;
};

}  // namespace

std::string RunDirInCatalog(const fs::path& results_root, const fs::path& dir) {
  const fs::path root = fs::absolute(results_root).lexically_normal();
  const fs::path relative = fs::absolute(dir).lexically_normal().lexically_relative(root);
  return relative.empty() ? fs::absolute(dir).string() : relative.string();
}

fs::path RunDirOf(const fs::path& results_root, const std::string& stored) {
  return (results_root / stored).lexically_normal();  // an absolute `stored` stays as it is
}

std::string StudyHash(const Study& study) {
  nlohmann::json configuration = ConfigurationJson(study);
  // How a sweep is cut into work units changes no point: a resume may use another.
  if (configuration.contains("sweep")) configuration["sweep"].erase("chunk");
  return Fnv1a64Hex(configuration.dump());
}


RunSummary RunStudy(const Study& study, const RunOptions& options,
                    const std::atomic<bool>* interrupted) {
  CheckStudyBeforeRun(study, options.jobs, options.memory_limit);
  const std::string hash = StudyHash(study);
  const std::uint64_t seed = EffectiveSeed(study, options);
  const fs::path catalog_file = options.results_root / "catalog.sqlite";
  Catalog catalog = OpenCatalog(catalog_file);
  RunSummary summary;
  long run = 0;
  std::string started = UtcNow();
  fs::path dir;
  if (options.resume) {
    if (study.meta.kind != StudyKind::kSweep && study.meta.kind != StudyKind::kPareto &&
        study.meta.kind != StudyKind::kTune)
      throw StudyError("--resume: only sweep, tune and pareto studies resume; " + study.source.string() +
                       " is kind = \"" + StudyKindName(study.meta.kind) + "\"");
    // --out names the run to continue; without it, the latest unfinished one.
    const std::optional<fs::path> out = options.out.empty() ? std::nullopt : std::optional(fs::absolute(options.out));
    const std::optional<RunRow> previous = catalog.FindResumable(study.meta.name, hash, out);
    if (!previous)
      throw StudyError("--resume: " + catalog_file.string() + " has no unfinished run of study \"" +
                       study.meta.name + "\" with this configuration (hash " + hash + ")" +
                       (out ? " in --out " + out->string() : std::string()));
    // Another seed is another design: resuming with it would mix two runs.
    if (previous->seed != seed)
      throw StudyError("--resume: run " + previous->run_id + " of study \"" + study.meta.name + "\" used seed " +
                       std::to_string(previous->seed) + ", this command asks for seed " + std::to_string(seed) +
                       (options.seed ? " (--seed)" : " (the study's)") + ": resume with --seed " +
                       std::to_string(previous->seed) + ", or start a new run without --resume");
    run = previous->id;
    summary.run_id = previous->run_id;
    dir = RunDirOf(options.results_root, previous->run_dir);
    started = previous->started;
    // The catalogue is data someone may have edited: the folder a row names
    // must hold the run's study.toml, or nothing is written there.
    std::error_code ec;
    if (!fs::is_regular_file(fs::symlink_status(dir / "study.toml", ec)))
      throw StudyError("--resume: run " + previous->run_id + " of " + catalog_file.string() + " names the folder " +
                       dir.string() + ", which holds no study.toml of a run (the folder was removed, or the "
                       "catalogue row edited): not resumed");
    RefuseLinks(dir);
  } else {
    // Unique in the catalogue and, without --out, as a directory name: the
    // folder is made here (mkdir: of two runs in the same second, one gets
    // it, the other the next name), the catalogue row picks another id if a
    // concurrent run took this one meanwhile (Catalog::BeginRun).
    const std::string base_id = UtcNow("%Y%m%dT%H%M%SZ") + "-" + hash.substr(0, 8);
    summary.run_id = base_id;
    auto taken = [&] {
      return catalog.HasRunId(summary.run_id) ||
             (options.out.empty() && !MakeNewFolder(options.results_root / study.meta.name / summary.run_id));
    };
    for (int n = 2; taken() && n < 100000; ++n) summary.run_id = base_id + "-" + std::to_string(n);
    dir = options.out.empty() ? options.results_root / study.meta.name / summary.run_id : options.out;
  }
  summary.run_dir = dir;
  ClaimRunFolder(dir, study.meta.name, options.resume);
  PrepareOutputDirectory(dir);
  TakeRunLock(dir);
  RunEndGuard guard(catalog, run, dir);
  if (!options.resume) EmptyRunFolder(dir);
  WriteFileAtomically(dir / "study.toml", ResolvedStudyToml(study));
  if (options.resume)
    catalog.ReopenRun(run);
  else
    run = catalog.BeginRun({0, summary.run_id, study.meta.name, StudyKindName(study.meta.kind), hash, seed,
                            started, "", "", RunDirInCatalog(options.results_root, dir), 0},
                           &summary.run_id);

  RunContext ctx;
  ctx.run_dir = dir;
  ctx.jobs = options.jobs;
  ctx.seed = options.seed;
  ctx.quiet = options.quiet;
  ctx.interrupted = interrupted;
  ctx.command_line = options.command_line;
  ctx.farm = options.farm;

  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json result;
  try {
    switch (study.meta.kind) {
      case StudyKind::kSimulate: result = SimulateKind(study, ctx, catalog, run); break;
      case StudyKind::kCompare: result = RunCompare(study, ctx, catalog, run); break;
      case StudyKind::kTune: result = RunTune(study, ctx, catalog, run); break;
      case StudyKind::kFit: result = RunFit(study, ctx); break;
      case StudyKind::kSweep: result = RunSweep(study, ctx, catalog, run); break;
      case StudyKind::kFrequency: result = RunFrequency(study, ctx, catalog, run); break;
      case StudyKind::kPareto: result = RunPareto(study, ctx, catalog, run); break;
    }
  } catch (const Interrupted& e) {
    // Stopped before there was anything to keep: the run folder says so.
    result = {{"kind", StudyKindName(study.meta.kind)}, {"interrupted", e.what()}};
  }
  summary.status = ctx.Interrupted()             ? "interrupted"
                   : result.value("diverged", false) ? "diverged"
                                                     : "finished";
  result["study"] = study.meta.name;
  result["run_id"] = summary.run_id;
  result["status"] = summary.status;
  result["seed"] = seed;
  result["study_hash"] = hash;
  result["started"] = started;
  result["ended"] = UtcNow();
  result["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result["version"] = VersionJson();
  result["source"] = study.source.string();
  result["configuration"] = ConfigurationJson(study);
  result["derived"] = study.derived;  // key -> how (afcis diff marks them)
  result["plots"] = PlotManifest(dir);
  const std::string summary_text = result.dump(2) + "\n";
  WriteFileAtomically(dir / "summary.json", summary_text);
  // From the summary as written, exactly as `afcis report` rebuilds it.
  if (const std::optional<std::string> md = ReportMarkdownOf(nlohmann::json::parse(summary_text), dir))
    WriteFileAtomically(dir / "report.md", *md);
  catalog.FinishRun(run, summary.status);
  guard.Finished();
  return summary;
}

}  // namespace afcis
