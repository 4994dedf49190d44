// Values written as TOML text: a basic string with every control character
// escaped, and a float that reads back as a float (FormatNumber plus ".0"
// where it would read as an integer).
#pragma once

#include <string>
#include <string_view>

namespace afcis {

std::string TomlQuote(std::string_view text);
// `text` for a "# ..." comment: TomlQuote's escapes without the quotes, so a
// line end in a path or a note cannot end the comment and start TOML.
std::string TomlCommentText(std::string_view text);
std::string TomlReal(double value);

}  // namespace afcis
