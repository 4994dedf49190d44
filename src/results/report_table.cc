#include "results/report_table.h"

#include <cmath>
#include <cstdio>

namespace afcis {

std::string Sig(double value, int digits) {
  if (std::isnan(value)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  return buf;
}

std::string MarkdownText(std::string_view text) {
  std::string out;
  bool line_start = true;
  for (const char c : text) {
    if (c == '\r') continue;
    const bool structural = std::string_view("\\`<>[]|").find(c) != std::string_view::npos;
    const bool leading = line_start && std::string_view("#=-+*>").find(c) != std::string_view::npos;
    if (structural || leading) out += '\\';
    out += c;
    if (c == '\n') line_start = true;
    else if (c != ' ' && c != '\t') line_start = false;
  }
  return out;
}

std::string DescriptionMarkdown(const nlohmann::json& summary) {
  const auto config = summary.find("configuration");
  if (config == summary.end() || !config->contains("study")) return "";
  const std::string text = (*config)["study"].value("description", "");
  return text.empty() ? "" : MarkdownText(text) + "\n\n";
}

MarkdownTable::MarkdownTable(std::vector<std::string> header) : header_(std::move(header)) {}

void MarkdownTable::Row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }

std::string MarkdownTable::Render() const {
  auto line = [](const std::vector<std::string>& cells) {
    std::string out = "|";
    for (std::string c : cells) {
      for (char& ch : c)
        if (ch == '\n' || ch == '\r') ch = ' ';
      out += " " + c + " |";
    }
    return out + "\n";
  };
  std::string out = line(header_) + "|";
  for (std::size_t i = 0; i < header_.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : rows_) out += line(r);
  return out;
}

}  // namespace afcis
