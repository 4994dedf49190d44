#include "engine/compare_spec.h"

#include "study/section_reader.h"
#include "study/study_error.h"

namespace afcis {

CompareSpec ReadCompareSpec(const Study& study) {
  const std::string file = study.source.string();
  CompareSpec spec;
  spec.variants = ReadNamedStudies(study, "variants");
  if (spec.variants.empty())
    throw StudyError(file + ": kind = \"compare\" needs [[variants]] tables (name + overrides)");

  const auto view = study.document.at_path("compare");
  SectionReader section(view ? view.as_table() : nullptr, "compare", file);
  spec.baseline = section.Text("baseline", spec.variants.front().name);
  bool known = spec.baseline == "passive";
  for (const NamedStudy& v : spec.variants) known = known || v.name == spec.baseline;
  if (!known)
    section.Fail(*view.as_table()->get("baseline"), "baseline",
                 "must be \"passive\" or the name of one of the [[variants]]");
  section.Finish();
  return spec;
}

}  // namespace afcis
