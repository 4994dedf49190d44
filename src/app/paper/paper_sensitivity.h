// Paper reproduction, shaper sensitivity: the residual vibration V(f/f_design)
// of each sequence at the study's design mode (docs/model.md section 3), beside the
// closed loop on the nonlinear plant over shaper design-frequency errors.
// Writes sensitivity.csv, closed_loop.csv and sensitivity.gp/.png into the run folder.
#pragma once

#include <ostream>

#include "app/paper/paper_run.h"
#include "base/json.h"

namespace afcis {

// {"closed_loop_rms_body_acc": {type: [RMS body acc per frequency error]},
//  "frequency_errors": [...]}
nlohmann::json RunShaperSensitivity(const PaperRun& run);

// The report's "Shaper sensitivity" section.
void WriteSensitivitySection(std::ostream& md, const PaperRun& run, const nlohmann::json& result);

}  // namespace afcis
