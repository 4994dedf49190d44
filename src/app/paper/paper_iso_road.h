// Paper reproduction, beyond the paper: the passive car and every variant on
// an ISO 8608 random road ([reproduction] iso_class, iso_speed) instead of the bump.
#pragma once

#include <ostream>

#include "app/paper/paper_run.h"
#include "base/json.h"

namespace afcis {

// [{name, metrics}], the passive car first.
nlohmann::json RunIsoRoadComparison(const PaperRun& run);

// The report's "ISO 8608 class X road" section.
void WriteIsoRoadSection(std::ostream& md, const PaperRun& run, const nlohmann::json& iso);

}  // namespace afcis
