// Paper reproduction, tuned tables: how far each variant gets when NLopt tunes
// it for the paper's figure of merit, the first-mode PSD level (LN_COBYLA,
// max_susp_defl <= deflection_limit). First the shaper alone (design frequency
// and damping, the controller as assumed), then the whole controller (kp, kd,
// M' and the shaper where there is one).
#pragma once

#include <ostream>

#include "app/paper/paper_run.h"
#include "base/json.h"

namespace afcis {

// {"shaper_tuned": [{name, frequency_hz, damping, feasible, evaluations, metrics}],
//  "controller_tuned": [{name, parameters, feasible, evaluations, metrics}]}
nlohmann::json TuneVariantsForModeLevel(const PaperRun& run);

// The report's "At each shaper's best" section.
void WriteTunedTables(std::ostream& md, const PaperRun& run, const nlohmann::json& tuned);

}  // namespace afcis
