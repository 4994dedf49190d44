#include "study/resolved_study.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>

#include "study/study_keys.h"
#include "study/toml_text.h"

namespace afcis {
namespace {

// Every "road.path" override in variants and scenarios, absolute like the study's own.
void MakeRoadPathsAbsolute(toml::node& node, const std::filesystem::path& base_dir) {
  if (toml::table* table = node.as_table()) {
    for (auto&& [key, value] : *table) {
      if (key.str() == "road.path" && value.is_string()) {
        const std::string path = value.as_string()->get();
        *value.as_string() = std::filesystem::absolute(base_dir / path).lexically_normal().string();
      } else {
        MakeRoadPathsAbsolute(value, base_dir);
      }
    }
  } else if (toml::array* array = node.as_array()) {
    for (toml::node& element : *array) MakeRoadPathsAbsolute(element, base_dir);
  }
}

// "tune.variables[0]" -> "[[tune.variables]]", "tune" -> "[tune]".
std::string TableHeader(const std::string& table) {
  const std::size_t bracket = table.find('[');
  return bracket == std::string::npos ? "[" + table + "]" : "[[" + table.substr(0, bracket) + "]]";
}

// The deferred sections as the readers read them, then the arrays of tables of
// `deferred` that no reader recorded, as they were.
std::string ReadSectionsToml(const std::vector<SectionRead>& reads, const toml::table& deferred) {
  std::ostringstream out;
  std::vector<std::string> tables;
  std::vector<std::string> sections;  // the top-level names, in the order first read
  auto section_of = [](const std::string& table) { return table.substr(0, table.find_first_of(".[")); };
  for (const SectionRead& r : reads) {
    if (std::find(tables.begin(), tables.end(), r.table) == tables.end()) tables.push_back(r.table);
    if (std::find(sections.begin(), sections.end(), section_of(r.table)) == sections.end())
      sections.push_back(section_of(r.table));
  }
  // A section before its sub-tables ([objective] before [objective.weights]).
  auto rank = [&](const std::string& table) {
    const std::string top = section_of(table);
    return std::pair(std::find(sections.begin(), sections.end(), top) - sections.begin(), table != top);
  };
  std::stable_sort(tables.begin(), tables.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  for (const std::string& table : tables) {
    out << "\n" << TableHeader(table) << "\n";
    for (const SectionRead& r : reads)
      if (r.table == table)
        out << r.key << " = " << r.value << (r.comment.empty() ? "" : "  # " + TomlCommentText(r.comment)) << "\n";
  }
  auto recorded = [&](const std::string& path) {
    return std::any_of(tables.begin(), tables.end(),
                       [&](const std::string& t) { return t.starts_with(path + "["); });
  };
  toml::table rest;
  for (auto&& [name, node] : deferred) {
    const std::string top(name.str());
    if (const toml::array* a = node.as_array(); a && a->is_array_of_tables() && !recorded(top))
      rest.insert(name, *a);
    if (const toml::table* t = node.as_table()) {
      for (auto&& [child, value] : *t) {
        const std::string path = top + "." + std::string(child.str());
        if (const toml::array* a = value.as_array(); a && a->is_array_of_tables() && !recorded(path)) {
          if (!rest.contains(top)) rest.insert(name, toml::table{});
          rest[name].as_table()->insert(child, *a);
        }
      }
    }
  }
  if (!rest.empty()) out << "\n" << toml::toml_formatter(rest) << "\n";
  return out.str();
}

}  // namespace

std::string ResolvedStudyToml(const Study& study, const std::vector<SectionRead>* reads) {
  std::ostringstream out;
  out << "# Resolved study (from " << TomlCommentText(study.source.string())
      << "): every key with its value, defaults included.\n";
  for (const std::string& note : study.notes) out << "# " << TomlCommentText(note) << "\n";
  KeyView view{&study.meta, &study.config, &study.psd, 0};

  auto write_key = [&](const KeySpec& spec) {
    out << spec.Name() << " = ";
    switch (spec.kind) {
      case KeyKind::kReal:
        out << TomlReal(spec.get_number(view));
        break;
      case KeyKind::kInteger:
        out << static_cast<long long>(spec.get_number(view));
        break;
      case KeyKind::kEnum:
      case KeyKind::kString:
        // A data file as an absolute path, so that the resolved study runs from anywhere.
        out << TomlQuote(spec.path == "road.path"
                         ? std::filesystem::absolute(study.base_dir / spec.get_text(view))
                               .lexically_normal()
                               .string()
                         : spec.get_text(view));
        break;
    }
    out << "  # ";
    if (!spec.unit.empty() && spec.unit != "-") out << spec.unit << ", ";
    out << spec.RangeText() << ": " << spec.doc;
    if (const auto d = study.derived.find(std::string(spec.path)); d != study.derived.end())
      out << " (" << d->second << ")";
    out << "\n";
  };

  for (std::string_view section : kStudySections) {
    out << "\n[" << section << "]\n";
    const std::optional<RoadType> road_type =
        section == "road" ? std::optional(study.config.road.type) : std::nullopt;
    for (const KeySpec* spec : SectionKeys(section, road_type)) write_key(*spec);
    if (section != "shaper") continue;
    for (std::size_t i = 0; i < study.config.shaper.extra_modes.size(); ++i) {
      out << "\n[[shaper.modes]]\n";
      view.mode = i;
      for (const KeySpec& spec : StudyKeys())
        if (spec.Indexed()) write_key(spec);
    }
  }

  toml::table deferred;
  for (std::string_view name : kDeferredSections)
    if (const toml::node* node = study.document.get(name))
      node->visit([&](const auto& v) { deferred.insert(name, v); });
  MakeRoadPathsAbsolute(deferred, study.base_dir);
  if (reads != nullptr) out << ReadSectionsToml(*reads, deferred);
  else if (!deferred.empty()) out << "\n" << toml::toml_formatter(deferred) << "\n";
  return out.str();
}

}  // namespace afcis
