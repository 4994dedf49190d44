// The one study `afcis simulate` runs. A simulate study runs as it is; a
// compare or frequency study only through `--variant NAME` (one of its
// [[variants]], or "passive"), a tune or pareto study only through
// `--scenario NAME` (one of its [[objective.scenarios]], or "nominal" when it
// has none), which runs the base study's controller and shaper on that scenario's
// plant and road. Anything else is bad input: "a tune study: use afcis run".
#pragma once

#include <string>

#include "study/study_file.h"

namespace afcis {

Study SimulatedStudy(const Study& study, const std::string& variant, const std::string& scenario);

}  // namespace afcis
