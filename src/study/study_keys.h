// The registry of study keys: one table that is the single source of truth for
// every key's unit, valid range, documentation, how it is parsed and where its
// value lives. The study reader, `afcis validate`, the resolved study.toml and the
// tuners' access by path ("controller.kp") all read this table.
//
// Paths are "section.key". Two families are special:
//  - road keys other than road.type apply to one road type each; road.height
//    (bump and step) and road.start (bump, step and sine) have one entry per
//    type, so a path resolves by the road type of the configuration;
//  - the keys of the extra shaper modes ([[shaper.modes]]) are listed as
//    "shaper.modes.N.type" etc. and addressed with the 0-based index in place of
//    N: "shaper.modes.0.frequency" is the first extra mode's design frequency.
// Relations between keys (Nyquist, band order, trace size) are checked by
// FindKeyConflict once every key is set.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "study/study_meta.h"
#include "base/number_text.h"
#include "objectives/metrics.h"
#include "sim/simulation_config.h"

namespace afcis {

enum class KeyKind {
  kReal,     // double; a TOML integer is accepted
  kInteger,  // integral (TOML integer); bounds inclusive
  kString,   // free text, optionally restricted by a rule
  kEnum,     // one of `choices`
};

// Where a key's value lives; study.* keys write `meta`, metrics.* keys `psd`,
// all others `config`. `mode` is N for the shaper.modes.N.* keys.
struct KeyRef {
  StudyMeta* meta = nullptr;
  SimulationConfig* config = nullptr;
  PsdOptions* psd = nullptr;
  std::size_t mode = 0;
};
struct KeyView {
  const StudyMeta* meta = nullptr;
  const SimulationConfig* config = nullptr;
  const PsdOptions* psd = nullptr;
  std::size_t mode = 0;
};

struct KeySpec {
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  std::string_view path = {};  // "controller.kp"; "shaper.modes.N.type" for mode keys
  KeyKind kind = KeyKind::kReal;
  std::string_view unit = {};  // SI unit; "-" dimensionless; empty for text
  std::string_view doc = {};   // one line
  // Numeric range: lower/upper bound, each inclusive unless *_open.
  double lower = -kInf;
  double upper = kInf;
  bool lower_open = false;
  bool upper_open = false;
  std::span<const std::string_view> choices = {};  // kEnum: allowed names
  std::string_view text_rule = {};                 // kString: "must be <text_rule>"
  bool (*text_ok)(std::string_view) = nullptr;     // kString: nullptr accepts anything
  std::optional<RoadType> road_type = {};          // road keys except road.type
  // Accessors, called only with a value that passed the checks: numbers for
  // kReal/kInteger (integers exactly as double), names or text for kEnum/kString.
  double (*get_number)(const KeyView&) = nullptr;
  void (*set_number)(const KeyRef&, double) = nullptr;
  std::string (*get_text)(const KeyView&) = nullptr;
  void (*set_text)(const KeyRef&, std::string_view) = nullptr;

  bool Numeric() const { return kind == KeyKind::kReal || kind == KeyKind::kInteger; }
  bool Indexed() const;              // a shaper.modes.N.* key
  std::string_view Section() const;  // "controller"
  std::string_view Name() const;     // "kp": the last component
  // "(0, 1e6]", "[1, 1000]", "\"rk4\" | \"cvode\"", the text rule, or "any text".
  std::string RangeText() const;
  // Why a number is not acceptable ("must be > 0 Hz", "must be an integer"),
  // or nullopt.
  std::optional<std::string> CheckNumber(double value) const;
  // Why a text is not acceptable ("must be one of ...", "must be 1-64 ..."), or nullopt.
  std::optional<std::string> CheckText(std::string_view text) const;
};

std::span<const KeySpec> StudyKeys();

// The entry for `path` ("shaper.modes.3.frequency" finds "shaper.modes.N.frequency");
// for a road key with several entries, the first. nullptr if there is none.
const KeySpec* FindKey(std::string_view path);
// The entry for `path` that applies to a road of `type`; nullptr if none does
// (for non-road keys the same as FindKey).
const KeySpec* FindKey(std::string_view path, RoadType type);
// N of "shaper.modes.N.key"; nullopt for every other path.
std::optional<std::size_t> ModeIndex(std::string_view path);
// The keys of a section, in table order; for "road" only road.type and the keys
// of `road_type`. The shaper.modes.N.* keys are not part of "shaper".
std::vector<const KeySpec*> SectionKeys(std::string_view section,
                                        std::optional<RoadType> road_type = std::nullopt);
// "a, b, c": the names of SectionKeys, for messages.
std::string KeyNameList(std::string_view section, std::optional<RoadType> road_type = std::nullopt);

// Access by path to the values in a SimulationConfig, for tuners and sweeps
// (study.* and metrics.* keys are not in it and are refused). Road keys resolve
// by config.road.type; shaper.modes.N needs N < config.shaper.extra_modes.size().
// SetNumber checks the key's range (integers must be integral) and throws
// StudyError "controller.rate = -5: must be > 0 Hz"; it does not check relations
// between keys (FindKeyConflict does).
double GetNumber(const SimulationConfig& config, std::string_view path);
void SetNumber(SimulationConfig& config, std::string_view path, double value);
// The same for kEnum and kString keys: the name ("zvdd") or the text.
std::string GetText(const SimulationConfig& config, std::string_view path);
void SetText(SimulationConfig& config, std::string_view path, std::string_view text);

// A violated relation between two keys, e.g. a shaper frequency at or above
// the Nyquist frequency controller.rate / 2.
struct KeyConflict {
  std::string key;          // the key the message is about: "shaper.modes.0.frequency"
  std::string other_key;    // the key it conflicts with: "controller.rate"
  double value = 0.0;       // the value of `key`
  std::string requirement;  // "must be < controller.rate / 2 = 500 Hz (Nyquist limit)"
};

inline constexpr long long kMaxTraceRows = 50'000'000;  // about 5.6 GB at 14 doubles a row

// The first violated relation, checked in this order: an online mass
// estimator's keys (controller.mass_estimator, estimator_*, nn_*) away from
// their defaults with a controller.type other than pd_afc, and theta_0 =
// controller.mass_estimate = 0 with an estimator; every shaper mode's
// frequency < rate / 2 (modes of type "none" are exempt: they do not use it);
// iso8608 band_high > band_low; metrics psd_band_high > psd_band_low and
// <= rate / 2; duration * rate + 1 <= kMaxTraceRows; duration * rate within a
// relative 1e-9 of a whole number N >= 1 of sample periods.
std::optional<KeyConflict> FindKeyConflict(const SimulationConfig& config, const PsdOptions& psd);

}  // namespace afcis
