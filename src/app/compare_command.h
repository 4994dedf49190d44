// `kind = "compare"`: the [[variants]] of a study side by side on the same road,
// with the passive car, and each variant's reduction of the PSD level at the
// first mode against a named baseline variant:
//   reduction_db(v) = mode_psd_db(baseline) - mode_psd_db(v)   (docs/model.md section 7)
// [compare] baseline = "<variant name>" (default: the first variant).
// Writes RUN_DIR/variants/<i>-<name>/traces.csv, psd.csv, signals.png/.gp,
// psd.png/.gp, summary.json and report.md.
#pragma once

#include "results/catalog.h"
#include "base/json.h"
#include "app/run_context.h"
#include "study/study_file.h"

namespace afcis {

nlohmann::json RunCompare(const Study& study, const RunContext& ctx, Catalog& catalog, long run);

}  // namespace afcis
