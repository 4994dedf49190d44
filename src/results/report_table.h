// Small helpers for the Markdown reports: numbers with a fixed number of
// significant digits, free text made inert, and pipe tables (a line end in a
// cell becomes a space: a cell never ends its row).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "base/json.h"

namespace afcis {

std::string Sig(double value, int digits = 4);

// Free text from a study (a description, a trace's path) as Markdown that reads
// as that text and nothing more: \ ` < > [ ] | escaped everywhere (no HTML, no
// links or images, no code spans, no table cells), and a line that starts with
// # = - + * > escaped at its start (no headings, rules, lists or quotes); CR
// dropped. Line ends stay (a description may have paragraphs).
std::string MarkdownText(std::string_view text);

// The study's description from a run's summary.json ("configuration" "study"),
// as MarkdownText and a paragraph; "" when it has none.
std::string DescriptionMarkdown(const nlohmann::json& summary);

class MarkdownTable {
 public:
  explicit MarkdownTable(std::vector<std::string> header);
  void Row(std::vector<std::string> cells);
  std::string Render() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace afcis
