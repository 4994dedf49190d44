#include "study/study_keys.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <type_traits>

#include "study/study_error.h"

namespace afcis {
namespace {

// Enum names, in the order of the enum's enumerators (study_file_test checks
// them against the kernel's *Name functions).
constexpr std::array<std::string_view, 7> kStudyKindNames{"simulate", "compare", "tune", "sweep",
                                                          "fit",      "frequency", "pareto"};
constexpr std::array<std::string_view, 2> kPresetNames{"zain2008", "lin1997"};
constexpr std::array<std::string_view, 2> kTyreContactNames{"bilateral", "unilateral"};
constexpr std::array<std::string_view, 3> kControllerTypeNames{"passive", "pd", "pd_afc"};
constexpr std::array<std::string_view, 2> kReferenceNames{"road", "zero"};
constexpr std::array<std::string_view, 3> kMassEstimatorNames{"fixed", "rls", "nn"};
constexpr std::array<std::string_view, 6> kShaperTypeNames{"none", "zv",   "zvd",
                                                           "zvdd", "zvdn", "ei"};
constexpr std::array<std::string_view, 5> kRoadTypeNames{"bump", "step", "sine", "iso8608", "csv"};
constexpr std::array<std::string_view, 8> kRoadClassNames{"A", "B", "C", "D", "E", "F", "G", "H"};
constexpr std::array<std::string_view, 2> kIntegratorNames{"rk4", "cvode"};
constexpr std::array<std::string_view, 2> kShaperDesignNames{"fixed", "closed_loop"};

constexpr std::array<std::string_view, kTraceColumns> TraceColumnNames() {
  std::array<std::string_view, kTraceColumns> names{};
  for (int c = 0; c < kTraceColumns; ++c) names[c] = kTraceSchema<double>[c].name;
  return names;
}
constexpr std::array<std::string_view, kTraceColumns> kTraceColumnNames = TraceColumnNames();
// metrics.psd_signal: every trace column but time_s.
constexpr std::span<const std::string_view> kPsdSignalNames(kTraceColumnNames.data() + 1,
                                                            kTraceColumns - 1);

constexpr double kMaxSeed = 9007199254740992.0;  // 2^53: every seed exact as a double

template <typename Names>
std::size_t IndexOf(const Names& names, std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  return 0;  // unreachable: set_text is called with a checked name
}

bool ValidStudyName(std::string_view s) {
  if (s.empty() || s.size() > 64 || s.front() == '.') return false;
  for (char c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

bool NonEmpty(std::string_view s) { return !s.empty(); }

void ApplyPreset(const KeyRef& t, std::string_view name) {
  const Preset preset = *PresetFromName(name);
  t.config->preset = preset;
  t.config->vehicle = VehiclePreset(preset);
  t.config->actuator = ActuatorPreset(preset);
}

// The table reads best one key per block: not reformatted.
// clang-format off
// Accessor pairs for the table: `owner` is meta, config or psd of KeyRef/KeyView.
#define AFCIS_NUMBER(owner, field)                                                  \
  .get_number = [](const KeyView& t) { return static_cast<double>(t.owner->field); }, \
  .set_number = [](const KeyRef& t, double v) {                                     \
    t.owner->field = static_cast<std::remove_cvref_t<decltype(t.owner->field)>>(v); \
  }
#define AFCIS_CHOICE(owner, field, names)                                          \
  .get_text = [](const KeyView& t) {                                               \
    return std::string(names[static_cast<std::size_t>(t.owner->field)]);          \
  },                                                                               \
  .set_text = [](const KeyRef& t, std::string_view s) {                            \
    using Enum = std::remove_cvref_t<decltype(t.owner->field)>;                    \
    t.owner->field = static_cast<Enum>(IndexOf(names, s));                         \
  }
#define AFCIS_TEXT(owner, field)                                                        \
  .get_text = [](const KeyView& t) { return std::string(t.owner->field); },              \
  .set_text = [](const KeyRef& t, std::string_view s) { t.owner->field = std::string(s); }

// The five keys of a shaper mode: the primary one (prefix "shaper.", `mode`
// shaper.primary) and the extra ones (prefix "shaper.modes.N.").
#define AFCIS_SHAPER_KEYS(prefix, mode)                                                      \
  {.path = prefix "type", .kind = KeyKind::kEnum,                                            \
   .doc = "impulse sequence: none, zv (2 impulses), zvd (3), zvdd (4), zvdn (order + 1), ei", \
   .choices = kShaperTypeNames, AFCIS_CHOICE(config, mode.type, kShaperTypeNames)},           \
  {.path = prefix "frequency", .unit = "Hz", .doc = "design frequency of the mode",          \
   .lower = 0, .upper = 1e4, .lower_open = true, AFCIS_NUMBER(config, mode.frequency)},       \
  {.path = prefix "damping", .unit = "-", .doc = "design damping ratio of the mode",         \
   .lower = 0, .upper = 1, .upper_open = true, AFCIS_NUMBER(config, mode.damping)},           \
  {.path = prefix "order", .kind = KeyKind::kInteger, .unit = "-",                           \
   .doc = "zvdn order n: n + 1 impulses", .lower = 1, .upper = 10,                            \
   AFCIS_NUMBER(config, mode.order)},                                                         \
  {.path = prefix "tolerance", .unit = "-", .doc = "ei vibration tolerance V",               \
   .lower = 0, .upper = 1, .lower_open = true, .upper_open = true,                            \
   AFCIS_NUMBER(config, mode.tolerance)}

const KeySpec kKeys[] = {
    // [study]
    {.path = "study.name", .kind = KeyKind::kString,
     .doc = "names the results directory results/<name>/",
     .text_rule = "1-64 characters of [A-Za-z0-9_.-], not starting with '.'",
     .text_ok = ValidStudyName, AFCIS_TEXT(meta, name)},
    {.path = "study.kind", .kind = KeyKind::kEnum,
     .doc = "what `afcis run` does: one simulation, [[variants]], [tune], [sweep], [fit], "
            "[frequency] (response and closed-loop modes) or [pareto] (a front of 2-3 objectives)",
     .choices = kStudyKindNames, AFCIS_CHOICE(meta, kind, kStudyKindNames)},
    {.path = "study.description", .kind = KeyKind::kString, .doc = "free text for the report",
     AFCIS_TEXT(meta, description)},

    // [vehicle]; the preset is applied first, every other vehicle and actuator key overrides it.
    {.path = "vehicle.preset", .kind = KeyKind::kEnum,
     .doc = "parameter set (docs/model.md section 1), applied first: the other vehicle and actuator keys "
            "override it",
     .choices = kPresetNames,
     .get_text = [](const KeyView& t) { return std::string(PresetName(t.config->preset)); },
     .set_text = ApplyPreset},
    {.path = "vehicle.sprung_mass", .unit = "kg", .doc = "ms, body mass", .lower = 0,
     .upper = 1e5, .lower_open = true, AFCIS_NUMBER(config, vehicle.sprung_mass)},
    {.path = "vehicle.unsprung_mass", .unit = "kg", .doc = "mu, wheel mass", .lower = 0,
     .upper = 1e4, .lower_open = true, AFCIS_NUMBER(config, vehicle.unsprung_mass)},
    {.path = "vehicle.spring_stiffness", .unit = "N/m", .doc = "ks, suspension spring",
     .lower = 0, .upper = 1e8, .lower_open = true, AFCIS_NUMBER(config, vehicle.spring_stiffness)},
    {.path = "vehicle.damping", .unit = "N s/m", .doc = "bs, suspension damper", .lower = 0,
     .upper = 1e6, AFCIS_NUMBER(config, vehicle.damping)},
    {.path = "vehicle.tyre_stiffness", .unit = "N/m", .doc = "kt, tyre spring", .lower = 0,
     .upper = 1e9, .lower_open = true, AFCIS_NUMBER(config, vehicle.tyre_stiffness)},
    {.path = "vehicle.tyre_contact", .kind = KeyKind::kEnum,
     .doc = "bilateral: the tyre never leaves the road; unilateral: the tyre force never pulls",
     .choices = kTyreContactNames, AFCIS_CHOICE(config, vehicle.tyre_contact, kTyreContactNames)},
    {.path = "vehicle.deflection_limit", .unit = "m",
     .doc = "suspension travel limit of the deflection metrics", .lower = 0, .upper = 1,
     .lower_open = true, AFCIS_NUMBER(config, vehicle.deflection_limit)},

    // [actuator]
    {.path = "actuator.alpha", .unit = "N/m^5", .doc = "4 beta_e / Vt", .lower = 0, .upper = 1e16,
     .lower_open = true, AFCIS_NUMBER(config, actuator.alpha)},
    {.path = "actuator.beta", .unit = "1/s", .doc = "leakage, alpha Ctm", .lower = 0, .upper = 1e6,
     AFCIS_NUMBER(config, actuator.beta)},
    {.path = "actuator.gamma", .unit = "N/(m^(5/2) kg^(1/2))", .doc = "alpha Cd w / sqrt(rho)",
     .lower = 0, .upper = 1e13, .lower_open = true, AFCIS_NUMBER(config, actuator.gamma)},
    {.path = "actuator.supply_pressure", .unit = "Pa", .doc = "Ps, supply pressure", .lower = 0,
     .upper = 1e9, .lower_open = true, AFCIS_NUMBER(config, actuator.supply_pressure)},
    {.path = "actuator.area", .unit = "m^2", .doc = "A, piston area", .lower = 0, .upper = 1,
     .lower_open = true, AFCIS_NUMBER(config, actuator.area)},
    {.path = "actuator.valve_gain", .unit = "m/A", .doc = "kv, spool travel per ampere",
     .lower = 0, .upper = 1e3, .lower_open = true, AFCIS_NUMBER(config, actuator.valve_gain)},
    {.path = "actuator.valve_time_constant", .unit = "s", .doc = "tau, spool valve lag",
     .lower = 0, .upper = 10, .lower_open = true,
     AFCIS_NUMBER(config, actuator.valve_time_constant)},
    {.path = "actuator.current_limit", .unit = "A", .doc = "valve current saturation",
     .lower = 0, .upper = 1e3, .lower_open = true, AFCIS_NUMBER(config, actuator.current_limit)},

    // [controller]
    {.path = "controller.type", .kind = KeyKind::kEnum,
     .doc = "passive: no actuator; pd: F_cmd = F_pd; pd_afc: F_cmd = F_pd + Q' (AFC)",
     .choices = kControllerTypeNames, AFCIS_CHOICE(config, controller.type, kControllerTypeNames)},
    {.path = "controller.rate", .unit = "Hz", .doc = "sampling rate, zero-order hold",
     .lower = 0, .upper = 1e6, .lower_open = true, AFCIS_NUMBER(config, controller.rate)},
    {.path = "controller.kp", .unit = "N/m", .doc = "PD proportional gain", .lower = 0,
     .upper = 1e9, AFCIS_NUMBER(config, controller.kp)},
    {.path = "controller.kd", .unit = "N s/m", .doc = "PD derivative gain", .lower = 0,
     .upper = 1e8, AFCIS_NUMBER(config, controller.kd)},
    {.path = "controller.mass_estimate", .unit = "kg", .doc = "M', the AFC estimated mass (default: vehicle.sprung_mass)",
     .lower = 0, .upper = 1e5, AFCIS_NUMBER(config, controller.mass_estimate)},
    {.path = "controller.mass_estimator", .kind = KeyKind::kEnum,
     .doc = "M' online (pd_afc only): fixed keeps mass_estimate; rls (recursive least squares) "
            "and nn (perceptron) start from it and follow the body's force balance",
     .choices = kMassEstimatorNames,
     AFCIS_CHOICE(config, controller.estimator.type, kMassEstimatorNames)},
    {.path = "controller.estimator_forgetting", .unit = "-",
     .doc = "rls forgetting factor lambda (1: no forgetting)", .lower = 0, .upper = 1,
     .lower_open = true, AFCIS_NUMBER(config, controller.estimator.forgetting)},
    {.path = "controller.estimator_p0", .unit = "s^4/m^2", .doc = "rls initial covariance P_0",
     .lower = 0, .upper = 1e12, .lower_open = true, AFCIS_NUMBER(config, controller.estimator.p0)},
    {.path = "controller.nn_hidden", .kind = KeyKind::kInteger, .unit = "-",
     .doc = "nn hidden tanh units H", .lower = 1, .upper = kMaxHidden,
     AFCIS_NUMBER(config, controller.estimator.hidden)},
    {.path = "controller.nn_rate", .unit = "-", .doc = "nn learning rate eta", .lower = 0,
     .upper = 1e3, .lower_open = true, AFCIS_NUMBER(config, controller.estimator.rate)},
    {.path = "controller.force_gain", .unit = "A/N", .doc = "kf, inner force loop gain",
     .lower = 0, .upper = 1, AFCIS_NUMBER(config, controller.force_gain)},
    {.path = "controller.reference", .kind = KeyKind::kEnum,
     .doc = "road: the body follows the (shaped) road profile; zero: hold the body still",
     .choices = kReferenceNames, AFCIS_CHOICE(config, controller.reference, kReferenceNames)},
    {.path = "controller.acc_noise_std", .unit = "m/s^2",
     .doc = "Gaussian noise on the measured body acceleration; 0 disables", .lower = 0,
     .upper = 1e3, AFCIS_NUMBER(config, controller.sensor.acc_noise_std)},
    {.path = "controller.force_noise_std", .unit = "N",
     .doc = "Gaussian noise on the measured actuator force; 0 disables", .lower = 0,
     .upper = 1e6, AFCIS_NUMBER(config, controller.sensor.force_noise_std)},
    {.path = "controller.filter_time_constant", .unit = "s",
     .doc = "first-order low-pass on the measurements; 0 disables", .lower = 0, .upper = 10,
     AFCIS_NUMBER(config, controller.sensor.filter_time_constant)},
    {.path = "controller.noise_seed", .kind = KeyKind::kInteger, .unit = "-",
     .doc = "seed of the sensor noise generator", .lower = 0, .upper = kMaxSeed,
     AFCIS_NUMBER(config, controller.sensor.seed)},

    // [shaper] (the primary mode) and [[shaper.modes]] (extra modes, convolved with it)
    AFCIS_SHAPER_KEYS("shaper.", shaper.primary),
    {.path = "shaper.design", .kind = KeyKind::kEnum,
     .doc = "fixed: frequency and damping as given; closed_loop: both set to the dominant body "
            "mode of the linearised closed loop (the values given are replaced)",
     .choices = kShaperDesignNames, AFCIS_CHOICE(config, shaper.design, kShaperDesignNames)},
    AFCIS_SHAPER_KEYS("shaper.modes.N.", shaper.extra_modes[t.mode]),

    // [road]: road.type, then the keys of each type
    {.path = "road.type", .kind = KeyKind::kEnum,
     .doc = "road profile (docs/model.md section 4); the other [road] keys depend on it",
     .choices = kRoadTypeNames, AFCIS_CHOICE(config, road.type, kRoadTypeNames)},
    {.path = "road.height", .unit = "m", .doc = "bump height h", .lower = 0, .upper = 1,
     .lower_open = true, .road_type = RoadType::kBump, AFCIS_NUMBER(config, road.bump.height)},
    {.path = "road.start", .unit = "s", .doc = "time the bump begins, t0", .lower = 0,
     .upper = 1e6, .road_type = RoadType::kBump, AFCIS_NUMBER(config, road.bump.start)},
    {.path = "road.length", .unit = "s", .doc = "duration of the bump, L", .lower = 0,
     .upper = 1e3, .lower_open = true, .road_type = RoadType::kBump,
     AFCIS_NUMBER(config, road.bump.length)},
    {.path = "road.height", .unit = "m", .doc = "step height h (negative: a drop)", .lower = -1,
     .upper = 1, .road_type = RoadType::kStep, AFCIS_NUMBER(config, road.step.height)},
    {.path = "road.start", .unit = "s", .doc = "time the step begins, t0", .lower = 0,
     .upper = 1e6, .road_type = RoadType::kStep, AFCIS_NUMBER(config, road.step.start)},
    {.path = "road.rise", .unit = "s", .doc = "rise time of the half-cosine step", .lower = 0,
     .upper = 1e3, .lower_open = true, .road_type = RoadType::kStep,
     AFCIS_NUMBER(config, road.step.rise)},
    {.path = "road.amplitude", .unit = "m", .doc = "sine amplitude a", .lower = 0, .upper = 1,
     .road_type = RoadType::kSine, AFCIS_NUMBER(config, road.sine.amplitude)},
    {.path = "road.frequency", .unit = "Hz", .doc = "sine frequency f", .lower = 0, .upper = 1e4,
     .lower_open = true, .road_type = RoadType::kSine, AFCIS_NUMBER(config, road.sine.frequency)},
    {.path = "road.start", .unit = "s", .doc = "time the sine begins, t0", .lower = 0,
     .upper = 1e6, .road_type = RoadType::kSine, AFCIS_NUMBER(config, road.sine.start)},
    {.path = "road.class", .kind = KeyKind::kEnum, .doc = "ISO 8608 roughness class",
     .choices = kRoadClassNames, .road_type = RoadType::kIso8608,
     .get_text = [](const KeyView& t) { return std::string(1, t.config->road.iso8608.road_class); },
     .set_text = [](const KeyRef& t, std::string_view s) {
       t.config->road.iso8608.road_class = s.front();
     }},
    {.path = "road.speed", .unit = "m/s", .doc = "vehicle speed v", .lower = 0, .upper = 200,
     .lower_open = true, .road_type = RoadType::kIso8608,
     AFCIS_NUMBER(config, road.iso8608.speed)},
    {.path = "road.band_low", .unit = "cycle/m", .doc = "lowest spatial frequency", .lower = 0,
     .upper = 100, .lower_open = true, .road_type = RoadType::kIso8608,
     AFCIS_NUMBER(config, road.iso8608.band_low)},
    {.path = "road.band_high", .unit = "cycle/m", .doc = "highest spatial frequency", .lower = 0,
     .upper = 100, .lower_open = true, .road_type = RoadType::kIso8608,
     AFCIS_NUMBER(config, road.iso8608.band_high)},
    {.path = "road.count", .kind = KeyKind::kInteger, .unit = "-", .doc = "number of sinusoids",
     .lower = 1, .upper = 100000, .road_type = RoadType::kIso8608,
     AFCIS_NUMBER(config, road.iso8608.count)},
    {.path = "road.seed", .kind = KeyKind::kInteger, .unit = "-",
     .doc = "seed of the phase generator", .lower = 0, .upper = kMaxSeed,
     .road_type = RoadType::kIso8608, AFCIS_NUMBER(config, road.iso8608.seed)},
    {.path = "road.fade_in", .unit = "s",
     .doc = "raised-cosine fade-in from rest, w = (1 - cos(pi t / T))/2 for t < T; 0 disables",
     .lower = 0, .upper = 1e5, .road_type = RoadType::kIso8608,
     AFCIS_NUMBER(config, road.iso8608.fade_in)},
    {.path = "road.path", .kind = KeyKind::kString,
     .doc = "CSV with a time column (time_s or time, s) and a height column (height_m, height "
            "or road_m, m), relative to the study file's directory",
     .text_rule = "a non-empty file path", .text_ok = NonEmpty, .road_type = RoadType::kCsv,
     AFCIS_TEXT(config, road.csv.path)},

    // [simulation]
    {.path = "simulation.duration", .unit = "s",
     .doc = "simulated time; duration * rate samples after t = 0", .lower = 0, .upper = 1e5,
     .lower_open = true, AFCIS_NUMBER(config, simulation.duration)},
    {.path = "simulation.integrator", .kind = KeyKind::kEnum,
     .doc = "rk4: fixed-step Runge-Kutta; cvode: SUNDIALS BDF", .choices = kIntegratorNames,
     AFCIS_CHOICE(config, simulation.integrator, kIntegratorNames)},
    {.path = "simulation.substeps", .kind = KeyKind::kInteger, .unit = "-",
     .doc = "RK4 steps per control period", .lower = 1, .upper = 1000,
     AFCIS_NUMBER(config, simulation.substeps)},
    {.path = "simulation.rtol", .unit = "-", .doc = "CVODE relative tolerance", .lower = 0,
     .upper = 1e-2, .lower_open = true, AFCIS_NUMBER(config, simulation.rtol)},

    // [metrics]
    {.path = "metrics.psd_signal", .kind = KeyKind::kEnum,
     .doc = "trace column whose Welch PSD gives mode_psd_db", .choices = kPsdSignalNames,
     .get_text = [](const KeyView& t) {
       return std::string(TraceColumnName(t.psd->column));
     },
     .set_text = [](const KeyRef& t, std::string_view s) {
       t.psd->column = *FindTraceColumn(s);
     }},
    {.path = "metrics.psd_band_low", .unit = "Hz", .doc = "lower edge of the mode_psd_db band",
     .lower = 0, .upper = 1e4, AFCIS_NUMBER(psd, band_low)},
    {.path = "metrics.psd_band_high", .unit = "Hz", .doc = "upper edge of the mode_psd_db band",
     .lower = 0, .upper = 1e4, .lower_open = true, AFCIS_NUMBER(psd, band_high)},
};

#undef AFCIS_SHAPER_KEYS
#undef AFCIS_TEXT
#undef AFCIS_CHOICE
#undef AFCIS_NUMBER
// clang-format on

constexpr std::string_view kModePrefix = "shaper.modes.";
constexpr std::string_view kModePattern = "shaper.modes.N.";

// "shaper.modes.3.frequency" -> (3, "frequency").
std::optional<std::pair<std::size_t, std::string_view>> SplitModePath(std::string_view path) {
  if (!path.starts_with(kModePrefix)) return std::nullopt;
  std::string_view rest = path.substr(kModePrefix.size());
  const std::size_t dot = rest.find('.');
  if (dot == 0 || dot == std::string_view::npos || dot > 6) return std::nullopt;
  std::size_t index = 0;
  const auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + dot, index);
  if (ec != std::errc() || ptr != rest.data() + dot) return std::nullopt;
  if (dot > 1 && rest.front() == '0') return std::nullopt;  // no leading zeros
  return std::pair{index, rest.substr(dot + 1)};
}

bool Matches(const KeySpec& spec, std::string_view path) {
  if (spec.Indexed()) {
    const auto split = SplitModePath(path);
    return split && spec.path.substr(kModePattern.size()) == split->second;
  }
  return spec.path == path;
}

std::string UnitSuffix(std::string_view unit) {
  std::string suffix;
  if (unit.empty() || unit == "-") return suffix;
  suffix += ' ';
  suffix += unit;
  return suffix;
}

std::string QuotedList(std::span<const std::string_view> names, std::string_view separator) {
  std::string out;
  for (std::string_view name : names) {
    if (!out.empty()) out += separator;
    out += '"';
    out += name;
    out += '"';
  }
  return out;
}

// The entry for `path` in a SimulationConfig, with the mode index; throws
// StudyError when the path is not a key of the configuration.
std::pair<const KeySpec*, std::size_t> ConfigKey(const SimulationConfig& config,
                                                 std::string_view path) {
  const std::string p(path);
  const KeySpec* spec = FindKey(path, config.road.type);
  if (spec == nullptr) {
    if (FindKey(path) != nullptr)
      throw StudyError(p + ": does not apply to road.type = \"" + RoadTypeName(config.road.type) +
                       "\"; its keys are " + KeyNameList("road", config.road.type));
    throw StudyError(p + ": no such key; see `afcis validate` for the keys");
  }
  if (spec->Section() == "study" || spec->Section() == "metrics")
    throw StudyError(p + ": not part of the simulation configuration");
  std::size_t mode = 0;
  if (spec->Indexed()) {
    mode = *ModeIndex(path);
    const std::size_t n = config.shaper.extra_modes.size();
    if (mode >= n)
      throw StudyError(p + ": no such shaper mode; the configuration has " + std::to_string(n) +
                       " extra mode" + (n == 1 ? "" : "s") + " ([[shaper.modes]])");
  }
  return {spec, mode};
}

// The estimator's keys set to other than their defaults on a controller that has
// no AFC loop to use them; an estimator with theta_0 = 0 (its clamp and scaling
// divide by it).
std::optional<KeyConflict> EstimatorConflict(const ControllerParams& c) {
  const MassEstimatorParams& e = c.estimator;
  if (c.type != ControllerType::kPdAfc) {
    const MassEstimatorParams d;
    const std::string type(kControllerTypeNames[static_cast<std::size_t>(c.type)]);
    const std::string requirement = "applies to controller.type = \"pd_afc\" only, not to \"" +
                                    type + "\" (no AFC loop uses M'): remove it";
    const std::pair<const char*, double> keys[] = {
        {"controller.mass_estimator", static_cast<double>(e.type)},
        {"controller.estimator_forgetting", e.forgetting},
        {"controller.estimator_p0", e.p0},
        {"controller.nn_hidden", e.hidden},
        {"controller.nn_rate", e.rate}};
    const double defaults[] = {static_cast<double>(d.type), d.forgetting, d.p0,
                               static_cast<double>(d.hidden), d.rate};
    for (std::size_t i = 0; i < std::size(keys); ++i)
      if (keys[i].second != defaults[i])
        return KeyConflict{keys[i].first, "controller.type", keys[i].second, requirement};
    return std::nullopt;
  }
  if (e.type != MassEstimatorType::kFixed && !(c.mass_estimate > 0))
    return KeyConflict{"controller.mass_estimate", "controller.mass_estimator", c.mass_estimate,
                       "must be > 0 kg with controller.mass_estimator = \"" +
                           std::string(kMassEstimatorNames[static_cast<std::size_t>(e.type)]) +
                           "\" (theta_0, the estimate's start and the centre of its range)"};
  return std::nullopt;
}

}  // namespace

bool KeySpec::Indexed() const { return path.starts_with(kModePattern); }

std::string_view KeySpec::Section() const { return path.substr(0, path.find('.')); }

std::string_view KeySpec::Name() const { return path.substr(path.rfind('.') + 1); }

std::string KeySpec::RangeText() const {
  switch (kind) {
    case KeyKind::kReal:
    case KeyKind::kInteger:
      return std::string(lower_open ? "(" : "[") + FormatNumber(lower) + ", " +
             FormatNumber(upper) + (upper_open ? ")" : "]");
    case KeyKind::kEnum:
      return QuotedList(choices, " | ");
    case KeyKind::kString:
      return text_rule.empty() ? "any text" : std::string(text_rule);
  }
  return {};
}

std::optional<std::string> KeySpec::CheckNumber(double value) const {
  if (!Numeric()) return "must be " + RangeText() + ", not a number";
  if (std::isnan(value)) return "must be a number, not NaN";
  if (kind == KeyKind::kInteger && std::isfinite(value) && value != std::floor(value))
    return "must be an integer";
  const std::string unit = UnitSuffix(this->unit);
  if (lower_open ? !(value > lower) : !(value >= lower))
    return std::string("must be ") + (lower_open ? "> " : ">= ") + FormatNumber(lower) + unit;
  if (upper_open ? !(value < upper) : !(value <= upper))
    return std::string("must be ") + (upper_open ? "< " : "<= ") + FormatNumber(upper) + unit;
  return std::nullopt;
}

std::optional<std::string> KeySpec::CheckText(std::string_view text) const {
  if (kind == KeyKind::kEnum) {
    for (std::string_view choice : choices)
      if (choice == text) return std::nullopt;
    return "must be one of " + QuotedList(choices, ", ");
  }
  if (kind == KeyKind::kString) {
    if (text_ok != nullptr && !text_ok(text)) return "must be " + std::string(text_rule);
    return std::nullopt;
  }
  return "must be a number" + UnitSuffix(unit) + " in " + RangeText();
}

std::span<const KeySpec> StudyKeys() { return kKeys; }

const KeySpec* FindKey(std::string_view path) {
  for (const KeySpec& spec : kKeys)
    if (Matches(spec, path)) return &spec;
  return nullptr;
}

const KeySpec* FindKey(std::string_view path, RoadType type) {
  for (const KeySpec& spec : kKeys)
    if (Matches(spec, path) && (!spec.road_type || *spec.road_type == type)) return &spec;
  return nullptr;
}

std::optional<std::size_t> ModeIndex(std::string_view path) {
  const auto split = SplitModePath(path);
  if (!split) return std::nullopt;
  return split->first;
}

std::vector<const KeySpec*> SectionKeys(std::string_view section,
                                        std::optional<RoadType> road_type) {
  std::vector<const KeySpec*> keys;
  for (const KeySpec& spec : kKeys) {
    if (spec.Section() != section || spec.Indexed()) continue;
    if (spec.road_type && road_type && *spec.road_type != *road_type) continue;
    keys.push_back(&spec);
  }
  return keys;
}

std::string KeyNameList(std::string_view section, std::optional<RoadType> road_type) {
  std::string out;
  std::vector<std::string_view> seen;
  for (const KeySpec* spec : SectionKeys(section, road_type)) {
    if (std::find(seen.begin(), seen.end(), spec->Name()) != seen.end()) continue;
    seen.push_back(spec->Name());
    out += (out.empty() ? "" : ", ") + std::string(spec->Name());
  }
  return out;
}

double GetNumber(const SimulationConfig& config, std::string_view path) {
  const auto [spec, mode] = ConfigKey(config, path);
  if (!spec->Numeric())
    throw StudyError(std::string(path) + ": not a numeric key (" + spec->RangeText() +
                     "); use GetText");
  return spec->get_number(KeyView{.config = &config, .mode = mode});
}

void SetNumber(SimulationConfig& config, std::string_view path, double value) {
  const auto [spec, mode] = ConfigKey(config, path);
  if (const auto why = spec->CheckNumber(value))
    throw StudyError(std::string(path) + " = " + FormatNumber(value) + ": " + *why);
  spec->set_number(KeyRef{.config = &config, .mode = mode}, value);
}

std::string GetText(const SimulationConfig& config, std::string_view path) {
  const auto [spec, mode] = ConfigKey(config, path);
  if (spec->Numeric())
    throw StudyError(std::string(path) + ": a numeric key (" + spec->RangeText() +
                     "); use GetNumber");
  return spec->get_text(KeyView{.config = &config, .mode = mode});
}

void SetText(SimulationConfig& config, std::string_view path, std::string_view text) {
  const auto [spec, mode] = ConfigKey(config, path);
  if (const auto why = spec->CheckText(text))
    throw StudyError(std::string(path) + " = \"" + std::string(text) + "\": " + *why);
  spec->set_text(KeyRef{.config = &config, .mode = mode}, text);
}

std::optional<KeyConflict> FindKeyConflict(const SimulationConfig& config, const PsdOptions& psd) {
  const double rate = config.controller.rate;
  const double nyquist = 0.5 * rate;
  const std::string at_rate = "controller.rate = " + FormatNumber(rate) + " Hz";
  const std::string nyquist_text = "must be < controller.rate / 2 = " + FormatNumber(nyquist) +
                                   " Hz (the Nyquist frequency at " + at_rate + ")";

  if (auto c = EstimatorConflict(config.controller)) return c;

  auto mode_conflict = [&](const ShaperMode& mode, std::string key) -> std::optional<KeyConflict> {
    if (mode.type == ShaperType::kNone || mode.frequency < nyquist) return std::nullopt;
    return KeyConflict{std::move(key), "controller.rate", mode.frequency, nyquist_text};
  };
  if (auto c = mode_conflict(config.shaper.primary, "shaper.frequency")) return c;
  for (std::size_t i = 0; i < config.shaper.extra_modes.size(); ++i)
    if (auto c = mode_conflict(config.shaper.extra_modes[i],
                               "shaper.modes." + std::to_string(i) + ".frequency"))
      return c;

  const Iso8608Params& iso = config.road.iso8608;
  if (config.road.type == RoadType::kIso8608 && !(iso.band_high > iso.band_low))
    return KeyConflict{"road.band_high", "road.band_low", iso.band_high,
                       "must be > road.band_low = " + FormatNumber(iso.band_low) + " cycle/m"};

  if (!(psd.band_high > psd.band_low))
    return KeyConflict{"metrics.psd_band_high", "metrics.psd_band_low", psd.band_high,
                       "must be > metrics.psd_band_low = " + FormatNumber(psd.band_low) + " Hz"};
  if (!(psd.band_high <= nyquist))
    return KeyConflict{"metrics.psd_band_high", "controller.rate", psd.band_high,
                       "must be <= controller.rate / 2 = " + FormatNumber(nyquist) +
                           " Hz (the Nyquist frequency at " + at_rate + ")"};

  const double duration = config.simulation.duration;
  const double samples = duration * rate;
  if (!(samples + 1.0 <= static_cast<double>(kMaxTraceRows)))
    return KeyConflict{"simulation.duration", "controller.rate", duration,
                       "must be <= " + FormatNumber(static_cast<double>(kMaxTraceRows - 1) / rate) +
                           " s at " + at_rate + ": the trace would have duration * rate + 1 = " +
                           std::to_string(static_cast<long long>(std::floor(samples)) + 1) +
                           " rows, more than the limit of " + std::to_string(kMaxTraceRows) +
                           " rows (about 5.6 GB); shorten the duration or lower the rate"};
  const double whole = std::round(samples);
  if (std::abs(samples - whole) > 1e-9 * std::max(1.0, whole))
    return KeyConflict{"simulation.duration", "controller.rate", duration,
                       "must be a whole number of sample periods at " + at_rate +
                           ": duration * rate = " + FormatNumber(samples)};
  if (whole < 1.0)
    return KeyConflict{"simulation.duration", "controller.rate", duration,
                       "must be at least one sample period, 1 / controller.rate = " +
                           FormatNumber(1.0 / rate) + " s"};
  return std::nullopt;
}

}  // namespace afcis
