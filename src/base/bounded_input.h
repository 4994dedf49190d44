// Reading a file a user (or anyone who can write a shared folder) may have
// planted: only a regular file is read (a FIFO named summary.json would block
// the reader for ever; a device would never end), opened with O_NONBLOCK so
// that not even the open blocks, and only up to a size. JSON from such a file
// is parsed with a nesting limit, so that nothing that walks it afterwards
// (flattening, dump, a report) recurses 30000 deep.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "base/json.h"

namespace afcis {

// The whole of `file`; throws std::runtime_error naming it when it is missing,
// not a regular file, or larger than max_bytes.
std::string ReadRegularFile(const std::filesystem::path& file, std::size_t max_bytes);

// The largest summary.json (or other run-folder JSON file) afcis reads.
inline constexpr std::size_t kMaxSummaryBytes = std::size_t{256} << 20;

// Deepest nesting of arrays and objects ParseBoundedJson accepts.
inline constexpr int kMaxJsonDepth = 64;

// `text` as JSON; discarded (a null) when it is not JSON or nests deeper than kMaxJsonDepth.
nlohmann::json ParseBoundedJson(std::string_view text);

}  // namespace afcis
