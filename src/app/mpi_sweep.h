// Sweeps across MPI ranks (OpenMPI): rank 0 owns the study's catalogue and
// hands out chunks of point indices on request; ranks 1..N-1 compute them and
// send their rows back. Points depend only on their index, so the result is
// the one a single process gives. Other study kinds run on rank 0 alone.
// Built when CMake finds MPI (option AFCIS_WITH_MPI); MPI is initialised only
// when the process was started by mpirun (OMPI_COMM_WORLD_SIZE or PMI_SIZE set).
#pragma once

#include "app/run_context.h"
#include "app/study_file.h"

namespace afcis {

class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank at once (an error on one rank must not leave the others waiting).
  [[noreturn]] void Abort(int code) const;

 private:
  bool active_ = false;
  int rank_ = 0;
  int size_ = 1;
};

// Rank 0: a ChunkRunner that distributes the chunks over ranks 1..N-1.
ChunkRunner MpiChunkRunner();

// Ranks 1..N-1: compute the chunks rank 0 sends until it says stop.
void RunSweepWorker(const Study& study);

}  // namespace afcis
