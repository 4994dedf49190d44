// `afcis simulate STUDY --out DIR`: one simulation, written as DIR/traces.csv
// (docs/model.md section 6), DIR/summary.json (section-7 metrics, resolved
// configuration, version, wall time) and DIR/signals.png with signals.gp.
#pragma once

#include <cstdint>
#include <filesystem>

#include "base/json.h"
#include "engine/simulate.h"
#include "study/study_file.h"
#include "objectives/metrics.h"
#include "sim/simulator.h"

namespace afcis {

struct SimulateResult {
  Metrics metrics;
  SimulationOutcome outcome;
  double wall_time_s = 0;
  nlohmann::json summary;  // DIR/summary.json as written
};

// Synthetic measurement noise on the written trace (reference data for fits);
// metrics are always of the noise-free simulation.
struct TraceNoise {
  double fraction = 0.0;  // standard deviation as a fraction of each column's RMS, >= 0
  std::uint64_t seed = 1;
};

// Throws std::runtime_error on I/O failure; a diverged run is a result, not an error.
SimulateResult RunSimulate(const Study& study, const std::filesystem::path& out_dir,
                           const TraceNoise& noise = {});

}  // namespace afcis
