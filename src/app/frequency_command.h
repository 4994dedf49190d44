// `kind = "frequency"`: the frequency response of the passive car and the
// [[variants]] (engine/frequency_spec.h): the linearised sampled-data loop's
// steady-state response and closed-loop modes ("linear", src/analysis/frequency_response.h),
// the nonlinear model on sine roads in the batched kernel ("sine",
// src/analysis/sine_response.h), or both; and each variant's RMS on an ISO 8608 road
// predicted from |H|^2 beside the simulated one (src/analysis/iso_road_rms.h). The ISO
// road is the study's [road] when it is of type iso8608, else class C at 20 m/s
// with the default band; it runs simulation.duration seconds after `settle`.
// Writes RUN_DIR/frequency.csv, modes.csv, bode.png/.gp and report.md
// (results/frequency_report.h, results/bode_plot.h).
#pragma once

#include "app/run_context.h"
#include "base/json.h"
#include "results/catalog.h"
#include "study/study_file.h"

namespace afcis {

nlohmann::json RunFrequency(const Study& study, const RunContext& ctx, Catalog& catalog, long run);

}  // namespace afcis
