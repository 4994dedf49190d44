// Study files (DESIGN.md "Study files"): TOML in, a validated SimulationConfig out.
//
// Every key is looked up in the registry (study_keys.h), which gives its type,
// unit and range; anything the registry does not know is an error that lists
// what is allowed. Errors are StudyError with the place, the key, the value and
// the rule:
//   studies/a.toml:12:8: controller.rate = -5: must be > 0 Hz
//   --set controller.rate=-5: must be > 0 Hz
// Order of interpretation: vehicle.preset first (the other vehicle and actuator
// keys override it), road.type before the other road keys, then the derived
// defaults of the keys the study leaves out (below), the relations between
// keys (Nyquist, bands, trace size) last.
//
// Derived defaults follow the study's own car and gains (study/design_rule.h):
//   controller.mass_estimate = vehicle.sprung_mass
//   shaper.frequency = sqrt(kp / ms) / (2 pi),  shaper.damping = kd / (2 sqrt(kp ms))
// (the closed-loop body mode that AFC leaves when M' = ms), or the linearised
// loop's body mode with shaper.design = "closed_loop". Study::config holds them
// evaluated at the study's own values; Study::derived_keys says which keys are
// derived, so that every point of a run evaluates them again at that point
// (engine/study_point.h). A variant is a study of its own and derives its own.
//
// Overrides ("--set key=value") are inserted into the parsed document before it
// is interpreted, so they are validated exactly like file values. The value is
// read as a TOML value (`v = <value>`); if that fails, or the key takes text and
// the value is not a TOML string, it is the bare text (`--set shaper.type=zvdd`,
// `--set study.name=2024`). Mode keys take the index of the [[shaper.modes]]
// entry: `--set shaper.modes.0.frequency=9.4`; an index equal to the number of
// entries appends one (set its type first: type is required).
#pragma once

#include <toml++/toml.h>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "study/design_rule.h"
#include "study/study_meta.h"
#include "objectives/metrics.h"
#include "sim/simulation_config.h"

namespace afcis {

// The sections this reader interprets, in the order of a resolved study.
inline constexpr std::array<std::string_view, 8> kStudySections{
    "study", "vehicle", "actuator", "controller", "shaper", "road", "simulation", "metrics"};
// Sections read by the layers that run compare, tune, sweep, fit, frequency and
// pareto studies: accepted here and kept, uninterpreted, in Study::document. Any
// other top-level name is an error.
inline constexpr std::array<std::string_view, 10> kDeferredSections{
    "variants", "compare", "reproduction", "objective", "constraints", "tune", "sweep", "fit",
    "frequency", "pareto"};

struct Study {
  StudyMeta meta;
  SimulationConfig config;
  PsdOptions psd;
  std::filesystem::path source;    // the study file (or the source name given to ParseStudy)
  std::filesystem::path base_dir;  // relative paths in the study (road.path) resolve here
  toml::table document;            // the parsed document after the overrides
  // Keys the study does not set whose default follows from other keys, with
  // how: "controller.mass_estimate" -> "derived from vehicle.sprung_mass".
  std::map<std::string, std::string> derived;
  DerivedKeys derived_keys;  // the same keys, for the design rule at a point
  // What the overrides changed beyond their own keys: the base road keys an
  // override of road.type dropped ("road.height = 0.05 dropped: ...").
  std::vector<std::string> notes;
};

// Reads `file`; relative paths in it resolve against its directory.
Study LoadStudy(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// `source_name` is used in messages and, if it is a valid study name, its stem
// is the default study.name (else "study").
Study ParseStudy(std::string_view toml_text, const std::string& source_name,
                 const std::filesystem::path& base_dir,
                 const std::vector<std::string>& overrides = {});

// The steps of ParseStudy after parsing, for callers that edit a document
// (e.g. a [[variants]] entry's overrides): insert one "key=value" override ...
// An override of road.type to another type drops the document's road keys that
// do not apply to the new type (the new type's defaults apply; road keys the
// overrides give for it are kept); the returned notes say which it dropped.
std::vector<std::string> ApplyOverride(toml::table& document, std::string_view key_equals_value);
// ... and interpret a whole document.
Study InterpretStudy(toml::table document, const std::string& source_name,
                     const std::filesystem::path& base_dir);

// "FILE:LINE:COL: path = value", or "--set path=value" for an override value:
// the start of a message about `node`, for the layers that read the deferred
// sections. `fallback` names the file for nodes without a source.
std::string NodeSubject(const toml::node& node, std::string_view path,
                        std::string_view fallback = "<study>");


}  // namespace afcis
