// afcis: the command line of the AFCIS workbench (DESIGN.md "The command line").
// Exit status: 0 success, 2 bad input (file, line, key, allowed range), 1 failed run.
#include <CLI/CLI.hpp>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "results/gnuplot.h"
#include "results/run_folder.h"
#include "parallel/mpi_farm.h"
#include "app/diff_command.h"
#include "app/list_command.h"
#include "app/pareto_command.h"
#include "app/report_command.h"
#include "base/interrupted.h"
#include "app/run_command.h"
#include "app/simulate_command.h"
#include "engine/simulated_study.h"
#include "app/study_checks.h"
#include "app/sweep_command.h"
#include "app/tune_command.h"
#include "study/study_error.h"
#include "study/resolved_study.h"
#include "study/study_file.h"
#include "base/parallel_for.h"

namespace {

namespace fs = std::filesystem;
using afcis::Study;

constexpr int kBadInput = 2;
constexpr int kRunFailed = 1;

std::atomic<bool>& g_interrupted = afcis::StopRequested();
std::atomic<int> g_signal{0};

// SIGINT (Ctrl-C) and SIGTERM (Slurm's time limit, `timeout`): stop cleanly,
// keep what is done, mark the run interrupted.
extern "C" void OnInterrupt(int signal_number) {
  g_signal.store(signal_number);
  g_interrupted.store(true);
}

// 128 + the signal, as a shell reports a process that a signal ended: 130, 143.
int InterruptedStatus() { return 128 + g_signal.load(); }

struct Options {
  fs::path study;
  fs::path out;
  fs::path results = "results";
  int jobs = 0;
  bool resume = false;
  std::uint64_t seed = 0;
  std::string list_study;
  std::string command_line;
  std::vector<std::string> overrides;
  bool quiet = false;
  afcis::TraceNoise noise;
  std::string variant, scenario;  // afcis simulate of a compare/frequency or tune/pareto study
  std::uint64_t max_memory = 0;  // bytes; 0: afcis::DefaultMemoryLimit()
};

std::uint64_t MemoryLimit(const Options& o) {
  return o.max_memory > 0 ? o.max_memory : afcis::DefaultMemoryLimit();
}

// The seeds' range of the study files ([tune] seed, [sweep] seed): 0 .. 2^53.
CLI::Range SeedRange() { return CLI::Range(std::int64_t{0}, std::int64_t{1} << 53, "SEED in [0, 2^53]"); }

// Also refuses nan and inf, which CLI::Range lets through (every comparison with nan is false).
CLI::Validator FiniteIn(double lower, double upper) {
  return CLI::Validator(
      [lower, upper](std::string& text) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v < lower || v > upper)
          return "must be a finite number in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]";
        return {};
      },
      "FLOAT in [" + std::to_string(lower) + " - " + std::to_string(upper) + "]");
}

void AddMemoryOption(CLI::App* cmd, Options& o) {
  cmd->add_option("--max-memory", o.max_memory,
                  "Refuse a run estimated to need more memory than this (e.g. 16GiB; default: half the physical memory)")
      ->transform(CLI::Validator(
          [](std::string& text) -> std::string {
            const std::size_t first = text.find_first_not_of(" \t");
            const std::string bad = "must be a size above 0, e.g. 16GiB (a whole number and a unit)";
            if (first == std::string::npos || text[first] == '-' || text[first] == '+') return bad;
            // A decimal integer and a unit: no hex ("0x10" is not 16 B), nothing beyond 2^64 - 1 bytes
            // (CLI11 would saturate it).
            const std::size_t number_end = text.find_first_not_of("0123456789", first);
            const std::string number = text.substr(first, number_end - first);
            const std::string suffix = number_end == std::string::npos ? std::string() : text.substr(number_end);
            std::string unit = "1" + suffix;
            if (number.empty() || suffix.find_first_not_of(" kKmMgGtTpPeEiIbB") != std::string::npos ||
                !CLI::AsSizeValue(false)(unit).empty())
              return bad;
            if (std::stold(number) * std::stold(unit) >= 18446744073709551616.0L)
              return "must be below 2^64 bytes (16 EiB)";
            if (std::string error = CLI::AsSizeValue(false)(text); !error.empty()) return error;
            return text == "0" ? bad : std::string();
          },
          "SIZE > 0"));
}

