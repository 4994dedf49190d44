// The results catalogue results/catalog.sqlite (DESIGN.md "Results"): one row
// per run and one per evaluation, in WAL mode, written by one connection (the
// process that runs the study; worker threads hand their rows to it).
//   runs(id, run_id, study, kind, study_hash, seed, started, ended, status, run_dir)
//   evaluations(run, start, idx, parameters, objective, feasible, diverged, metrics),
//   keyed by (run, start, idx): a tuning start and its evaluation, or a sweep point
// parameters and metrics are JSON objects. Times are UTC ISO 8601.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace afcis {

struct RunRow {
  long id = 0;
  std::string run_id;
  std::string study;
  std::string kind;
  std::string study_hash;
  std::uint64_t seed = 0;
  std::string started;
  std::string ended;
  std::string status;  // running, finished, failed, interrupted
  std::string run_dir;  // relative to the catalogue's folder (absolute in older catalogues)
  long evaluations = 0;
  double best_objective = 0;  // lowest objective of a feasible evaluation; NaN: none
};

struct EvaluationRow {
  long idx = 0;
  int start = 0;
  std::string parameters;  // JSON object
  double objective = 0;  // NaN is stored as NULL and read back as NaN
  bool feasible = true;
  bool diverged = false;
  std::string metrics;  // JSON object
};

enum class CatalogAccess { kReadWrite, kReadOnly };

class Catalog {
 public:
  // Opens or creates the file (and its directory); read-only opens an existing
  // file and writes nothing (afcis list). Throws std::runtime_error.
  explicit Catalog(const std::filesystem::path& file, CatalogAccess access = CatalogAccess::kReadWrite);

  // Inserts a run with status "running"; returns its id. With `run_id`, a
  // run_id another run took is replaced by the next free run_id-N, written there.
  long BeginRun(const RunRow& run, std::string* run_id = nullptr);
  void FinishRun(long run, const std::string& status);
  // One transaction for the batch. Thread-safe.
  void AddEvaluations(long run, const std::vector<EvaluationRow>& rows);
  std::vector<RunRow> ListRuns(const std::optional<std::string>& study = std::nullopt) const;
  std::vector<EvaluationRow> Evaluations(long run) const;
  // The idx of every evaluation of start 0 stored for a run: the sweep points --resume skips.
  std::vector<long> PointIndices(long run) const;
  // The latest unfinished run of this study and hash (status running,
  // interrupted or failed), for --resume; with `run_dir`, the one in that folder.
  std::optional<RunRow> FindResumable(const std::string& study, const std::string& study_hash,
                                      const std::optional<std::filesystem::path>& run_dir = std::nullopt) const;
  void ReopenRun(long run);
  bool HasRunId(const std::string& run_id) const;
  std::string IntegrityCheck() const;  // "ok" when intact

 private:
  void Execute(const char* sql) const;

  std::unique_ptr<sqlite3, int (*)(sqlite3*)> db_;
  std::filesystem::path folder_;  // where the file is: run folders are relative to it
  mutable std::mutex mutex_;
};

// Current UTC time, by default as 2026-12-14T21:45:00Z (strftime format).
std::string UtcNow(const char* format = "%Y-%m-%dT%H:%M:%SZ");

}  // namespace afcis
