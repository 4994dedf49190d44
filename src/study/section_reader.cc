#include "study/section_reader.h"

#include <cmath>
#include <sstream>

#include "study/study_error.h"
#include "study/study_file.h"
#include "study/study_keys.h"
#include "study/toml_text.h"

namespace afcis {

namespace {
thread_local SectionReadLog* g_read_log = nullptr;

std::string Range(double lower, double upper, std::string_view unit, bool lower_open) {
  std::string text = (lower_open ? "(" : "[") + FormatNumber(lower) + ", " + FormatNumber(upper) + "]";
  if (!unit.empty()) text.append(" ").append(unit);
  return text;
}
}  // namespace

SectionReadLog::SectionReadLog() : outer_(g_read_log) { g_read_log = this; }
SectionReadLog::~SectionReadLog() { g_read_log = outer_; }

void SectionReadLog::Add(SectionRead read) {
  for (const SectionRead& r : reads_)
    if (r.table == read.table && r.key == read.key) return;
  reads_.push_back(std::move(read));
}

void SectionReader::Record(std::string_view key, std::string value, std::string comment) const {
  if (g_read_log == nullptr) return;
  const bool given = table_ != nullptr && table_->get(key) != nullptr;
  if (!given) comment += comment.empty() ? "default" : "; default";
  g_read_log->Add({path_, std::string(key), std::move(value), std::move(comment)});
}

SectionReader::SectionReader(const toml::table* table, std::string path, std::string file)
    : table_(table), path_(std::move(path)), file_(std::move(file)) {}

void SectionReader::Fail(const toml::node& node, std::string_view key,
                         const std::string& rule) const {
  throw StudyError(NodeSubject(node, path_ + "." + std::string(key), file_) + ": " + rule);
}

const toml::node* SectionReader::Node(std::string_view key) {
  read_.insert(std::string(key));
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  // A list of values (not tables, which their own readers record), numbers in
  // shortest round-trip form.
  if (const toml::array* a = node ? node->as_array() : nullptr; a && !a->is_array_of_tables()) {
    std::string text;
    for (const toml::node& e : *a) {
      text += text.empty() ? "[" : ", ";
      if (const auto* f = e.as_floating_point()) text += TomlReal(f->get());
      else if (const auto* s = e.as_string()) text += TomlQuote(s->get());
      else e.visit([&](const auto& v) { std::ostringstream o; o << v; text += o.str(); });
    }
    Record(key, text.empty() ? "[]" : text + "]", "");
  }
  return node;
}

std::optional<double> SectionReader::OptionalNumber(std::string_view key) {
  const std::optional<double> v = RawNumber(key);
  if (v) Record(key, TomlReal(*v), "number");
  return v;
}

std::optional<double> SectionReader::RawNumber(std::string_view key) {
  const toml::node* n = Node(key);
  if (!n) return std::nullopt;
  if (const auto* f = n->as_floating_point()) return f->get();
  if (const auto* i = n->as_integer()) return static_cast<double>(i->get());
  Fail(*n, key, "must be a number");
}

double SectionReader::Number(std::string_view key, double fallback, double lower, double upper,
                             std::string_view unit, bool lower_open) {
  const std::optional<double> v = RawNumber(key);
  const std::string range = Range(lower, upper, unit, lower_open);
  Record(key, TomlReal(v.value_or(fallback)), range);
  if (!v) return fallback;
  const bool ok = std::isfinite(*v) && (lower_open ? *v > lower : *v >= lower) && *v <= upper;
  if (!ok) Fail(*table_->get(key), key, "must be in " + range);
  return *v;
}

long SectionReader::Integer(std::string_view key, long fallback, long lower, long upper) {
  const toml::node* n = Node(key);
  const auto* i = n ? n->as_integer() : nullptr;
  Record(key, std::to_string(i ? i->get() : fallback),
         "integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]");
  if (!n) return fallback;
  if (!i) Fail(*n, key, "must be an integer");
  if (i->get() < lower || i->get() > upper)
    Fail(*n, key, "must be an integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]");
  return static_cast<long>(i->get());
}

bool SectionReader::Bool(std::string_view key, bool fallback) {
  const toml::node* n = Node(key);
  const auto* b = n ? n->as_boolean() : nullptr;
  Record(key, (b ? b->get() : fallback) ? "true" : "false", "true or false");
  if (!n) return fallback;
  if (!b) Fail(*n, key, "must be true or false");
  return b->get();
}

std::string SectionReader::Text(std::string_view key, std::string fallback,
                                const std::vector<std::string>& allowed) {
  const toml::node* n = Node(key);
  const auto* s = n ? n->as_string() : nullptr;
  std::string list;
  for (const std::string& a : allowed) list.append(list.empty() ? "\"" : ", \"").append(a).append("\"");
  std::string choices;
  for (const std::string& a : allowed) choices.append(choices.empty() ? "" : " | ").append(a);
  Record(key, TomlQuote(s ? s->get() : fallback), choices.empty() ? "text" : "one of " + choices);
  if (!n) return fallback;
  if (!s) Fail(*n, key, allowed.empty() ? "must be text" : "must be one of " + list);
  if (!allowed.empty()) {
    bool found = false;
    for (const std::string& a : allowed) found = found || a == s->get();
    if (!found) Fail(*n, key, "must be one of " + list);
  }
  return s->get();
}

void SectionReader::Finish() const {
  if (!table_) return;
  for (const auto& [key, value] : *table_) {
    if (read_.count(key.str())) continue;
    std::string known;
    for (const std::string& k : read_) known.append(known.empty() ? "" : ", ").append(k);
    Fail(value, key.str(), "unknown key in [" + path_ + "]; allowed: " + known);
  }
}

}  // namespace afcis
