// nlohmann::json as every file of the workbench includes it (instead of
// <nlohmann/json.hpp>; cmake/check_code_health.py enforces it): its internal
// checks throw instead of calling assert(), which NDEBUG removes. A const
// lookup of a key that is not there (a summary.json someone edited, given to
// `afcis report`) is then an exception with a message, not undefined behaviour.
// JSON_ASSERT must be defined before nlohmann's header is first read, hence
// the one include for every file.
#pragma once

namespace afcis {
// Throws std::out_of_range (json.cc; out of line, so that the checks in
// nlohmann's noexcept functions, which cannot fail there, draw no -Wterminate).
[[noreturn]] void JsonCheckFailed();
}  // namespace afcis

#define JSON_ASSERT(condition) ((condition) ? static_cast<void>(0) : ::afcis::JsonCheckFailed())

#include <nlohmann/json.hpp>
