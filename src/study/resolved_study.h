// The resolved study: what `afcis validate` prints and every run folder keeps
// as study.toml.
#pragma once

#include <string>
#include <vector>

#include "study/section_reader.h"
#include "study/study_file.h"

namespace afcis {

// Every key with its resolved value (defaults included; road keys of the active
// type only; shortest round-trip form for reals), a comment per key with unit,
// range and meaning (and how a derived default was derived), then the deferred
// sections as they were. road.path is written absolute, so ParseStudy of it
// gives back the same configuration wherever the file is.
//
// With `reads` (what the readers of the other kinds' sections read: SectionReadLog),
// those sections are written from it instead: every key each reader uses with its
// value, defaults included, and a comment (unit, range, "default"); the arrays of
// tables no reader records (variants, scenarios) as they were. That is what
// `afcis validate` prints.
std::string ResolvedStudyToml(const Study& study, const std::vector<SectionRead>* reads = nullptr);

}  // namespace afcis
