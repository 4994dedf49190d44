// A compare run's report.md, from its summary.json alone (so `afcis report`
// rebuilds it): every variant on the study's road with its metrics and the
// PSD reduction at the first mode against the baseline, the verdict of each
// constraint per variant, the warnings.
#pragma once

#include <string>

#include "base/json.h"

namespace afcis {

std::string CompareReportMarkdown(const nlohmann::json& summary);

}  // namespace afcis
