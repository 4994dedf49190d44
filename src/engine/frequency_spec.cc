#include "engine/frequency_spec.h"

#include "base/number_text.h"
#include "study/section_reader.h"
#include "study/study_error.h"

namespace afcis {

const char* FrequencyMethodName(FrequencyMethod method) {
  switch (method) {
    case FrequencyMethod::kLinear: return "linear";
    case FrequencyMethod::kSine: return "sine";
    case FrequencyMethod::kBoth: return "both";
  }
  return "?";
}

FrequencySpec ReadFrequencySpec(const Study& study) {
  const std::string file = study.source.string();
  const auto view = study.document.at_path("frequency");
  if (view && !view.is_table())
    throw StudyError(NodeSubject(*view.node(), "frequency", file) + ": must be a table [frequency]");
  SectionReader r(view.as_table(), "frequency", file);
  FrequencySpec s;
  const std::string method = r.Text("method", "linear", {"linear", "sine", "both"});
  s.method = method == "sine" ? FrequencyMethod::kSine
             : method == "both" ? FrequencyMethod::kBoth
                                : FrequencyMethod::kLinear;
  s.low = r.Number("low", s.low, 1e-3, 1e5, "Hz");
  s.high = r.Number("high", s.high, 1e-3, 1e5, "Hz");
  s.count = static_cast<int>(r.Integer("count", s.count, 2, 100000));
  s.amplitude = r.Number("amplitude", s.amplitude, 0.0, 1.0, "m", /*lower_open=*/true);
  s.settle = r.Number("settle", s.settle, 0.0, 1e4, "s");
  r.Finish();
  auto subject = [&](const char* key, double value) {
    const toml::node* n = view ? view.as_table()->get(key) : nullptr;
    return n ? NodeSubject(*n, std::string("frequency.") + key, file)
             : file + ": frequency." + key + " = " + FormatNumber(value) + " (default)";
  };
  if (!(s.high > s.low))
    throw StudyError(subject("high", s.high) + ": must be > frequency.low = " + FormatNumber(s.low) + " Hz");

  s.variants.push_back({"passive", nlohmann::json{{"controller.type", "passive"}},
                        WithOverrides(study, {"controller.type=\"passive\""})});
  std::vector<NamedStudy> named = ReadNamedStudies(study, "variants");
  if (named.empty())
    throw StudyError(file + ": kind = \"frequency\" needs [[variants]] tables (name + overrides; the "
                     "passive car is added by itself)");
  for (std::size_t i = 0; i < named.size(); ++i) {
    if (named[i].name == "passive") {
      const std::string key = "variants[" + std::to_string(i) + "].name";
      const auto name = study.document.at_path("variants").as_array()->at(i).as_table()->get("name");
      throw StudyError(NodeSubject(*name, key, file) +
                       ": taken by the passive car, which every frequency study includes; choose "
                       "another name");
    }
    s.variants.push_back(std::move(named[i]));
  }
  for (const NamedStudy& v : s.variants) {
    const double nyquist = 0.5 * v.study.config.controller.rate;
    if (!(s.high < nyquist))
      throw StudyError(subject("high", s.high) + ": must be < controller.rate / 2 = " +
                       FormatNumber(nyquist) + " Hz (the Nyquist frequency of variant \"" + v.name +
                       "\")");
  }
  return s;
}

}  // namespace afcis
