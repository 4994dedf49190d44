// What `afcis run` hands to each study kind: where to write, how many threads,
// the seed, and whether the user asked to stop (Ctrl-C).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/catalog.h"

namespace afcis {

// Hands work items (lists of indices) to other processes and passes each
// reply, as text (wire_format.h), to `take` on the calling thread. Set on
// rank 0 of an MPI run (mpi_farm.h); unset: everything runs here on ctx.jobs threads.
using Farm = std::function<void(const std::vector<std::vector<long>>& items,
                                const std::function<void(const std::string& reply)>& take)>;

struct RunContext {
  std::filesystem::path run_dir;   // results/<study>/<run-id>/ or --out
  int jobs = 1;                    // worker threads, >= 1
  std::optional<std::uint64_t> seed;  // --seed: replaces the study's own seed
  bool quiet = false;              // --quiet: no progress, no log lines
  const std::atomic<bool>* interrupted = nullptr;  // set by SIGINT; poll, then stop cleanly
  std::string command_line;        // as typed, for reports
  bool resume = false;             // --resume: continue the run in run_dir
  Farm farm;                       // sweep chunks and tuning starts on other ranks

  bool Interrupted() const { return interrupted && interrupted->load(std::memory_order_relaxed); }
};

}  // namespace afcis
