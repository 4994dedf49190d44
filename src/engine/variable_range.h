// A continuous search or sweep variable of a [[tune.variables]] or
// [[sweep.variables]] entry: `path` (a real-valued study key of the model),
// `lower`, `upper` (inside the key's own range), `scale` = "linear" | "log"
// (log needs lower > 0). Integer keys (simulation.substeps, shaper.order,
// road.count, road.seed, ...) are refused as continuous variables: a sweep lists
// their values (`values = [...]`), a tune cannot vary them.
#pragma once

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "study/section_reader.h"
#include "study/study_file.h"
#include "study/study_keys.h"

namespace afcis {

// The [[<section>.variables]] tables of a section (a StudyError unless there
// is at least one; `needs` says what each table holds).
const toml::array& VariableTables(SectionReader& section, const std::string& section_name,
                                  const std::string& file, const std::string& needs);

// A StudyError at `entry` when `path` is one of `earlier` (each variable once).
void RejectRepeatedPath(const std::vector<std::string>& earlier, const std::string& path,
                        const toml::table& entry, const std::string& where,
                        const std::string& file);

// The key an entry's `path` names, for the road type of `study`; a StudyError
// naming the entry and saying `rule` when it is not a key of the model (study.*
// and metrics.* are not) or, with numeric_only, not a numeric one.
const KeySpec& VariableKey(const toml::table& entry, const std::string& where, const Study& study,
                           const std::string& path, bool numeric_only, const std::string& rule);

struct VariableRange {
  double lower = 0;
  double upper = 1;
  bool log_scale = false;
};

// lower and upper (required), lower < upper (lower <= upper with allow_equal),
// both within `key`'s range, and scale. `key` must be numeric.
VariableRange ReadVariableRange(SectionReader& entry_reader, const toml::table& entry,
                                const std::string& where, const std::string& file,
                                const std::string& path, const KeySpec& key, bool allow_equal);

}  // namespace afcis