void AddStudyOptions(CLI::App* cmd, Options& o) {
  cmd->add_option("study", o.study, "Study file (TOML)")->required();
  cmd->add_option("--set", o.overrides, "Override a study key: --set controller.kp=25000")
      ->take_all();
}

fs::path DefaultOutDir(const Study& study, const char* what) {
  return fs::path("results") / study.meta.name / what;
}

int Simulate(const Options& o) {
  const Study study =
      afcis::SimulatedStudy(afcis::LoadStudy(o.study, o.overrides), o.variant, o.scenario);
  const fs::path out = o.out.empty() ? DefaultOutDir(study, "simulate") : o.out;
  afcis::ClaimRunFolder(out, study.meta.name, false);
  if (fs::is_directory(out)) afcis::EmptyRunFolder(out);
  const afcis::SimulateResult r = afcis::RunSimulate(study, out, o.noise);
  if (!o.quiet) {
    std::printf("%s: %ld samples in %.3f s%s\n", study.meta.name.c_str(), r.outcome.rows,
                r.wall_time_s, r.outcome.diverged ? " (DIVERGED)" : "");
    if (r.outcome.diverged)
      std::printf("  diverged at t = %.4f s: %s\n", r.outcome.divergence_time,
                  std::string(FaultName(r.outcome.fault)).c_str());
    std::printf("  rms_body_acc %.6g m/s^2, max_susp_defl %.6g m, mode_psd_db %.4g dB\n",
                r.metrics.rms_body_acc, r.metrics.max_susp_defl, r.metrics.mode_psd_db);
    std::printf("  wrote %s/{traces.csv, summary.json, signals.png, signals.gp}\n",
                out.string().c_str());
  }
  return r.outcome.diverged ? kRunFailed : 0;
}

int Run(const Options& o, bool seed_given, const afcis::MpiSession& mpi) {
  const Study study = afcis::LoadStudy(o.study, o.overrides);
  const bool sweep = study.meta.kind == afcis::StudyKind::kSweep;
  const bool tune = study.meta.kind == afcis::StudyKind::kTune;
  const bool pareto = study.meta.kind == afcis::StudyKind::kPareto;
  const std::optional<std::uint64_t> seed = seed_given ? std::optional(o.seed) : std::nullopt;
  if (mpi.rank() > 0) {
    // Workers compute sweep chunks, tuning starts and Pareto units for rank 0;
    // other kinds run on rank 0 alone.
    if (sweep) afcis::RunSweepWorker(study, seed);
    if (tune) afcis::RunTuneWorker(study, seed);
    if (pareto) afcis::RunParetoWorker(study, seed);
    return 0;
  }
  afcis::RunOptions run;
  run.out = o.out;
  run.results_root = o.results;
  run.jobs = o.jobs > 0 ? o.jobs : afcis::DefaultJobs();
  run.memory_limit = MemoryLimit(o);
  run.resume = o.resume;
  run.seed = seed;
  run.quiet = o.quiet;
  run.command_line = o.command_line;
  if ((sweep || tune || pareto) && mpi.size() > 1) run.farm = afcis::MpiFarm();
  // Ctrl-C or SIGTERM: finish the evaluation in progress, keep what is done, mark the run.
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  const afcis::RunSummary r = afcis::RunStudy(study, run, &g_interrupted);
  if (!o.quiet) {
    std::printf("%s: run %s %s\n  report: %s\n", study.meta.name.c_str(), r.run_id.c_str(),
                r.status.c_str(), (r.run_dir / "report.md").string().c_str());
  }
  if (r.status == "interrupted") return InterruptedStatus();
  return r.status == "finished" ? 0 : kRunFailed;
}

