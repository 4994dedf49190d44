#include "engine/reproduction_spec.h"

#include "base/number_text.h"
#include "study/section_reader.h"

namespace afcis {
namespace {

std::vector<double> NumberList(SectionReader& r, std::string_view key, std::vector<double> fallback,
                               double lower, double upper) {
  const toml::node* n = r.Node(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a || a->empty()) r.Fail(*n, key, "must be a non-empty list of numbers");
  std::vector<double> out;
  for (const toml::node& e : *a) {
    const auto v = e.value<double>();
    if (!v || !(*v >= lower && *v <= upper))
      r.Fail(e, key, "every entry must be a number in [" + FormatNumber(lower) + ", " +
                         FormatNumber(upper) + "]");
    out.push_back(*v);
  }
  return out;
}

}  // namespace

ReproductionSpec ReadReproductionSpec(const Study& study) {
  const auto view = study.document.at_path("reproduction");
  SectionReader r(view.as_table(), "reproduction", study.source.string());
  ReproductionSpec s;
  s.paper = r.Text("paper", "");
  if (const toml::node* n = r.Node("reported_reduction_db")) {
    const toml::table* t = n->as_table();
    if (!t) r.Fail(*n, "reported_reduction_db", "must be a table { variant = dB }");
    for (const auto& [k, v] : *t) {
      const auto db = v.value<double>();
      if (!db) r.Fail(v, "reported_reduction_db." + std::string(k.str()), "must be a number (dB)");
      s.reported_reduction[std::string(k.str())] = *db;
    }
  }
  s.reported_settling_s = r.Number("reported_settling_s", s.reported_settling_s, 0, 1e4, "s");
  s.tune_max_evals = r.Integer("tune_max_evals", s.tune_max_evals, 1, 1000000);
  s.tune_starts = static_cast<int>(r.Integer("tune_starts", s.tune_starts, 1, 1000));
  s.iso_class = r.Text("iso_class", s.iso_class, {"A", "B", "C", "D", "E", "F", "G", "H"});
  s.iso_speed = r.Number("iso_speed", s.iso_speed, 0, 200, "m/s", true);
  s.mass_ratios = NumberList(r, "mass_ratios", s.mass_ratios, 0, 10);
  s.frequency_errors = NumberList(r, "frequency_errors", s.frequency_errors, -0.9, 5);
  s.reach_max_evals = r.Integer("reach_max_evals", s.reach_max_evals, 1, 1000000);
  s.reach_starts = static_cast<int>(r.Integer("reach_starts", s.reach_starts, 1, 1000));
  if (const toml::node* n = r.Node("reach_bump_height")) {
    s.reach_bump_height = NumberList(r, "reach_bump_height", s.reach_bump_height, 1e-6, 1.0);
    if (s.reach_bump_height.size() != 2 || !(s.reach_bump_height[0] < s.reach_bump_height[1]))
      r.Fail(*n, "reach_bump_height", "must be [lower, upper] with lower < upper (m)");
  }
  r.Finish();
  return s;
}

}  // namespace afcis
