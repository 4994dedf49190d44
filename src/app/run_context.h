// What `afcis run` hands to each study kind: where to write, how many threads,
// the seed, and whether the user asked to stop (Ctrl-C).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "app/catalog.h"

namespace afcis {

// How a sweep's chunks of point indices get computed: `compute` turns a chunk
// into its rows, `store` takes them on the calling thread. Unset: ctx.jobs
// threads in this process; an MPI run spreads the chunks over ranks.
using ChunkRunner = std::function<void(
    const std::vector<std::vector<long>>& chunks,
    const std::function<std::vector<EvaluationRow>(const std::vector<long>&)>& compute,
    const std::function<void(std::vector<EvaluationRow>)>& store)>;

struct RunContext {
  std::filesystem::path run_dir;   // results/<study>/<run-id>/ or --out
  int jobs = 1;                    // worker threads, >= 1
  std::optional<std::uint64_t> seed;  // --seed: replaces the study's own seed
  bool quiet = false;              // --quiet: no progress, no log lines
  const std::atomic<bool>* interrupted = nullptr;  // set by SIGINT; poll, then stop cleanly
  std::string command_line;        // as typed, for reports
  bool resume = false;             // --resume: continue the run in run_dir
  ChunkRunner chunk_runner;        // sweeps: where chunks are computed

  bool Interrupted() const { return interrupted && interrupted->load(std::memory_order_relaxed); }
};

}  // namespace afcis
