// Thrown when a run is stopped (Ctrl-C, SIGTERM) before it has a result to keep,
// e.g. a search interrupted before its first evaluation. `afcis run` marks the
// run "interrupted" and exits 130 (SIGINT) or 143 (SIGTERM); it is not a failure.
#pragma once

#include <atomic>
#include <stdexcept>

namespace afcis {

class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Set by the command line's SIGINT/SIGTERM handler: the process was asked to
// stop. Work that only makes a result look better (drawing plots, which
// `afcis report` redraws later) skips itself once it is set.
std::atomic<bool>& StopRequested();

}  // namespace afcis
