// A sweep run's report.md, from its summary.json alone (so `afcis report`
// rebuilds it): the design and how much of it ran, the best and the worst
// point of the ranked quantity with each variable in its unit, and where the
// sweep fails (the feasible count; per variable, the span of the infeasible
// points).
#pragma once

#include <string>

#include "base/json.h"

namespace afcis {

std::string SweepReportMarkdown(const nlohmann::json& summary);

}  // namespace afcis
