#include "study/study_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "base/join.h"
#include "study/csv_table.h"
#include "study/estimator_overrides.h"
#include "study/study_error.h"
#include "study/toml_shape.h"
#include "study/study_keys.h"
#include "study/toml_text.h"
#include "study/design_rule.h"

namespace afcis {
namespace {

constexpr std::string_view kOverridePrefix = "--set ";

bool IsOverride(const toml::source_region& s) {
  return s.path && std::string_view(*s.path).starts_with(kOverridePrefix);
}

// "FILE:LINE:COL", or the whole "--set key=value" for an override value.
std::string Location(const toml::node& node, std::string_view fallback) {
  const toml::source_region& s = node.source();
  if (!s.path) return std::string(fallback);
  if (IsOverride(s)) return *s.path;
  return *s.path + ":" + std::to_string(s.begin.line) + ":" + std::to_string(s.begin.column);
}

// The value as written, for messages; empty for a table.
std::string Render(const toml::node& node) {
  if (const auto* s = node.as_string()) return TomlQuote(s->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return TomlReal(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (node.is_table()) return {};
  if (const auto* a = node.as_array(); a && !a->empty() && a->is_array_of_tables())
    return "an array of tables";
  std::ostringstream out;
  node.visit([&](const auto& v) { out << v; });
  return out.str();
}

std::string TypeRule(const KeySpec& spec) {
  const std::string unit =
      spec.unit.empty() || spec.unit == "-" ? std::string() : " " + std::string(spec.unit);
  switch (spec.kind) {
    case KeyKind::kReal:
      return "must be a number in " + spec.RangeText() + unit;
    case KeyKind::kInteger:
      return "must be an integer in " + spec.RangeText() + unit;
    case KeyKind::kEnum:
      return "must be a string, one of " + spec.RangeText();
    case KeyKind::kString:
      return "must be a string" +
             (spec.text_rule.empty() ? std::string() : " (" + std::string(spec.text_rule) + ")");
  }
  return {};
}

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

template <std::size_t N>
bool Contains(const std::array<std::string_view, N>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The entries of a table in the order they appear in the file (override
// values last), so that the first error reported is the first in the file.
std::vector<std::pair<std::string_view, const toml::node*>> InFileOrder(const toml::table& table) {
  std::vector<std::pair<std::string_view, const toml::node*>> entries;
  for (const auto& [key, node] : table) entries.emplace_back(key.str(), &node);
  auto rank = [](const toml::node* n) {
    const toml::source_region& s = n->source();
    return std::tuple(IsOverride(s), s.begin.line, s.begin.column);
  };
  std::stable_sort(entries.begin(), entries.end(),
                   [&](const auto& a, const auto& b) { return rank(a.second) < rank(b.second); });
  return entries;
}

// The node at a key path ("shaper.modes.0.frequency"), or nullptr.
const toml::node* Lookup(const toml::table& document, std::string_view path) {
  const toml::node* node = &document;
  while (node != nullptr && !path.empty()) {
    const std::size_t dot = path.find('.');
    const std::string_view part = path.substr(0, dot);
    path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
    if (const auto* table = node->as_table()) {
      node = table->get(part);
    } else if (const auto* array = node->as_array()) {
      std::size_t index = 0;
      const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
      node = ec == std::errc() && ptr == part.data() + part.size() ? array->get(index) : nullptr;
    } else {
      node = nullptr;
    }
  }
  return node;
}

std::string DefaultStudyName(const std::string& source_name) {
  const std::string stem = std::filesystem::path(source_name).stem().string();
  const KeySpec* spec = FindKey("study.name");
  return spec->CheckText(stem) ? std::string("study") : stem;
}

class StudyReader {
 public:
  StudyReader(toml::table document, const std::string& source_name,
              const std::filesystem::path& base_dir) {
    study_.source = source_name;
    study_.base_dir = base_dir;
    study_.document = std::move(document);
    study_.meta.name = DefaultStudyName(source_name);
    source_name_ = source_name;
  }

  Study Read() {
    const toml::table& doc = study_.document;
    CheckSections(doc);
    ReadSection("study", {});
    ReadSection("vehicle", {"preset"});
    ReadSection("actuator", {});
    ReadSection("controller", {});
    ReadSection("shaper", {});
    ReadShaperModes();
    ReadSection("road", {"type"});
    ReadSection("simulation", {});
    ReadSection("metrics", {});
    DeriveDefaults();
    LoadCsvRoad();
    CheckRelations();
    return std::move(study_);
  }

 private:
  [[noreturn]] void Fail(const toml::node& node, std::string_view path,
                         const std::string& what) const {
    throw StudyError(NodeSubject(node, path, source_name_) + ": " + what);
  }

  const toml::table* Section(std::string_view name) const {
    const toml::node* node = study_.document.get(name);
    return node != nullptr ? node->as_table() : nullptr;
  }

  void CheckSections(const toml::table& doc) const {
    for (const auto& [name, node] : InFileOrder(doc)) {
      if (Contains(kStudySections, name)) {
        if (!node->is_table()) Fail(*node, name, "must be a table: [" + std::string(name) + "]");
      } else if (!Contains(kDeferredSections, name)) {
        const std::string subject =
            node->is_table()
                ? Location(*node, source_name_) + ": [" + std::string(name) + "]: unknown section"
                : NodeSubject(*node, name, source_name_) + ": unknown top-level key";
        throw StudyError(subject + "; the sections are " + Join(kStudySections) + ", " +
                         Join(kDeferredSections));
      }
    }
  }

  // Reads every key of [section] through the registry; the keys in `first` go
  // before the others, in that order.
  void ReadSection(std::string_view section, std::initializer_list<std::string_view> first) {
    const toml::table* table = Section(section);
    if (table == nullptr) return;
    for (std::string_view key : first)
      if (const toml::node* node = table->get(key)) Apply(section, key, *node);
    for (const auto& [key, node] : InFileOrder(*table)) {
      if (std::find(first.begin(), first.end(), key) != first.end()) continue;
      if (section == "shaper" && key == "modes") continue;  // ReadShaperModes
      Apply(section, key, *node);
    }
  }

  void Apply(std::string_view section, std::string_view key, const toml::node& node) {
    const std::string path = std::string(section) + "." + std::string(key);
    const RoadType road_type = study_.config.road.type;
    const KeySpec* spec = FindKey(path, road_type);
    if (spec != nullptr && !spec->Indexed()) {
      Set(*spec, node, path, 0);
      return;
    }
    if (section == "road" && FindKey(path) != nullptr)
      Fail(node, path,
           "does not apply to road.type = \"" + std::string(RoadTypeName(road_type)) +
               "\"; its keys are " + KeyNameList("road", road_type));
    std::string allowed = KeyNameList(section, road_type);
    if (section == "shaper") allowed += ", modes ([[shaper.modes]])";
    Fail(node, path,
         "unknown key; the keys of [" + std::string(section) + "]" +
             (section == "road"
                  ? " with road.type = \"" + std::string(RoadTypeName(road_type)) + "\""
                  : std::string()) +
             " are " + allowed);
  }

  // Checks the node's type and the value's range, then stores it.
  void Set(const KeySpec& spec, const toml::node& node, const std::string& path, std::size_t mode) {
    const KeyRef ref{&study_.meta, &study_.config, &study_.psd, mode};
    switch (spec.kind) {
      case KeyKind::kReal: {
        double value = 0.0;
        if (const auto* i = node.as_integer())
          value = static_cast<double>(i->get());
        else if (const auto* f = node.as_floating_point())
          value = f->get();
        else
          Fail(node, path, TypeRule(spec));
        if (const auto why = spec.CheckNumber(value)) Fail(node, path, *why);
        spec.set_number(ref, value);
        return;
      }
      case KeyKind::kInteger: {
        const auto* i = node.as_integer();
        if (i == nullptr)
          Fail(
              node, path,
              TypeRule(spec) + (node.is_floating_point() ? " (no decimal point or exponent)" : ""));
        // Compared as integers: bounds are exact, values beyond 2^53 are not as doubles.
        const std::int64_t value = i->get();
        if (value < static_cast<std::int64_t>(spec.lower))
          Fail(node, path, "must be >= " + FormatNumber(spec.lower));
        if (value > static_cast<std::int64_t>(spec.upper))
          Fail(node, path, "must be <= " + FormatNumber(spec.upper));
        spec.set_number(ref, static_cast<double>(value));
        return;
      }
      case KeyKind::kEnum:
      case KeyKind::kString: {
        const auto* s = node.as_string();
        if (s == nullptr) Fail(node, path, TypeRule(spec));
        if (const auto why = spec.CheckText(s->get())) Fail(node, path, *why);
        spec.set_text(ref, s->get());
        return;
      }
    }
  }

  void ReadShaperModes() {
    const toml::table* shaper = Section("shaper");
    const toml::node* node = shaper != nullptr ? shaper->get("modes") : nullptr;
    if (node == nullptr) return;
    const toml::array* modes = node->as_array();
    if (modes == nullptr || (!modes->empty() && !modes->is_array_of_tables()))
      Fail(*node, "shaper.modes", "must be an array of tables: [[shaper.modes]]");
    std::vector<ShaperMode>& extra = study_.config.shaper.extra_modes;
    for (std::size_t i = 0; i < modes->size(); ++i) {
      const toml::table& mode = *modes->get(i)->as_table();
      const std::string prefix = "shaper.modes." + std::to_string(i) + ".";
      extra.emplace_back();
      if (mode.get("type") == nullptr)
        throw StudyError(Location(mode, source_name_) + ": " + prefix.substr(0, prefix.size() - 1) +
                         ": type is required, one of " + FindKey("shaper.type")->RangeText());
      for (const auto& [key, value] : InFileOrder(mode)) {
        const std::string path = prefix + std::string(key);
        const KeySpec* spec = FindKey(path);
        if (spec == nullptr)
          Fail(*value, path,
               "unknown key; the keys of [[shaper.modes]] are type, frequency, damping, order, "
               "tolerance");
        Set(*spec, *value, path, i);
      }
    }
  }

  bool Given(std::string_view section, std::string_view key) const {
    const toml::table* table = Section(section);
    return table != nullptr && table->get(key) != nullptr;
  }

  // The design rule (design_rule.h) on the keys the study leaves out.
  void DeriveDefaults() {
    DerivedKeys& d = study_.derived_keys;
    d.mass_estimate = !Given("controller", "mass_estimate");
    d.shaper_frequency = !Given("shaper", "frequency");
    d.shaper_damping = !Given("shaper", "damping");
    try {
      ApplyDesignRule(study_.config, d);
    } catch (const DesignError& e) {
      const toml::node* node = study_.config.shaper.design == ShaperDesign::kClosedLoop
                                   ? Lookup(study_.document, "shaper.design")
                                   : nullptr;
      throw StudyError((node != nullptr ? Location(*node, source_name_) : source_name_) + ": " +
                       e.what());
    }
    study_.derived = DerivationNotes(study_.config, d, /*at_point=*/false);
  }

  void LoadCsvRoad() {
    RoadParams& road = study_.config.road;
    if (road.type != RoadType::kCsv) return;
    const toml::table* table = Section("road");
    const toml::node* path_node = table != nullptr ? table->get("path") : nullptr;
    if (path_node == nullptr) {
      const std::string where = table != nullptr ? Location(*table, source_name_) : source_name_;
      throw StudyError(where + ": road.path is required for road.type = \"csv\" (" +
                       std::string(FindKey("road.path", RoadType::kCsv)->doc) + ")");
    }
    const std::filesystem::path file = study_.base_dir / road.csv.path;
    try {
      CsvTable csv = ReadCsvTable(file);
      const auto time = csv.FindColumn({"time_s", "time"});
      const auto height = csv.FindColumn({"height_m", "height", "road_m"});
      if (!time || !height) {
        std::string have;
        for (const std::string& c : csv.columns) have += (have.empty() ? "" : ", ") + c;
        throw StudyError(file.string() + ": needs a time column (time_s or time) and a height " +
                         "column (height_m, height or road_m); the columns are " + have);
      }
      CheckStrictlyIncreasing(csv, *time, file);
      road.csv_time = std::move(csv.values[*time]);
      road.csv_height = std::move(csv.values[*height]);
    } catch (const StudyError& e) {
      Fail(*path_node, "road.path", e.what());
    }
  }

  void CheckRelations() const {
    const auto conflict = FindKeyConflict(study_.config, study_.psd);
    if (!conflict) return;
    const toml::table& doc = study_.document;
    std::string subject;
    if (const toml::node* own = Lookup(doc, conflict->key)) {
      subject = NodeSubject(*own, conflict->key, source_name_);
    } else {
      const toml::node* other = Lookup(doc, conflict->other_key);
      subject = (other != nullptr ? Location(*other, source_name_) : source_name_) + ": " +
                conflict->key + " = " + FormatNumber(conflict->value);
      if (const auto d = study_.derived.find(conflict->key); d != study_.derived.end())
        subject += " (" + d->second + ")";
    }
    throw StudyError(subject + ": " + conflict->requirement);
  }

  Study study_;
  std::string source_name_;
};

// The keys of [road] that do not apply to a road of type `type_name` (an
// unknown name drops nothing: the reader reports it), erased, as notes.
std::vector<std::string> DropRoadKeysOfOtherTypes(toml::table& road, const std::string& type_name,
                                                  const std::string& label) {
  std::vector<std::string> notes;
  const std::optional<RoadType> type = RoadTypeFromName(type_name);
  if (!type) return notes;
  std::vector<std::string> dropped;
  for (const auto& [key, value] : road) {
    const std::string path = "road." + std::string(key.str());
    if (key.str() != "type" && FindKey(path) != nullptr && FindKey(path, *type) == nullptr) {
      dropped.push_back(std::string(key.str()));
      notes.push_back(path + " = " + Render(value) + " dropped: it does not apply to road.type = \"" +
                      type_name + "\" (" + label + ")");
    }
  }
  for (const std::string& key : dropped) road.erase(key);
  return notes;
}

// Inserts the node `value` (an override's parsed value, with its source) as `name` of `table`.
void InsertMoved(toml::table& table, std::string_view name, toml::node& value) {
  value.visit([&](auto& v) { table.insert_or_assign(name, std::move(v)); });
}

toml::table& ChildTable(toml::table& parent, std::string_view name, const std::string& label) {
  toml::node* node = parent.get(name);
  if (node == nullptr) node = &parent.insert(name, toml::table{}).first->second;
  toml::table* table = node->as_table();
  if (table == nullptr) throw StudyError(label + ": " + std::string(name) + " is not a table");
  return *table;
}

}  // namespace

std::string NodeSubject(const toml::node& node, std::string_view path, std::string_view fallback) {
  if (IsOverride(node.source())) return *node.source().path;
  const std::string value = Render(node);
  return Location(node, fallback) + ": " + std::string(path) +
         (value.empty() ? std::string() : " = " + value);
}

std::vector<std::string> ApplyOverride(toml::table& document, std::string_view key_equals_value) {
  const std::size_t eq = key_equals_value.find('=');
  if (eq == std::string_view::npos)
    throw StudyError(std::string(kOverridePrefix) + std::string(key_equals_value) +
                     ": expected key=value, e.g. --set controller.kp=25000");
  const std::string key(Trim(key_equals_value.substr(0, eq)));
  const std::string raw(Trim(key_equals_value.substr(eq + 1)));
  const KeySpec* spec = FindKey(key);
  const std::string label = std::string(kOverridePrefix) + key + "=" + raw;
  if (spec == nullptr) {
    // Keys of the deferred sections ("tune.max_evals", "objective.weights.vdv")
    // go in as they are; the layer that reads the section validates them.
    const std::size_t dot = key.find('.');
    const std::string section = key.substr(0, dot);
    if (dot == std::string::npos ||
        std::find(kDeferredSections.begin(), kDeferredSections.end(), section) ==
            kDeferredSections.end())
      throw StudyError(std::string(kOverridePrefix) + key +
                       ": no such key; see `afcis validate` for the keys");
    std::optional<toml::table> parsed;
    CheckTomlShape(key_equals_value, label);
    for (const std::string& literal : {raw, TomlQuote(raw)}) {
      try {
        parsed = toml::parse(std::string_view("v = " + literal), std::string_view(label));
        break;
      } catch (const toml::parse_error&) {
      }
    }
    if (!parsed) throw StudyError(label + ": the value is neither a TOML value nor valid UTF-8 text");
    toml::table* table = &document;
    std::string_view rest = std::string_view(key);
    for (std::size_t next; (next = rest.find('.')) != std::string_view::npos; rest = rest.substr(next + 1))
      table = &ChildTable(*table, rest.substr(0, next), label);
    InsertMoved(*table, rest, *parsed->get("v"));
    return {};
  }

  // The value as a TOML value, else as bare text; parsed with the override as
  // its source so that messages about it name the override.
  CheckTomlShape(key_equals_value, label);
  auto parse = [&](const std::string& literal) -> std::optional<toml::table> {
    try {
      toml::table t = toml::parse(std::string_view("v = " + literal), std::string_view(label));
      if (t.size() == 1 && t.get("v") != nullptr) return t;
    } catch (const toml::parse_error&) {
    }
    return std::nullopt;
  };
  const bool takes_text = spec->kind == KeyKind::kString || spec->kind == KeyKind::kEnum;
  std::optional<toml::table> parsed = parse(raw);
  if (!parsed || (takes_text && !parsed->get("v")->is_string())) parsed = parse(TomlQuote(raw));
  if (!parsed) throw StudyError(label + ": the value is neither a TOML value nor valid UTF-8 text");
  toml::node& value = *parsed->get("v");

  toml::table& section = ChildTable(document, spec->Section(), label);
  if (!spec->Indexed()) {
    std::vector<std::string> notes;
    if (key == "road.type" && value.is_string())
      notes = DropRoadKeysOfOtherTypes(section, value.as_string()->get(), label);
    if (key == "controller.type" && value.is_string())  // estimator: see estimator_overrides.h
      notes = DropEstimatorKeys(section, value.as_string()->get(), label);
    InsertMoved(section, spec->Name(), value);
    return notes;
  }
  toml::node* modes_node = section.get("modes");
  if (modes_node == nullptr) modes_node = &section.insert("modes", toml::array{}).first->second;
  toml::array* modes = modes_node->as_array();
  if (modes == nullptr) throw StudyError(label + ": shaper.modes is not an array of tables");
  const std::size_t index = *ModeIndex(key);
  if (index > modes->size())
    throw StudyError(label + ": the study has " + std::to_string(modes->size()) +
                     " [[shaper.modes]] entries; the index must be at most " +
                     std::to_string(modes->size()) + " (equal to the count appends an entry)");
  if (index == modes->size()) {
    if (spec->Name() != "type")
      throw StudyError(label + ": the study has " + std::to_string(modes->size()) +
                       " [[shaper.modes]] entries; to append one, set its type first (--set " +
                       "shaper.modes." + std::to_string(index) + ".type=...)");
    modes->push_back(toml::table{});
  }
  toml::table* mode = modes->get(index)->as_table();
  if (mode == nullptr) throw StudyError(label + ": shaper.modes is not an array of tables");
  InsertMoved(*mode, spec->Name(), value);
  return {};
}

Study InterpretStudy(toml::table document, const std::string& source_name,
                     const std::filesystem::path& base_dir) {
  return StudyReader(std::move(document), source_name, base_dir).Read();
}

Study ParseStudy(std::string_view toml_text, const std::string& source_name,
                 const std::filesystem::path& base_dir, const std::vector<std::string>& overrides) {
  toml::table document;
  CheckTomlShape(toml_text, source_name);
  try {
    document = toml::parse(toml_text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    throw StudyError(source_name + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
  }
  std::vector<std::string> notes;
  for (const std::string& o : overrides)
    for (std::string& note : ApplyOverride(document, o)) notes.push_back(std::move(note));
  CheckTomlCharacters(document, source_name);
  Study study = InterpretStudy(std::move(document), source_name, base_dir);
  study.notes = std::move(notes);
  return study;
}

Study LoadStudy(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw StudyError(file.string() + ": " +
                     (ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory
                          ? "no such study file"
                      : ec ? ec.message()  // "Too many levels of symbolic links", "Permission denied"
                           : "not a regular file"));
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw StudyError(file.string() + ": cannot read the study file");
  Study study = ParseStudy(text.str(), file.string(), file.parent_path(), overrides);
  study.source = file;
  return study;
}

}  // namespace afcis
