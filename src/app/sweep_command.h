// `kind = "sweep"`: every point of the design (sweep_spec.h) simulated with
// streaming metrics, committed to the catalogue in transactions of `chunk`
// points as they finish, so that `afcis run STUDY --resume` after a crash, a
// kill or Ctrl-C computes only the missing points. Point i depends on i alone:
// points.csv is the same for any --jobs, chunking, order or number of MPI ranks.
// The design is generated chunk by chunk (DesignGenerator), never held whole.
// Writes RUN_DIR/points.csv, sweep.png/.gp, summary.json and report.md.
#pragma once

#include "results/catalog.h"
#include "base/json.h"
#include "app/run_context.h"
#include "study/study_file.h"
#include "engine/sweep_spec.h"

namespace afcis {

// The points of one work unit: their indices and coordinates, u[k] for index[k].
struct SweepChunk {
  std::vector<long> index;
  std::vector<std::vector<double>> u;
};

// Simulates the points of one chunk: their catalogue rows (idx = point index).
// With an objective, points that only vary controller gains, M', force gain,
// controller type or shaper keys share one passive baseline per chunk. On a
// fixed road (no objective, or a shared baseline) neighbouring points run in the
// batched kernel (SimulateMetricsBatched): the same numbers, several at once.
std::vector<EvaluationRow> EvaluateSweepChunk(const Study& study, const SweepSpec& spec, const SweepChunk& points);
// The same for points listed by the caller (afcis.simulate_many): `chunk` indexes `points`.
std::vector<EvaluationRow> EvaluateSweepChunk(const Study& study, const SweepSpec& spec,
                                              const std::vector<std::vector<double>>& points,
                                              const std::vector<long>& chunk);

nlohmann::json RunSweep(const Study& study, const RunContext& ctx, Catalog& catalog, long run);

// MPI ranks 1..N-1: compute the chunks rank 0 hands out (mpi_farm.h). `seed`
// is --seed, which replaces sweep.seed as it does on rank 0.
void RunSweepWorker(const Study& study, std::optional<std::uint64_t> seed);

}  // namespace afcis
