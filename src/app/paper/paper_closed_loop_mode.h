// Paper reproduction, beyond the paper: the variant with the most impulses
// (AFCIS-4) with its shaper designed at the dominant body mode of the linearised
// sampled-data closed loop (shaper.design = "closed_loop", src/analysis/closed_loop_shaper.h)
// instead of at the ideal mode of ms s^2 + kd s + kp, on the same bump.
#pragma once

#include <ostream>

#include "app/paper/paper_run.h"
#include "base/json.h"

namespace afcis {

// {name, frequency_hz, damping, metrics, mode_psd_reduction_db}: the row, its
// reduction against the compare run's baseline.
nlohmann::json RunClosedLoopModeRow(const PaperRun& run);

// The report's "AFCIS-4 at the closed-loop mode" table: the hand-tuned row and this one.
void WriteClosedLoopModeSection(std::ostream& md, const PaperRun& run, const nlohmann::json& row);

}  // namespace afcis
