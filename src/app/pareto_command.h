// `kind = "pareto"`: the Pareto front of 2 or 3 objectives over the [tune]
// variables (pareto_spec.h), by the epsilon-constraint method or pagmo's NSGA-II
// or MOEA/D. The method's work units (subproblems, island epochs) run wave by
// wave on --jobs threads or, under mpirun, on the other ranks; each finished
// unit's evaluations are one transaction in the catalogue (start = unit), so
// `afcis run STUDY --resume` after a kill replays the finished units from the
// catalogue and computes only the rest. A unit depends on its task alone: the
// front is the same for any --jobs, number of ranks, or interruption.
// Writes history.csv, front.csv, front.png/.gp, front/NNN.toml, knee.toml,
// summary.json and report.md (results/pareto_report.h).
#pragma once

#include <cstdint>
#include <optional>

#include "app/run_context.h"
#include "base/json.h"
#include "results/catalog.h"
#include "study/study_file.h"

namespace afcis {

nlohmann::json RunPareto(const Study& study, const RunContext& ctx, Catalog& catalog, long run);

// MPI ranks 1..N-1: run the units rank 0 hands out. `seed` is --seed.
void RunParetoWorker(const Study& study, std::optional<std::uint64_t> seed);

}  // namespace afcis
