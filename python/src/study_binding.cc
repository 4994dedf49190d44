// afcis.load_study and afcis.Study: a study file or TOML text with overrides,
// read by the CLI's own reader (study/study_file.h), so that every error is the
// StudyError `afcis` reports with exit status 2, word for word.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bindings.h"
#include "py_study.h"
#include "results/summary_json.h"
#include "study/study_kind_name.h"
#include "study/resolved_study.h"
#include "study/study_error.h"

namespace afcis::python {

namespace py = pybind11;
namespace fs = std::filesystem;

PyStudy PyStudy::FromFile(const fs::path& file, std::vector<std::string> overrides) {
  PyStudy s;
  s.file_ = file;
  s.study_ = s.Read(overrides);
  s.overrides_ = std::move(overrides);
  return s;
}

PyStudy PyStudy::FromText(std::string text, std::string source_name, fs::path base_dir,
                          std::vector<std::string> overrides) {
  PyStudy s;
  s.from_file_ = false;
  s.text_ = std::move(text);
  s.source_name_ = std::move(source_name);
  s.base_dir_ = std::move(base_dir);
  s.study_ = s.Read(overrides);
  s.overrides_ = std::move(overrides);
  return s;
}

std::shared_ptr<const Study> PyStudy::Read(const std::vector<std::string>& overrides) const {
  if (from_file_) return std::make_shared<const Study>(LoadStudy(file_, overrides));
  return std::make_shared<const Study>(ParseStudy(text_, source_name_, base_dir_, overrides));
}

void PyStudy::Set(const std::string& key_equals_value) {
  std::vector<std::string> overrides = overrides_;
  overrides.push_back(key_equals_value);
  study_ = Read(overrides);  // throws before anything changes
  overrides_ = std::move(overrides);
}

namespace {

// Text as bytes: a str with surrogate escapes (invalid UTF-8 read from a file
// or an argv) reaches the reader as the bytes it stands for, as in the CLI.
std::string Bytes(py::handle text) {
  if (py::isinstance<py::bytes>(text)) return text.cast<std::string>();
  return text.attr("encode")("utf-8", "surrogateescape").cast<std::string>();
}

// A Python value as the TOML value of a --set override: bool, int, float
// (repr: the shortest text that reads back to the same double), a list of
// them; a str is the CLI's own text (read as TOML if it parses, else bare text).
// Lists nest at most 64 deep, as the study reader's values (a list that holds
// itself would recurse for ever).
std::string TomlValue(py::handle value, bool in_list, int depth = 0) {
  constexpr int kMaxDepth = 64;
  if (depth > kMaxDepth)
    throw py::value_error("an override value nests lists more than " + std::to_string(kMaxDepth) +
                          " deep (a list that contains itself?)");
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value)) {
    if (!in_list) return Bytes(value);
    return py::module_::import("json").attr("dumps")(value).cast<std::string>();
  }
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__"))
    return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__"))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (py::isinstance<py::sequence>(value)) {
    std::string out = "[";
    for (py::handle e : value) out += (out.size() > 1 ? ", " : "") + TomlValue(e, true, depth + 1);
    return out + "]";
  }
  throw py::type_error("an override value must be a bool, int, float, str or a list of them, not " +
                       py::str(py::type::handle_of(value)).cast<std::string>());
}

// {"controller.kp": 25000} or ["controller.kp=25000", ...] as --set texts.
std::vector<std::string> OverrideTexts(const py::object& overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (py::isinstance<py::dict>(overrides)) {
    for (auto [key, value] : overrides.cast<py::dict>())
      out.push_back(Bytes(key) + "=" + TomlValue(value, false));
    return out;
  }
  if (py::isinstance<py::str>(overrides) || py::isinstance<py::bytes>(overrides))
    return {Bytes(overrides)};
  for (py::handle o : overrides) out.push_back(Bytes(o));
  return out;
}

// A file name as the system reads it: a NUL would end it early (the file
// before it would be read), so it is refused as Python's open() refuses it.
std::string FilePath(const std::string& name) {
  if (name.find('\0') != std::string::npos) throw py::value_error("embedded null byte in the study path");
  return name;
}

// A str names a file unless it holds a newline or '=' (then it is TOML text);
// an os.PathLike always names a file.
PyStudy LoadStudyFrom(const py::object& path_or_text, const py::object& overrides) {
  std::vector<std::string> texts = OverrideTexts(overrides);
  const bool is_str = py::isinstance<py::str>(path_or_text) || py::isinstance<py::bytes>(path_or_text);
  if (is_str) {
    const std::string s = Bytes(path_or_text);
    if (s.find('\n') != std::string::npos || s.find('=') != std::string::npos)
      return PyStudy::FromText(s, "<string>", fs::current_path(), std::move(texts));
    return PyStudy::FromFile(FilePath(s), std::move(texts));
  }
  const py::object fspath = py::module_::import("os").attr("fspath")(path_or_text);
  return PyStudy::FromFile(FilePath(Bytes(fspath)), std::move(texts));
}

py::object JsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace

void RegisterStudy(py::module_& m) {
  py::class_<PyStudy>(m, "Study", "A validated study (see afcis.load_study).")
      .def_property_readonly("kind", [](const PyStudy& s) { return StudyKindName(s.study().meta.kind); })
      .def_property_readonly("name", [](const PyStudy& s) { return s.study().meta.name; })
      .def_property_readonly("description", [](const PyStudy& s) { return s.study().meta.description; })
      .def_property_readonly("source", [](const PyStudy& s) { return s.study().source.string(); })
      .def_property_readonly("overrides", &PyStudy::overrides)
      .def_property_readonly("derived", [](const PyStudy& s) { return s.study().derived; })
      .def_property_readonly("notes", [](const PyStudy& s) { return s.study().notes; })
      .def("resolved", [](const PyStudy& s) { return JsonToPython(ConfigurationJson(s.study())); },
           "Every key of the resolved study, defaults included, as nested dicts.")
      .def("resolved_toml", [](const PyStudy& s) { return ResolvedStudyToml(s.study()); },
           "The resolved study as `afcis validate` prints it.")
      .def("set", [](PyStudy& s, const py::object& path, const py::object& value) {
             s.Set(Bytes(path) + "=" + TomlValue(value, false));
           }, py::arg("path"), py::arg("value"),
           "Overrides one key as --set does; raises StudyError (the study unchanged) if bad.")
      .def("copy", [](const PyStudy& s) { return PyStudy(s); })
      .def("__copy__", [](const PyStudy& s) { return PyStudy(s); })
      .def("__repr__", [](const PyStudy& s) {
        return "<afcis.Study " + s.study().meta.name + " (" + StudyKindName(s.study().meta.kind) + ") from " +
               s.study().source.string() + ">";
      });
  RefuseNew(m.attr("Study"), "use afcis.load_study(path_or_toml_text)");
  m.def("load_study", &LoadStudyFrom, py::arg("path_or_toml_text"), py::arg("overrides") = py::none(),
        "Reads a study file (an os.PathLike, or a str without newline or '=') or TOML text, with\n"
        "overrides as `afcis --set`: {\"controller.kp\": 25000} or [\"controller.kp=25000\"] (a str\n"
        "value is the CLI's text). Raises StudyError with the CLI's exit-2 message.");
}

}  // namespace afcis::python
