// The [compare] section of a compare study:
//   [compare] baseline = "<variant name>" | "passive"   (default: the first variant)
// The dB reductions in the report are measured against the baseline. "passive"
// names the passive car every compare run adds, unless a [[variants]] entry of
// that name replaces it.
#pragma once

#include <string>
#include <vector>

#include "study/study_file.h"
#include "study/study_variants.h"

namespace afcis {

struct CompareSpec {
  std::vector<NamedStudy> variants;  // as written, without the automatic passive car
  std::string baseline;              // a variant's name or "passive"
};

// Every error is a StudyError with its place (no [[variants]], unknown baseline).
CompareSpec ReadCompareSpec(const Study& study);

}  // namespace afcis
