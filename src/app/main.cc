// afcis: the command line of the AFCIS workbench (DESIGN.md "The command line").
// Exit status: 0 success, 2 bad input (file, line, key, allowed range), 1 failed run.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/simulate_command.h"
#include "app/study_error.h"
#include "app/study_file.h"

namespace {

namespace fs = std::filesystem;
using afcis::Study;

constexpr int kBadInput = 2;
constexpr int kRunFailed = 1;

struct Options {
  fs::path study;
  fs::path out;
  std::vector<std::string> overrides;
  bool quiet = false;
};

void AddStudyOptions(CLI::App* cmd, Options& o) {
  cmd->add_option("study", o.study, "Study file (TOML)")->required();
  cmd->add_option("--set", o.overrides, "Override a study key: --set controller.kp=25000")
      ->take_all();
}

fs::path DefaultOutDir(const Study& study, const char* what) {
  return fs::path("results") / study.meta.name / what;
}

int Simulate(const Options& o) {
  const Study study = afcis::LoadStudy(o.study, o.overrides);
  const fs::path out = o.out.empty() ? DefaultOutDir(study, "simulate") : o.out;
  const afcis::SimulateResult r = afcis::RunSimulate(study, out);
  if (!o.quiet) {
    std::printf("%s: %ld samples in %.3f s%s\n", study.meta.name.c_str(), r.outcome.rows,
                r.wall_time_s, r.outcome.diverged ? " (DIVERGED)" : "");
    if (r.outcome.diverged)
      std::printf("  diverged at t = %.4f s: %s\n", r.outcome.divergence_time, r.outcome.reason);
    std::printf("  rms_body_acc %.6g m/s^2, max_susp_defl %.6g m, mode_psd_db %.4g dB\n",
                r.metrics.rms_body_acc, r.metrics.max_susp_defl, r.metrics.mode_psd_db);
    std::printf("  wrote %s/{traces.csv, summary.json, signals.png, signals.gp}\n",
                out.string().c_str());
  }
  return r.outcome.diverged ? kRunFailed : 0;
}

int Validate(const Options& o) {
  const Study study = afcis::LoadStudy(o.study, o.overrides);
  std::cout << afcis::ResolvedStudyToml(study);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "afcis - active force control with input shaping on a hydraulic quarter car.\n"
      "Study files are TOML (see README.md); every number is SI unless its key says otherwise."};
  app.require_subcommand(1);
  Options o;
  app.add_flag("-q,--quiet", o.quiet, "Print nothing but errors");

  CLI::App* simulate = app.add_subcommand("simulate", "Run one simulation of a study");
  AddStudyOptions(simulate, o);
  simulate->add_option("--out", o.out, "Output directory (default results/<study>/simulate)");

  CLI::App* validate =
      app.add_subcommand("validate", "Parse and check a study; print the resolved configuration");
  AddStudyOptions(validate, o);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kBadInput;
  }

  try {
    if (*simulate) return Simulate(o);
    if (*validate) return Validate(o);
  } catch (const afcis::StudyError& e) {
    std::fprintf(stderr, "afcis: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "afcis: run failed: %s\n", e.what());
    return kRunFailed;
  }
  return 0;
}
