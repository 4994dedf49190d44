// Typed, range-checked reading of one table of a study's deferred sections
// ([objective], [tune], [[tune.variables]], [compare], ...), with the same
// messages as the rest of the parser: FILE:LINE:COL: key = value: must be ...
// Keys the caller never asked for are reported by Finish() as unknown.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace afcis {

// One key a SectionReader read, for `afcis validate`: the table ("tune",
// "tune.variables[0]"), the key, its value as TOML (defaults included) and a
// comment (unit, range, whether it is the default).
struct SectionRead {
  std::string table;
  std::string key;
  std::string value;
  std::string comment;
};

// While one is alive, every SectionReader on this thread records what it reads
// into it (the first read of a table's key counts). Scoped rather than passed to
// every reader: the specs of every kind are read by the same checks `afcis run`
// makes, and validate must print exactly what they read.
class SectionReadLog {
 public:
  SectionReadLog();
  ~SectionReadLog();
  SectionReadLog(const SectionReadLog&) = delete;
  SectionReadLog& operator=(const SectionReadLog&) = delete;

  const std::vector<SectionRead>& reads() const { return reads_; }
  void Add(SectionRead read);

 private:
  SectionReadLog* outer_;
  std::vector<SectionRead> reads_;
};

class SectionReader {
 public:
  // `path` names the table in messages ("tune", "tune.variables[0]").
  SectionReader(const toml::table* table, std::string path, std::string file);

  bool present() const { return table_ != nullptr; }
  double Number(std::string_view key, double fallback, double lower, double upper,
                std::string_view unit, bool lower_open = false);
  long Integer(std::string_view key, long fallback, long lower, long upper);
  bool Bool(std::string_view key, bool fallback);
  std::string Text(std::string_view key, std::string fallback,
                   const std::vector<std::string>& allowed = {});
  std::optional<double> OptionalNumber(std::string_view key);
  const toml::node* Node(std::string_view key);
  // Throws StudyError naming the first key that was never read.
  void Finish() const;
  [[noreturn]] void Fail(const toml::node& node, std::string_view key, const std::string& rule) const;

 private:
  void Record(std::string_view key, std::string value, std::string comment) const;
  std::optional<double> RawNumber(std::string_view key);

  const toml::table* table_;
  std::string path_;
  std::string file_;
  std::set<std::string, std::less<>> read_;
};

}  // namespace afcis
