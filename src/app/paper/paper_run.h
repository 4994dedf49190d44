// What every section of the paper reproduction (paper_reproduction.h) reads:
// the study, its [reproduction] settings, the run context, the variants and
// the compare run's summary; and the helpers the sections share.
#pragma once

#include <string>
#include <vector>

#include "app/run_context.h"
#include "base/json.h"
#include "objectives/metrics.h"
#include "engine/reproduction_spec.h"
#include "study/study_file.h"
#include "study/study_variants.h"

namespace afcis {

struct PaperRun {
  const Study& study;
  const ReproductionSpec& spec;
  const RunContext& ctx;
  std::vector<NamedStudy> variants;
  std::string baseline;                    // the compare run's baseline variant (AFC)
  const nlohmann::json& compare_variants;  // the compare summary's "variants"
};

// The metrics of one simulation of `study`, from its stored trace.
Metrics SimulateTraceMetrics(const Study& study);

// The study with its [road] replaced (the old road keys do not apply to a new type).
Study WithRoad(const Study& base, const std::vector<std::string>& road);

// "12.3 dB".
std::string Dbs(double value);

// The compare summary's variant called `name`; throws std::runtime_error if none is.
const nlohmann::json& VariantNamed(const nlohmann::json& variants, const std::string& name);

}  // namespace afcis