// The checks `afcis run` makes before it writes anything, then the resolved
// study and the run's estimated size (TOML comments).
int Validate(const Options& o) {
  const Study study = afcis::LoadStudy(o.study, o.overrides);
  const int jobs = o.jobs > 0 ? o.jobs : afcis::DefaultJobs();
  const afcis::SectionReadLog reads;  // every key the checks' readers use, defaults included
  afcis::CheckStudyBeforeRun(study, jobs, MemoryLimit(o));
  std::cout << afcis::ResolvedStudyToml(study, &reads.reads())
            << afcis::EstimateText(study, afcis::EstimateRun(study, jobs), MemoryLimit(o));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const afcis::MpiSession mpi(&argc, &argv);
  // A file-size limit (ulimit -f) must give a write error with a message, not a signal.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "afcis - active force control with input shaping on a hydraulic quarter car.\n"
      "Study files are TOML (see README.md); every number is SI unless its key says otherwise."};
  app.require_subcommand(1);
  app.fallthrough();  // --quiet anywhere on the line
  Options o;
  app.add_flag("-q,--quiet", o.quiet, "Print nothing but errors");

  CLI::App* simulate = app.add_subcommand("simulate", "Run one simulation of a study");
  AddStudyOptions(simulate, o);
  simulate->add_option("--out", o.out, "Output directory (default results/<study>/simulate)");
  simulate->add_option("--noise", o.noise.fraction,
                       "Gaussian noise on the written trace, as a fraction of each column's RMS")
      ->check(FiniteIn(0.0, 1.0));
  simulate->add_option("--noise-seed", o.noise.seed, "Seed of the trace noise")->check(SeedRange());
  simulate->add_option("--variant", o.variant, "One variant of a compare or frequency study (or passive)");
  simulate->add_option("--scenario", o.scenario, "One scenario of a tune or pareto study");

  CLI::App* run = app.add_subcommand("run", "Run a study of any kind into results/<study>/<run-id>/");
  AddStudyOptions(run, o);
  run->add_option("--out", o.out, "Run directory (default results/<study>/<run-id>)");
  run->add_option("--results", o.results, "Results root holding catalog.sqlite")
      ->capture_default_str();
  run->add_option("--jobs", o.jobs, "Worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  run->add_flag("--resume", o.resume, "Finish an interrupted sweep, tune or Pareto run");
  CLI::Option* seed = run->add_option("--seed", o.seed, "Replace the study's seed")->check(SeedRange());
  AddMemoryOption(run, o);

  CLI::App* list = app.add_subcommand("list", "Runs in the results catalogue");
  list->add_option("--study", o.list_study, "Only runs of the studies this glob matches ('paper_*')");
  list->add_option("--results", o.results, "Results root holding catalog.sqlite")
      ->capture_default_str();

  CLI::App* report = app.add_subcommand("report", "Rebuild a finished run's report.md from its summary.json and redraw its plots");
  report->add_option("run_dir", o.out, "Run directory, e.g. results/<study>/<run-id>")->required();

  CLI::App* diff = app.add_subcommand("diff", "The study keys and metrics that differ between two runs");
  fs::path diff_a, diff_b;
  diff->add_option("run_a", diff_a, "First run directory")->required();
  diff->add_option("run_b", diff_b, "Second run directory")->required();

  CLI::App* validate =
      app.add_subcommand("validate", "Make every check `afcis run` makes; print the resolved study and its size");
  AddStudyOptions(validate, o);
  validate->add_option("--jobs", o.jobs, "Worker threads the estimate assumes (default: all cores)")
      ->check(CLI::Range(1, 4096));
  AddMemoryOption(validate, o);

  o.command_line = "afcis";
  for (int i = 1; i < argc; ++i) o.command_line += std::string(" ") + argv[i];
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // One line, as for every other bad input.
    std::fprintf(stderr, "afcis: error: %s\n", e.what());
    return kBadInput;
  }

  try {
    if (*simulate) return Simulate(o);
    if (*run) return Run(o, seed->count() > 0, mpi);
    if (*list) return afcis::RunList(o.results, o.list_study);
    if (*report) return afcis::RunReport(o.out, o.quiet);
    if (*validate) return Validate(o);
    if (*diff) return afcis::RunDiff(diff_a, diff_b);
  } catch (const afcis::StudyError& e) {
    std::fprintf(stderr, "afcis: error: %s\n", e.what());
    if (mpi.size() > 1) mpi.Abort(kBadInput);
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "afcis: run failed: %s\n", e.what());
    if (mpi.size() > 1) mpi.Abort(kRunFailed);
    return kRunFailed;
  }
  return 0;
}
