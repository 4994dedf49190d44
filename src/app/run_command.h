// `afcis run STUDY`: one run of any study kind into results/<study>/<run-id>/
// (or --out), with the resolved study.toml, summary.json and report.md, and a
// row in the results catalogue for the run and for each evaluation.
// run-id = <UTC start, 20261214T214500Z>-<first 8 hex digits of the study hash>.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "app/run_context.h"
#include "study/study_file.h"

namespace afcis {

struct RunOptions {
  std::filesystem::path out;                        // empty: results_root/<study>/<run-id>
  std::filesystem::path results_root = "results";  // holds catalog.sqlite
  int jobs = 1;
  std::uint64_t memory_limit = std::uint64_t{1} << 62;  // bytes (app/study_checks.h)
  bool resume = false;
  std::optional<std::uint64_t> seed;
  bool quiet = false;
  std::string command_line;  // as typed, for reports
  Farm farm;  // sweeps and tuning starts across MPI ranks; unset: threads
};

struct RunSummary {
  std::string run_id;
  std::filesystem::path run_dir;
  std::string status;  // finished, diverged (a simulate study), interrupted
};

// Run folders are recorded relative to the catalogue's folder, so that a copied
// or moved results tree still finds its runs.
std::string RunDirInCatalog(const std::filesystem::path& results_root, const std::filesystem::path& dir);
std::filesystem::path RunDirOf(const std::filesystem::path& results_root, const std::string& stored);

// FNV-1a 64 of the resolved configuration (canonical JSON) without sweep.chunk
// (work units change no point), as 16 hex digits.
std::string StudyHash(const Study& study);

// Throws StudyError for bad input found while running, std::exception on failure
// (the catalogue row is then marked "failed").
RunSummary RunStudy(const Study& study, const RunOptions& options,
                    const std::atomic<bool>* interrupted);

}  // namespace afcis
