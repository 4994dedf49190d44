// Read by every translation unit before anything else (CMakeLists.txt:
// -include): nlohmann::json's internal checks throw instead of calling
// assert(), which NDEBUG removes. A const lookup of a key that is not there
// (a summary.json someone edited, given to `afcis report`) is then an
// exception with a message, not undefined behaviour.
#pragma once

namespace afcis {
// Throws std::out_of_range (json_checks.cc; out of line, so that the checks in
// nlohmann's noexcept functions, which cannot fail there, draw no -Wterminate).
[[noreturn]] void JsonCheckFailed();
}  // namespace afcis

#define JSON_ASSERT(condition) ((condition) ? static_cast<void>(0) : ::afcis::JsonCheckFailed())
