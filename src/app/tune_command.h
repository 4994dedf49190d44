// `kind = "tune"`: NLopt search over study keys (tune_spec.h) minimising the
// composite objective subject to the constraints. Writes RUN_DIR/history.csv
// (one row per evaluation), history.png/.gp, tuned.toml (the study with the
// best values, kind = "simulate": `afcis simulate tuned.toml` reproduces the
// reported metrics exactly), tuned/ and initial/ (simulate outputs of the tuned
// and the untuned study), summary.json and report.md.
#pragma once

#include "results/catalog.h"
#include "base/json.h"
#include "app/run_context.h"
#include "study/study_file.h"

namespace afcis {

nlohmann::json RunTune(const Study& study, const RunContext& ctx, Catalog& catalog, long run);

// MPI ranks 1..N-1: run the tuning starts rank 0 hands out (mpi_farm.h), one
// at a time on one thread. `seed` is --seed, as on rank 0.
void RunTuneWorker(const Study& study, std::optional<std::uint64_t> seed);

}  // namespace afcis
