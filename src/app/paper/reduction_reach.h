// Paper reproduction: how large can the 4-impulse reduction get? The paper
// reports first-mode PSD reductions against AFC of 2 dB (AFCIS-2) and 26 dB
// (AFCIS-4) without giving kp, kd, M', the shaper design or the bump. With the
// AFC baseline at the same kp, kd and M' as the shaped variants (as the paper
// compares them), NLopt (LN_COBYLA, multi-start) searches
//   x = (kp, kd, M', shaper design frequency f, design damping zeta, bump height h)
// over the box of [reproduction] reach_* (bilateral tyre, as the paper assumes);
// every evaluation runs AFC, AFCIS-2 (zv) and AFCIS-4 (zvdd) at x in one batch:
//   R_n(x) = L_AFC(x) - L_AFCIS-n(x),  L the first-mode PSD level (mode_psd_db),
// subject to max_susp_defl <= deflection_limit in all three runs (a run past it
// would hit the bump stops the model does not have) and no divergence.
//   1. the largest R_4:             maximise R_4(x);
//   2. the point closest to the paper's pair: minimise d^2 = (R_2 - 2)^2 + (R_4 - 26)^2.
// Each answer is the best feasible evaluation of both searches together.
// Verdict: "reproduced" if the hand-tuned comparison gives both reported figures
// within 3 dB (the conclusions' tolerance); "reachable only under stated
// conditions" if the closest point does (its x are the conditions); otherwise
// "not reachable in this box", with the largest R_4 and the closest pair.
#pragma once

#include <ostream>

#include "app/paper/paper_run.h"
#include "base/json.h"

namespace afcis {

// {"variables": [{name, lower, upper}], "largest_afcis4": {point}, "closest_to_paper":
//  {point, distance_db}, "verdict": "...", "evaluations": n, "wall_time_s": s, ...}
// with point = {parameters: {name: value}, reduction_db: {AFCIS-2, AFCIS-4},
// afc_mode_psd_db, max_susp_defl_m, feasible}.
nlohmann::json RunReductionReach(const PaperRun& run);

// The report's "Is 26 dB reachable in this model?" section (with the verdict).
void WriteReductionReachSection(std::ostream& md, const PaperRun& run, const nlohmann::json& reach);

}  // namespace afcis
