// Paper reproduction, beyond the paper: AFC and the variant with the most
// impulses with the estimated mass M' off by the [reproduction] mass_ratios.
#pragma once

#include <ostream>

#include "app/paper/paper_run.h"
#include "base/json.h"

namespace afcis {

// The variant whose shaper has the most impulses (the first of equals).
const NamedStudy& MostImpulses(const PaperRun& run);

// [{name, mass_ratio, metrics}]: the baseline's ratios, then the most-impulse variant's.
nlohmann::json RunMassEstimateError(const PaperRun& run);

// The report's "Mass-estimate error" section.
void WriteMassErrorSection(std::ostream& md, const nlohmann::json& mass);

}  // namespace afcis
