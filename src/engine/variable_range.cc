#include "engine/variable_range.h"

#include <algorithm>

#include "base/number_text.h"
#include "study/study_error.h"

namespace afcis {

const toml::array& VariableTables(SectionReader& section, const std::string& section_name,
                                  const std::string& file, const std::string& needs) {
  const toml::node* vars = section.Node("variables");
  const toml::array* array = vars ? vars->as_array() : nullptr;
  if (!array || array->empty() || !array->is_array_of_tables())
    throw StudyError((vars ? NodeSubject(*vars, section_name + ".variables", file) : file) +
                     ": needs [[" + section_name + ".variables]] tables with " + needs);
  return *array;
}

void RejectRepeatedPath(const std::vector<std::string>& earlier, const std::string& path,
                        const toml::table& entry, const std::string& where,
                        const std::string& file) {
  if (std::find(earlier.begin(), earlier.end(), path) == earlier.end()) return;
  const toml::node* node = entry.get("path");
  throw StudyError(NodeSubject(node ? *node : entry, where + ".path", file) +
                   ": listed twice (each variable once)");
}

const KeySpec& VariableKey(const toml::table& entry, const std::string& where, const Study& study,
                           const std::string& path, bool numeric_only, const std::string& rule) {
  const KeySpec* key = FindKey(path, study.config.road.type);
  if (!key || key->Section() == "study" || key->Section() == "metrics" ||
      (numeric_only && !key->Numeric()))
    throw StudyError((entry.get("path") ? NodeSubject(*entry.get("path"), where + ".path",
                                                      study.source.string())
                                        : NodeSubject(entry, where, study.source.string())) +
                     ": " + rule);
  return *key;
}

VariableRange ReadVariableRange(SectionReader& v, const toml::table& entry,
                                const std::string& where, const std::string& file,
                                const std::string& path, const KeySpec& key, bool allow_equal) {
  if (key.kind == KeyKind::kInteger)
    v.Fail(*entry.get("path"), "path",
           path + " is an integer key: it cannot be a continuous variable (a sweep lists its "
                  "values = [...])");
  const auto lower = v.OptionalNumber("lower"), upper = v.OptionalNumber("upper");
  if (!lower || !upper) throw StudyError(NodeSubject(entry, where, file) + ": needs lower and upper");
  VariableRange range{*lower, *upper, false};
  if (allow_equal ? !(range.lower <= range.upper) : !(range.lower < range.upper))
    v.Fail(*entry.get("upper"), "upper",
           std::string(allow_equal ? "must be >= lower = " : "must be > lower = ") +
               FormatNumber(range.lower));
  for (const char* bound : {"lower", "upper"})
    if (auto why = key.CheckNumber(bound[0] == 'l' ? range.lower : range.upper))
      v.Fail(*entry.get(bound), bound, "outside " + path + "'s range: " + *why);
  range.log_scale = v.Text("scale", "linear", {"linear", "log"}) == "log";
  if (range.log_scale && !(range.lower > 0))
    v.Fail(*entry.get("scale"), "scale", "\"log\" needs lower > 0");
  return range;
}

}  // namespace afcis
