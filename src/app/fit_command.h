// `kind = "fit"`: hydraulic parameters fitted to reference traces with Ceres.
#pragma once

#include <nlohmann/json.hpp>

#include "app/run_context.h"
#include "app/study_file.h"

namespace afcis {

nlohmann::json RunFit(const Study& study, const RunContext& ctx);

}  // namespace afcis
