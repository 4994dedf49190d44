// Named override sets inside a study: [[variants]] of a compare study and
// [[objective.scenarios]] of a tune study. Each entry is a name plus any study
// keys as quoted dotted keys, e.g. { name = "AFCIS-4", "shaper.type" = "zvdd" };
// the entry's study is the base document with those keys set, validated like
// the file itself (a bad value is reported at the entry's line).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "base/json.h"
#include "study/study_file.h"

namespace afcis {

struct NamedStudy {
  std::string name;
  nlohmann::json overrides;  // {"shaper.type": "zvdd"}
  Study study;
};

// Reads the array of tables at `array_path` ("variants" or "objective.scenarios").
// Returns an empty vector when the array is absent.
std::vector<NamedStudy> ReadNamedStudies(const Study& base, std::string_view array_path);

// The study with `overrides` ("key=value" strings) applied to its document.
Study WithOverrides(const Study& base, const std::vector<std::string>& overrides);

// "key=value" strings of a JSON object of overrides.
std::vector<std::string> OverrideStrings(const nlohmann::json& overrides);

}  // namespace afcis
