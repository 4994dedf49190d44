// The reproduction of Md Zain, Mailah & Priyandoko (2008) (docs/model.md section 8),
// driven by the [reproduction] section of a compare study. After the compare
// run has simulated passive, AFC and AFCIS-2/3/4 at the hand-tuned values, it
//  1. tunes the shaper frequency and damping of every shaped variant, and
//     separately the whole controller (kp, kd, M' and the shaper) of every
//     variant, with NLopt: minimise the first-mode PSD level (the paper's
//     Figure 9 figure) subject to max_susp_defl <= deflection_limit;
//  2. computes shaper sensitivity curves V(f/f_design) beside a closed-loop
//     sweep of the shaper-frequency error on the nonlinear plant;
//  3. repeats the comparison on an ISO 8608 road and over mass-estimate errors;
//  4. its report.md (PaperReportMarkdown): every number from this run, the
//     paper's reported values beside them, which of the paper's conclusions
//     hold, the command and commit.
// [reproduction] keys: paper (text), reported_reduction_db = { variant = dB },
// reported_settling_s (s), tune_max_evals, tune_starts, iso_class, iso_speed (m/s),
// mass_ratios (M'/ms list), frequency_errors (list of relative errors).
#pragma once

#include <string>

#include "app/run_context.h"
#include "base/json.h"
#include "study/study_file.h"

namespace afcis {

// `compare` is the compare run's summary; returns the reproduction's summary
// (written into compare["reproduction"] by the caller).
nlohmann::json RunReproduction(const Study& study, const RunContext& ctx,
                               const nlohmann::json& compare);

// report.md from the run's resolved study and its whole summary.json (the
// compare summary with "reproduction"), so `afcis report` rebuilds it.
std::string PaperReportMarkdown(const Study& study, const nlohmann::json& summary);

}  // namespace afcis
