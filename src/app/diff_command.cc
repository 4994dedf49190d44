#include "app/diff_command.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "base/bounded_input.h"
#include "base/json.h"
#include "base/number_text.h"
#include "objectives/metrics.h"
#include "results/run_folder.h"
#include "study/study_error.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using Flat = std::map<std::string, nlohmann::json>;

// A FIFO or a device named summary.json is not read (it would block or never
// end); JSON nested deeper than kMaxJsonDepth is not a summary afcis wrote.
nlohmann::json ReadSummary(const fs::path& dir) {
  nlohmann::json summary;
  std::string why;
  try {
    summary = ParseBoundedJson(ReadRegularFile(dir / "summary.json", kMaxSummaryBytes));
  } catch (const std::runtime_error& e) {
    why = std::string(" (") + e.what() + ")";
  }
  if (!IsRunFolder(dir) || !summary.is_object())
    throw StudyError(dir.string() + ": not a finished run folder (no study.toml with a readable summary.json" +
                     (why.empty() ? std::string(", at most ") + std::to_string(kMaxJsonDepth) + " levels deep" : why) +
                     ")");
  return summary;
}

// summary[key] when it is a string, else "?".
std::string TextOf(const nlohmann::json& summary, const char* key) {
  const auto it = summary.find(key);
  return it != summary.end() && it->is_string() ? it->get<std::string>() : "?";
}

// Leaves by dotted path; an array element that has a "name" is keyed by it.
void Flatten(const nlohmann::json& j, const std::string& path, Flat& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) Flatten(value, path.empty() ? key : path + "." + key, out);
  } else if (j.is_array() && !j.empty() && j.front().is_object()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      const auto name = j[i].find("name");
      const std::string key = name != j[i].end() && name->is_string() ? name->get<std::string>() : std::to_string(i);
      Flatten(j[i], path + "[" + key + "]", out);
    }
  } else {
    out[path] = j;
  }
}

// How `key` of summary's "derived" was derived, if it was (text), else nullptr.
const nlohmann::json* DerivedHow(const nlohmann::json& summary, const std::string& key) {
  const auto derived = summary.find("derived");
  if (derived == summary.end() || !derived->is_object()) return nullptr;
  const auto how = derived->find(key);
  return how != derived->end() && how->is_string() ? &*how : nullptr;
}

std::string Text(const nlohmann::json& j) {
  if (j.is_number()) return SignificantText(j.get<double>(), 8);
  if (j.is_string()) return j.get<std::string>();
  return j.dump();
}

// A metric of docs/model.md section 7 anywhere in a summary (metrics.*,
// tuned_metrics.*, scenarios[step].tuned.*, variants[AFC].metrics.*), or the
// best objective: its unit, else nullopt.
std::optional<std::string_view> MetricUnit(const std::string& path) {
  if (path.starts_with("configuration.")) return std::nullopt;
  if (path == "best.objective") return "-";
  const std::string last = path.substr(path.rfind('.') + 1);
  for (const MetricInfo& m : kMetricTable)
    if (m.name == last) return m.unit;
  return std::nullopt;
}

}  // namespace

int RunDiff(const fs::path& a, const fs::path& b) {
  const nlohmann::json sa = ReadSummary(a), sb = ReadSummary(b);
  Flat ca, cb;
  Flatten(sa.value("configuration", nlohmann::json::object()), "", ca);
  Flatten(sb.value("configuration", nlohmann::json::object()), "", cb);
  std::printf("A: %s (%s, %s)\nB: %s (%s, %s)\n\nstudy keys that differ:\n", a.c_str(),
              TextOf(sa, "study").c_str(), TextOf(sa, "run_id").c_str(), b.c_str(), TextOf(sb, "study").c_str(),
              TextOf(sb, "run_id").c_str());
  Flat keys = ca;
  keys.insert(cb.begin(), cb.end());
  int differing = 0;
  for (const auto& [key, unused] : keys) {
    const auto x = ca.find(key), y = cb.find(key);
    const std::string tx = x == ca.end() ? "(not set)" : Text(x->second);
    const std::string ty = y == cb.end() ? "(not set)" : Text(y->second);
    if (tx == ty) continue;
    ++differing;
    // A derived key moved with its source (MODEL "Derived values"): say so, and from what.
    const nlohmann::json* how = DerivedHow(sa, key);
    if (how == nullptr) how = DerivedHow(sb, key);
    std::printf("  %-40s %20s  %20s%s\n", key.c_str(), tx.c_str(), ty.c_str(),
                how != nullptr ? ("  (" + how->get<std::string>() + ")").c_str() : "");
  }
  if (differing == 0) std::printf("  (none)\n");

  Flat ma, mb;
  Flatten(sa, "", ma);
  Flatten(sb, "", mb);
  std::printf("\nmetrics:\n  %-52s %-20s %14s %14s %14s %9s\n", "metric", "unit", "A", "B", "B - A", "change");
  int metrics = 0;
  for (const auto& [key, x] : ma) {
    const auto y = mb.find(key);
    const std::optional<std::string_view> unit = MetricUnit(key);
    if (!unit || y == mb.end() || !x.is_number() || !y->second.is_number()) continue;
    const double va = x.get<double>(), vb = y->second.get<double>();
    // A level in dB changes by B - A dB; a per-cent change of it means nothing.
    const bool level = key.ends_with("_db");
    const std::string change = !level && va != 0 && std::isfinite(va)
                                   ? SignificantText(100 * (vb - va) / std::fabs(va), 3) + " %"
                                   : "-";
    std::printf("  %-52s %-20s %14s %14s %14s %9s\n", key.c_str(), std::string(*unit).c_str(),
                SignificantText(va, 6).c_str(), SignificantText(vb, 6).c_str(),
                SignificantText(vb - va, 4).c_str(), change.c_str());
    ++metrics;
  }
  if (metrics == 0) std::printf("  (no metric both runs report)\n");
  return 0;
}

}  // namespace afcis
