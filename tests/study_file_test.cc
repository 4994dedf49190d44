// Study files: defaults and presets against docs/model.md, every class of bad input
// (each message names the file, line, key, value and allowed range), --set
// overrides, access by path, the strict CSV reader and csv roads, and the
// resolved study reading back to the same configuration.
#include "study/resolved_study.h"
#include "study/study_file.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "cli_support.h"
#include "study/csv_table.h"
#include "study/study_error.h"
#include "study/study_keys.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

class StudyFileTest : public cli_test::ScratchDirTest {
 protected:
  StudyFileTest() : ScratchDirTest("study_test") {}

  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  Study Load(const std::string& text, const std::vector<std::string>& overrides = {}) const {
    return LoadStudy(Write("a.toml", text), overrides);
  }
  std::string File() const { return (dir_ / "a.toml").string(); }

  // The message of the StudyError that `f` throws.
  static std::string ErrorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const StudyError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected a StudyError";
    return {};
  }
  std::string LoadError(const std::string& text,
                        const std::vector<std::string>& overrides = {}) const {
    return ErrorOf([&] { Load(text, overrides); });
  }
  std::string CsvError(const std::string& text) const {
    const fs::path file = Write("t.csv", text);
    return ErrorOf([&] { ReadCsvTable(file); });
  }
};

void ExpectContains(const std::string& message, std::initializer_list<std::string_view> parts) {
  for (std::string_view part : parts)
    EXPECT_NE(message.find(part), std::string::npos)
        << "missing \"" << part << "\" in: " << message;
}

void ExpectSameMode(const ShaperMode& a, const ShaperMode& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.frequency, b.frequency);
  EXPECT_EQ(a.damping, b.damping);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.tolerance, b.tolerance);
}

void ExpectSameConfig(const SimulationConfig& a, const SimulationConfig& b) {
  EXPECT_EQ(a.preset, b.preset);
  EXPECT_EQ(a.vehicle.sprung_mass, b.vehicle.sprung_mass);
  EXPECT_EQ(a.vehicle.unsprung_mass, b.vehicle.unsprung_mass);
  EXPECT_EQ(a.vehicle.spring_stiffness, b.vehicle.spring_stiffness);
  EXPECT_EQ(a.vehicle.damping, b.vehicle.damping);
  EXPECT_EQ(a.vehicle.tyre_stiffness, b.vehicle.tyre_stiffness);
  EXPECT_EQ(a.vehicle.tyre_contact, b.vehicle.tyre_contact);
  EXPECT_EQ(a.vehicle.deflection_limit, b.vehicle.deflection_limit);
  EXPECT_EQ(a.actuator.alpha, b.actuator.alpha);
  EXPECT_EQ(a.actuator.beta, b.actuator.beta);
  EXPECT_EQ(a.actuator.gamma, b.actuator.gamma);
  EXPECT_EQ(a.actuator.valve_gain, b.actuator.valve_gain);
  EXPECT_EQ(a.actuator.valve_time_constant, b.actuator.valve_time_constant);
  EXPECT_EQ(a.actuator.supply_pressure, b.actuator.supply_pressure);
  EXPECT_EQ(a.actuator.area, b.actuator.area);
  EXPECT_EQ(a.actuator.current_limit, b.actuator.current_limit);
  EXPECT_EQ(a.controller.type, b.controller.type);
  EXPECT_EQ(a.controller.rate, b.controller.rate);
  EXPECT_EQ(a.controller.kp, b.controller.kp);
  EXPECT_EQ(a.controller.kd, b.controller.kd);
  EXPECT_EQ(a.controller.mass_estimate, b.controller.mass_estimate);
  EXPECT_EQ(a.controller.force_gain, b.controller.force_gain);
  EXPECT_EQ(a.controller.reference, b.controller.reference);
  EXPECT_EQ(a.controller.sensor.acc_noise_std, b.controller.sensor.acc_noise_std);
  EXPECT_EQ(a.controller.sensor.force_noise_std, b.controller.sensor.force_noise_std);
  EXPECT_EQ(a.controller.sensor.filter_time_constant, b.controller.sensor.filter_time_constant);
  EXPECT_EQ(a.controller.sensor.seed, b.controller.sensor.seed);
  ExpectSameMode(a.shaper.primary, b.shaper.primary);
  ASSERT_EQ(a.shaper.extra_modes.size(), b.shaper.extra_modes.size());
  for (std::size_t i = 0; i < a.shaper.extra_modes.size(); ++i)
    ExpectSameMode(a.shaper.extra_modes[i], b.shaper.extra_modes[i]);
  EXPECT_EQ(a.road.type, b.road.type);
  EXPECT_EQ(a.road.bump.height, b.road.bump.height);
  EXPECT_EQ(a.road.bump.start, b.road.bump.start);
  EXPECT_EQ(a.road.bump.length, b.road.bump.length);
  EXPECT_EQ(a.road.step.height, b.road.step.height);
  EXPECT_EQ(a.road.step.start, b.road.step.start);
  EXPECT_EQ(a.road.step.rise, b.road.step.rise);
  EXPECT_EQ(a.road.sine.amplitude, b.road.sine.amplitude);
  EXPECT_EQ(a.road.sine.frequency, b.road.sine.frequency);
  EXPECT_EQ(a.road.sine.start, b.road.sine.start);
  EXPECT_EQ(a.road.iso8608.road_class, b.road.iso8608.road_class);
  EXPECT_EQ(a.road.iso8608.speed, b.road.iso8608.speed);
  EXPECT_EQ(a.road.iso8608.band_low, b.road.iso8608.band_low);
  EXPECT_EQ(a.road.iso8608.band_high, b.road.iso8608.band_high);
  EXPECT_EQ(a.road.iso8608.count, b.road.iso8608.count);
  EXPECT_EQ(a.road.iso8608.seed, b.road.iso8608.seed);
  EXPECT_EQ(a.road.csv.path, b.road.csv.path);
  EXPECT_EQ(a.road.csv_time, b.road.csv_time);
  EXPECT_EQ(a.road.csv_height, b.road.csv_height);
  EXPECT_EQ(a.simulation.duration, b.simulation.duration);
  EXPECT_EQ(a.simulation.integrator, b.simulation.integrator);
  EXPECT_EQ(a.simulation.substeps, b.simulation.substeps);
  EXPECT_EQ(a.simulation.rtol, b.simulation.rtol);
}

// ---- defaults and presets

TEST_F(StudyFileTest, AbsentSectionsGiveTheModelDefaults) {
  for (const std::string& text :
       {std::string(),
        std::string("[vehicle]\n[actuator]\n[controller]\n[road]\n[simulation]\n")}) {
    const Study s = Load(text);
    const SimulationConfig& c = s.config;
    EXPECT_EQ(s.meta.name, "a");
    EXPECT_EQ(s.meta.kind, StudyKind::kSimulate);
    EXPECT_EQ(c.preset, Preset::kZain2008);
    // docs/model.md section 1, zain2008.
    EXPECT_EQ(c.vehicle.sprung_mass, 290);
    EXPECT_EQ(c.vehicle.unsprung_mass, 59);
    EXPECT_EQ(c.vehicle.spring_stiffness, 16812);
    EXPECT_EQ(c.vehicle.damping, 1000);
    EXPECT_EQ(c.vehicle.tyre_stiffness, 190000);
    EXPECT_EQ(c.vehicle.tyre_contact, TyreContact::kBilateral);
    EXPECT_EQ(c.vehicle.deflection_limit, 0.06);
    EXPECT_EQ(c.actuator.alpha, 4.515e12);
    EXPECT_EQ(c.actuator.beta, 1.0);
    EXPECT_EQ(c.actuator.gamma, 1.545e9);
    EXPECT_EQ(c.actuator.supply_pressure, 10342500);
    EXPECT_EQ(c.actuator.area, 3.35e-4);
    EXPECT_EQ(c.actuator.valve_gain, 0.0157);
    EXPECT_EQ(c.actuator.valve_time_constant, 0.0046);
    EXPECT_EQ(c.actuator.current_limit, 0.05);
    // Section 2.
    EXPECT_EQ(c.controller.rate, 1000);
    EXPECT_EQ(c.controller.kp, 20000);
    EXPECT_EQ(c.controller.kd, 1000);
    EXPECT_EQ(c.controller.mass_estimate, 290);
    EXPECT_EQ(c.controller.force_gain, 3e-5);
    EXPECT_EQ(c.controller.reference, ReferenceType::kRoad);
    EXPECT_EQ(c.controller.sensor.acc_noise_std, 0);
    EXPECT_EQ(c.controller.sensor.force_noise_std, 0);
    EXPECT_EQ(c.controller.sensor.filter_time_constant, 0);
    // Section 3: no shaping unless asked; ei tolerance 0.05.
    EXPECT_EQ(c.shaper.primary.type, ShaperType::kNone);
    EXPECT_EQ(c.shaper.primary.tolerance, 0.05);
    EXPECT_TRUE(c.shaper.extra_modes.empty());
    // Section 4.
    EXPECT_EQ(c.road.type, RoadType::kBump);
    EXPECT_EQ(c.road.bump.height, 0.05);
    EXPECT_EQ(c.road.bump.start, 0.5);
    EXPECT_EQ(c.road.bump.length, 0.25);
    EXPECT_EQ(c.road.step.height, 0.05);
    EXPECT_EQ(c.road.step.start, 0.5);
    EXPECT_EQ(c.road.step.rise, 0.05);
    EXPECT_EQ(c.road.sine.amplitude, 0.01);
    EXPECT_EQ(c.road.sine.frequency, 1.2);
    EXPECT_EQ(c.road.sine.start, 0.0);
    EXPECT_EQ(c.road.iso8608.speed, 20);
    EXPECT_EQ(c.road.iso8608.band_low, 0.011);
    EXPECT_EQ(c.road.iso8608.band_high, 2.83);
    EXPECT_EQ(c.road.iso8608.count, 200);
    // Section 5.
    EXPECT_EQ(c.simulation.integrator, Integrator::kRk4);
    EXPECT_EQ(c.simulation.substeps, 2);
    EXPECT_EQ(c.simulation.rtol, 1e-10);
    // Section 7: mode_psd_db of susp_defl in 0.5-3 Hz.
    EXPECT_EQ(s.psd.column, TraceColumn::kSuspDefl);
    EXPECT_EQ(s.psd.band_low, 0.5);
    EXPECT_EQ(s.psd.band_high, 3.0);
  }
}

TEST_F(StudyFileTest, PresetIsAppliedFirstAndExplicitKeysOverrideIt) {
  const Study lin = Load("[vehicle]\npreset = \"lin1997\"\n");
  EXPECT_EQ(lin.config.preset, Preset::kLin1997);
  EXPECT_EQ(lin.config.actuator.alpha, 4.515e13);
  EXPECT_EQ(lin.config.actuator.valve_gain, 1.0);
  EXPECT_EQ(lin.config.actuator.valve_time_constant, 1.0 / 30.0);

  // The explicit key wins wherever it stands relative to the preset.
  for (const std::string& text :
       {std::string(
            "[actuator]\nalpha = 1e13\n[vehicle]\nsprung_mass = 300\npreset = \"lin1997\"\n"),
        std::string(
            "[vehicle]\npreset = \"lin1997\"\nsprung_mass = 300\n[actuator]\nalpha = 1e13\n")}) {
    const Study s = Load(text);
    EXPECT_EQ(s.config.actuator.alpha, 1e13);
    EXPECT_EQ(s.config.vehicle.sprung_mass, 300);
    EXPECT_EQ(s.config.actuator.valve_gain, 1.0);
  }
  // A preset given by --set still yields to the file's explicit keys.
  const Study o = Load("[actuator]\nvalve_gain = 0.5\n", {"vehicle.preset=lin1997"});
  EXPECT_EQ(o.config.actuator.valve_gain, 0.5);
  EXPECT_EQ(o.config.actuator.alpha, 4.515e13);
}

TEST_F(StudyFileTest, EnumNamesMatchTheKernelNames) {
  const KeySpec* shaper = FindKey("shaper.type");
  ASSERT_NE(shaper, nullptr);
  for (std::size_t i = 0; i < shaper->choices.size(); ++i)
    EXPECT_EQ(shaper->choices[i], ShaperTypeName(static_cast<ShaperType>(i)));
  const KeySpec* road = FindKey("road.type");
  for (std::size_t i = 0; i < road->choices.size(); ++i)
    EXPECT_EQ(road->choices[i], RoadTypeName(static_cast<RoadType>(i)));
  const KeySpec* preset = FindKey("vehicle.preset");
  for (std::size_t i = 0; i < preset->choices.size(); ++i)
    EXPECT_EQ(preset->choices[i], PresetName(static_cast<Preset>(i)));
  EXPECT_EQ(FindKey("metrics.psd_signal")->choices.size(), 14u);
  EXPECT_EQ(FindKey("metrics.psd_signal")->choices.front(), "road_m");
}

TEST_F(StudyFileTest, EveryKeyIsDocumentedAndItsDefaultIsInRange) {
  const Study s = Load("");
  for (const KeySpec& spec : StudyKeys()) {
    SCOPED_TRACE(std::string(spec.path));
    EXPECT_FALSE(spec.doc.empty());
    if (spec.Numeric()) {
      EXPECT_FALSE(spec.unit.empty());
      ASSERT_NE(spec.get_number, nullptr);
      ASSERT_NE(spec.set_number, nullptr);
      if (spec.Indexed()) continue;
      const KeyView view{&s.meta, &s.config, &s.psd, 0};
      EXPECT_FALSE(spec.CheckNumber(spec.get_number(view)));
    } else {
      ASSERT_NE(spec.get_text, nullptr);
      ASSERT_NE(spec.set_text, nullptr);
    }
  }
}

TEST_F(StudyFileTest, DeferredSectionsAreAcceptedAndKept) {
  const Study s = Load(
      "[study]\nkind = \"tune\"\n[tune]\nalgorithm = \"LN_BOBYQA\"\n"
      "[[variants]]\nname = \"AFCIS-4\"\n\"shaper.type\" = \"zvdd\"\n"
      "[objective]\nrms_body_acc = 1.0\n[[constraints]]\nmetric = \"max_susp_defl\"\n"
      "max = 0.06\n[sweep]\n[fit]\n");
  EXPECT_EQ(s.meta.kind, StudyKind::kTune);
  EXPECT_EQ(s.document["tune"]["algorithm"].value<std::string>(), "LN_BOBYQA");
  EXPECT_EQ(s.document["variants"][0]["shaper.type"].value<std::string>(), "zvdd");
}

// ---- bad input: each message names the file, line, key, value and what is allowed

TEST_F(StudyFileTest, MalformedToml) {
  const std::string m = LoadError("[study]\nname = \"x\"\n[controller\nrate = 5\n");
  ExpectContains(m, {File() + ":3:", "expected ']'"});
}

TEST_F(StudyFileTest, DuplicateKey) {
  const std::string m = LoadError("[controller]\nrate = 1000\nrate = 2000\n");
  ExpectContains(m, {File() + ":3:", "'rate'", "redefine"});
}

TEST_F(StudyFileTest, UnknownSection) {
  const std::string m = LoadError("[study]\nname = \"x\"\n\n[controler]\nrate = 5\n");
  ExpectContains(m, {File() + ":4:1: [controler]: unknown section; the sections are", "controller",
                     "simulation", "tune"});
}

TEST_F(StudyFileTest, UnknownKey) {
  const std::string m = LoadError("[controller]\nkp = 1\nkq = 5\n");
  ExpectContains(m, {File() + ":3:6: controller.kq = 5: unknown key", "keys of [controller]",
                     "kp, kd, mass_estimate"});
  ExpectContains(LoadError("[shaper]\n[[shaper.modes]]\ntype = \"zv\"\nfreq = 9\n"),
                 {File() + ":4:", "shaper.modes.0.freq = 9", "unknown key", "frequency"});
}

TEST_F(StudyFileTest, WrongType) {
  ExpectContains(LoadError("[controller]\nrate = \"fast\"\n"),
                 {File() + ":2:8: controller.rate = \"fast\": must be a number in (0, 1e6] Hz"});
  ExpectContains(LoadError("[simulation]\nsubsteps = 2.0\n"),
                 {File() + ":2:12: simulation.substeps = 2.0: must be an integer in [1, 1000]"});
  ExpectContains(LoadError("[shaper]\ntype = 3\n"),
                 {File() + ":2:8: shaper.type = 3: must be a string, one of \"none\" | \"zv\""});
  ExpectContains(LoadError("controller = 5\n"),
                 {File() + ":1:14: controller = 5: must be a table"});
  // An integer where a real is expected is fine.
  EXPECT_EQ(Load("[controller]\nrate = 2000\n").config.controller.rate, 2000.0);
}

TEST_F(StudyFileTest, OutOfRange) {
  EXPECT_EQ(LoadError("[study]\nname = \"x\"\n\n[controller]\nrate = -5\n"),
            File() + ":5:8: controller.rate = -5: must be > 0 Hz");
  EXPECT_EQ(LoadError("[controller]\nrate = 2e6\n"),
            File() + ":2:8: controller.rate = 2e6: must be <= 1e6 Hz");
  ExpectContains(LoadError("[shaper]\ndamping = 1.0\n"),
                 {File() + ":2:11: shaper.damping = 1.0: must be < 1"});
  ExpectContains(LoadError("[road]\ntype = \"iso8608\"\nclass = \"J\"\n"),
                 {File() + ":3:9: road.class = \"J\": must be one of \"A\", \"B\""});
  ExpectContains(LoadError("[controller]\ntype = \"afc\"\n"),
                 {"controller.type = \"afc\": must be one of \"passive\", \"pd\", \"pd_afc\""});
  ExpectContains(LoadError("[controller]\nnoise_seed = 9007199254740993\n"),
                 {":2:14: controller.noise_seed = 9007199254740993: must be <= 9007199254740992"});
  ExpectContains(LoadError("[controller]\nkp = nan\n"), {"controller.kp = nan: must be a number"});
}

TEST_F(StudyFileTest, StudyNameCannotLeaveTheResultsDirectory) {
  for (const std::string name : {"../x", "/etc", ".hidden", "a/b", ""}) {
    ExpectContains(LoadError("[study]\nname = \"" + name + "\"\n"),
                   {File() + ":2:8: study.name = \"" + name + "\"",
                    "must be 1-64 characters of [A-Za-z0-9_.-], not starting with '.'"});
  }
  ExpectContains(LoadError("", {"study.name=../up"}),
                 {"--set study.name=../up: must be 1-64 characters"});
  EXPECT_EQ(Load("[study]\nname = \"paper-2008_v1.2\"\n").meta.name, "paper-2008_v1.2");
}

// Defaults that follow the study's own car (an SUV corner, not the paper's):
// M' = ms = 450 kg; the shaper at the closed-loop body mode of ms s^2 + kd s + kp,
// f = sqrt(30000 / 450) / (2 pi) = 1.29949 Hz, zeta = 2500 / (2 sqrt(30000 * 450)) = 0.340207.
TEST_F(StudyFileTest, DefaultsDerivedFromTheStudysOwnCar) {
  const Study s = Load(
      "[vehicle]\nsprung_mass = 450.0\n[controller]\nkp = 30000.0\nkd = 2500.0\n[shaper]\ntype = \"zvdd\"\n");
  EXPECT_EQ(s.config.controller.mass_estimate, 450.0);
  EXPECT_NEAR(s.config.shaper.primary.frequency, 1.2994946687227937, 1e-12);
  EXPECT_NEAR(s.config.shaper.primary.damping, 0.34020690871988585, 1e-12);
  const std::string resolved = ResolvedStudyToml(s);
  EXPECT_NE(resolved.find("mass_estimate = 450.0  # kg"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("(derived from vehicle.sprung_mass)"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("(derived from controller.kp, controller.kd, vehicle.sprung_mass"),
            std::string::npos);
  // What a study sets, it keeps; an override of kp moves the derived mode with it.
  const Study fixed = Load("[vehicle]\nsprung_mass = 450.0\n[controller]\nmass_estimate = 400.0\n"
                           "[shaper]\ntype = \"zv\"\nfrequency = 1.5\n");
  EXPECT_EQ(fixed.config.controller.mass_estimate, 400.0);
  EXPECT_EQ(fixed.config.shaper.primary.frequency, 1.5);
  EXPECT_EQ(fixed.derived.count("shaper.frequency"), 0u);
  const Study stiffer = Load("[vehicle]\nsprung_mass = 450.0\n", {"controller.kp=45000"});
  EXPECT_NEAR(stiffer.config.shaper.primary.frequency, std::sqrt(45000.0 / 450.0) / (2 * M_PI), 1e-12);
  // A derived mode that cannot be a design mode is an error that says how it was derived.
  ExpectContains(LoadError("[controller]\nkp = 0.0\n[shaper]\ntype = \"zv\"\n"),
                 {"shaper.frequency, derived as sqrt(kp / ms) / (2 pi) = 0 Hz", "set shaper.frequency"});
}

TEST_F(StudyFileTest, ShaperFrequencyAboveNyquist) {
  EXPECT_EQ(LoadError("[controller]\nrate = 100\n[shaper]\ntype = \"zv\"\nfrequency = 60\n"),
            File() +
                ":5:13: shaper.frequency = 60: must be < controller.rate / 2 = 50 Hz (the Nyquist "
                "frequency at controller.rate = 100 Hz)");
  ExpectContains(LoadError("[controller]\nrate = 100\n[shaper]\ntype = \"zv\"\nfrequency = 1\n"
                           "[[shaper.modes]]\ntype = \"zvd\"\nfrequency = 50\n"),
                 {File() + ":8:13: shaper.modes.0.frequency = 50: must be < controller.rate / 2 "
                           "= 50 Hz"});
  // The rate given alone: the message points at it and names the default frequency.
  ExpectContains(
      LoadError("[shaper]\ntype = \"zv\"\n", {"controller.rate=2"}),
      {"--set controller.rate=2: shaper.frequency = 1.3217098620161125 (derived from controller.kp, vehicle.sprung_mass: sqrt(kp / ms) / (2 pi)): must be < controller.rate / 2"});
}

TEST_F(StudyFileTest, OtherRelationsBetweenKeys) {
  ExpectContains(LoadError("[road]\ntype = \"iso8608\"\nband_low = 0.5\nband_high = 0.2\n"),
                 {File() + ":4:13: road.band_high = 0.2: must be > road.band_low = 0.5 cycle/m"});
  ExpectContains(LoadError("[metrics]\npsd_band_low = 2\npsd_band_high = 1\n"),
                 {File() + ":3:17: metrics.psd_band_high = 1: must be > metrics.psd_band_low"});
  ExpectContains(LoadError("[controller]\nrate = 100\n[metrics]\npsd_band_high = 60\n"),
                 {File() + ":4:17: metrics.psd_band_high = 60: must be <= controller.rate / 2 = "
                           "50 Hz"});
  ExpectContains(LoadError("[simulation]\nduration = 0.0015\n"),
                 {File() + ":2:12: simulation.duration = 0.0015: must be a whole number of sample "
                           "periods at controller.rate = 1000 Hz"});
}

TEST_F(StudyFileTest, TraceTooLarge) {
  ExpectContains(LoadError("[controller]\nrate = 1e6\n[simulation]\nduration = 1e5\n"),
                 {File() + ":4:12: simulation.duration = 1e5: must be <=", "controller.rate = 1e6",
                  "100000000001 rows", "limit of 50000000 rows"});
  // The largest trace that fits is accepted.
  EXPECT_EQ(
      Load("[controller]\nrate = 1000\n[simulation]\nduration = 49999.999\n").config.SampleCount(),
      49'999'999);
}

TEST_F(StudyFileTest, RoadKeyNotApplicableToItsType) {
  EXPECT_EQ(LoadError("[road]\ntype = \"bump\"\namplitude = 0.01\n"),
            File() +
                ":3:13: road.amplitude = 0.01: does not apply to road.type = \"bump\"; its "
                "keys are type, height, start, length");
  // The keys are checked against the type wherever the type stands.
  ExpectContains(LoadError("[road]\nrise = 0.1\ntype = \"sine\"\n"),
                 {File() + ":2:8: road.rise = 0.1: does not apply to road.type = \"sine\"",
                  "type, amplitude, frequency, start"});
  ExpectContains(LoadError("[road]\nwidth = 1\n"),
                 {"road.width = 1: unknown key; the keys of [road] with road.type = \"bump\""});
  // road.height applies to bump and step, with each type's own range.
  EXPECT_EQ(Load("[road]\ntype = \"step\"\nheight = -0.1\n").config.road.step.height, -0.1);
  ExpectContains(LoadError("[road]\ntype = \"bump\"\nheight = -0.1\n"),
                 {"road.height = -0.1: must be > 0 m"});
}

TEST_F(StudyFileTest, ShaperModesNeedAType) {
  ExpectContains(LoadError("[[shaper.modes]]\nfrequency = 9.4\n"),
                 {File() + ":1:", "shaper.modes.0: type is required"});
  ExpectContains(LoadError("[shaper]\nmodes = 3\n"),
                 {"shaper.modes = 3: must be an array of tables"});
}

TEST_F(StudyFileTest, OverrideErrors) {
  EXPECT_EQ(LoadError("", {"foo.bar=1"}),
            "--set foo.bar: no such key; see `afcis validate` for the keys");
  EXPECT_EQ(LoadError("", {"controller.rate=-5"}), "--set controller.rate=-5: must be > 0 Hz");
  ExpectContains(LoadError("", {"controller.kp"}), {"--set controller.kp: expected key=value"});
  ExpectContains(LoadError("", {"controller.kp=fast"}),
                 {"--set controller.kp=fast: must be a number in [0, 1e9] N/m"});
  ExpectContains(LoadError("", {"simulation.substeps=2.5"}),
                 {"--set simulation.substeps=2.5: must be an integer"});
  ExpectContains(LoadError("", {"shaper.modes.1.type=zv"}),
                 {"--set shaper.modes.1.type=zv: the study has 0 [[shaper.modes]] entries"});
  ExpectContains(LoadError("", {"shaper.modes.0.frequency=3"}),
                 {"--set shaper.modes.0.frequency=3: the study has 0 [[shaper.modes]] entries; to "
                  "append one, set its type first"});
  ExpectContains(LoadError("", {"road.amplitude=0.02"}),
                 {"--set road.amplitude=0.02: does not apply to road.type = \"bump\""});
}

TEST_F(StudyFileTest, OverridesChangeTheConfig) {
  const Study s = Load(
      "[controller]\nkp = 1000\n[shaper]\ntype = \"zv\"\n[[shaper.modes]]\ntype = \"zv\"\n"
      "frequency = 9.4\n",
      {"controller.kp=25000", "shaper.type=zvdd", "shaper.frequency=1.5", "road.type=sine",
       "road.amplitude=0.02", "shaper.modes.0.frequency=9", "shaper.modes.1.type=ei",
       "shaper.modes.1.tolerance=0.1", "simulation.substeps=4", "study.name=2024",
       "study.description=\"a b\"", "vehicle.tyre_contact = unilateral"});
  EXPECT_EQ(s.config.controller.kp, 25000);
  EXPECT_EQ(s.config.shaper.primary.type, ShaperType::kZvdd);
  EXPECT_EQ(s.config.shaper.primary.frequency, 1.5);
  EXPECT_EQ(s.config.road.type, RoadType::kSine);
  EXPECT_EQ(s.config.road.sine.amplitude, 0.02);
  ASSERT_EQ(s.config.shaper.extra_modes.size(), 2u);
  EXPECT_EQ(s.config.shaper.extra_modes[0].frequency, 9);
  EXPECT_EQ(s.config.shaper.extra_modes[1].type, ShaperType::kEi);
  EXPECT_EQ(s.config.shaper.extra_modes[1].tolerance, 0.1);
  EXPECT_EQ(s.config.simulation.substeps, 4);
  EXPECT_EQ(s.meta.name, "2024");
  EXPECT_EQ(s.meta.description, "a b");
  EXPECT_EQ(s.config.vehicle.tyre_contact, TyreContact::kUnilateral);
  EXPECT_EQ(s.document["controller"]["kp"].value<double>(), 25000);
}

// ---- access by path

TEST_F(StudyFileTest, SetNumberGetNumberRoundTrip) {
  SimulationConfig c;
  SetNumber(c, "controller.kp", 31000);
  EXPECT_EQ(c.controller.kp, 31000);
  EXPECT_EQ(GetNumber(c, "controller.kp"), 31000);
  SetNumber(c, "controller.noise_seed", 9007199254740992.0);
  EXPECT_EQ(c.controller.sensor.seed, 9007199254740992u);
  SetNumber(c, "simulation.substeps", 7);
  EXPECT_EQ(c.simulation.substeps, 7);
  SetNumber(c, "road.height", 0.07);
  EXPECT_EQ(c.road.bump.height, 0.07);
  SetText(c, "road.type", "step");
  SetNumber(c, "road.height", -0.2);
  EXPECT_EQ(c.road.step.height, -0.2);
  EXPECT_EQ(GetNumber(c, "road.height"), -0.2);
  c.shaper.extra_modes.push_back({});
  SetNumber(c, "shaper.modes.0.frequency", 9.4);
  EXPECT_EQ(c.shaper.extra_modes[0].frequency, 9.4);
  EXPECT_EQ(GetText(c, "shaper.modes.0.type"), "none");

  // Every numeric key of the configuration reads back what was written.
  for (const KeySpec& spec : StudyKeys()) {
    if (!spec.Numeric() || spec.Section() == "study" || spec.Section() == "metrics") continue;
    std::string path(spec.path);
    if (spec.Indexed()) path = "shaper.modes.0." + std::string(spec.Name());
    if (spec.road_type) c.road.type = *spec.road_type;
    SCOPED_TRACE(path);
    const double value = spec.kind == KeyKind::kInteger ? spec.lower + 1 : spec.upper * 0.5;
    SetNumber(c, path, value);
    EXPECT_EQ(GetNumber(c, path), value);
  }
}

TEST_F(StudyFileTest, SetNumberRangeErrors) {
  SimulationConfig c;
  EXPECT_EQ(ErrorOf([&] { SetNumber(c, "controller.rate", -5); }),
            "controller.rate = -5: must be > 0 Hz");
  EXPECT_EQ(ErrorOf([&] { SetNumber(c, "shaper.damping", 1); }), "shaper.damping = 1: must be < 1");
  EXPECT_EQ(ErrorOf([&] { SetNumber(c, "simulation.substeps", 2.5); }),
            "simulation.substeps = 2.5: must be an integer");
  ExpectContains(ErrorOf([&] { SetNumber(c, "road.amplitude", 0.1); }),
                 {"road.amplitude: does not apply to road.type = \"bump\""});
  ExpectContains(ErrorOf([&] { SetNumber(c, "shaper.modes.0.frequency", 9); }),
                 {"shaper.modes.0.frequency: no such shaper mode"});
  ExpectContains(ErrorOf([&] { SetNumber(c, "controller.kq", 1); }), {"no such key"});
  ExpectContains(ErrorOf([&] { SetNumber(c, "metrics.psd_band_low", 1); }),
                 {"not part of the simulation configuration"});
  ExpectContains(ErrorOf([&] { SetNumber(c, "shaper.type", 1); }), {"not a number"});
  ExpectContains(ErrorOf([&] { SetText(c, "shaper.type", "zvx"); }),
                 {"shaper.type = \"zvx\": must be one of"});
  EXPECT_EQ(c.controller.rate, 1000);  // unchanged by the refused writes
}

// ---- the strict CSV reader and csv roads

TEST_F(StudyFileTest, CsvReadsNumbersAndAcceptsCrlf) {
  const fs::path file = Write("t.csv", " time_s , height_m\r\n0,0\r\n0.5, +1e-3\r\n1.0,-2\r\n\r\n");
  const CsvTable t = ReadCsvTable(file);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"time_s", "height_m"}));
  EXPECT_EQ(t.RowCount(), 3u);
  EXPECT_EQ(t.values[t.Column("height_m")], (std::vector<double>{0, 1e-3, -2}));
  EXPECT_EQ(t.FindColumn({"time", "time_s"}), 0u);
  EXPECT_FALSE(t.FindColumn("x"));
  ExpectContains(ErrorOf([&] { t.Column("x"); }), {"no column \"x\"", "time_s, height_m"});
}

TEST_F(StudyFileTest, CsvRejectsBadFiles) {
  const std::string csv = (dir_ / "t.csv").string();
  EXPECT_EQ(CsvError("t,h\n0,0\n1,\n"), csv + ":3: column 2 \"h\": empty cell");
  EXPECT_EQ(CsvError("t,h\n0,0\n1,abc\n"), csv + ":3: column 2 \"h\" = \"abc\": not a number");
  EXPECT_EQ(CsvError("t,h\n0,0\n1,2x\n"), csv + ":3: column 2 \"h\" = \"2x\": not a number");
  ExpectContains(CsvError("t,h\n0,nan\n1,1\n"), {csv + ":2: column 2 \"h\" = \"nan\": NaN"});
  ExpectContains(CsvError("t,h\n0,0\n1,-inf\n"), {csv + ":3: column 2 \"h\" = \"-inf\": Inf"});
  ExpectContains(CsvError("t,h\n0,0\n1,1e999\n"), {csv + ":3:", "outside the range"});
  ExpectContains(CsvError("\xEF\xBB\xBFt,h\n0,0\n1,1\n"),
                 {csv + ":1:", "remove the byte-order mark"});
  ExpectContains(CsvError(""), {csv + ": empty file"});
  ExpectContains(CsvError("t,h\n0,0\n"), {csv + ": 1 data row: need at least 2"});
  ExpectContains(CsvError("t,h\n0,0\n1,2,3\n"), {csv + ":3: 3 cells, expected 2"});
  ExpectContains(CsvError("t,h\n0,0\n\n1,1\n"), {csv + ":3: blank line between rows"});
  ExpectContains(CsvError("t,t\n0,0\n1,1\n"), {csv + ":1: column 2 \"t\": duplicate"});
  ExpectContains(CsvError("t,h\n0,0\n1," + std::string(1 << 20, '1') + "\n"),
                 {csv + ":3: line longer than 1 MiB"});
  ExpectContains(ErrorOf([&] { ReadCsvTable(dir_ / "missing.csv"); }),
                 {(dir_ / "missing.csv").string() + ": no such file"});

  const fs::path file = Write("u.csv", "t,h\n0,0\n1,1\n1,2\n");
  EXPECT_EQ(
      ErrorOf([&] { CheckStrictlyIncreasing(ReadCsvTable(file), 0, file); }),
      file.string() +
          ":4: column 1 \"t\" = 1: must be > 1, the previous row's value (strictly increasing)");
}

TEST_F(StudyFileTest, CsvRoad) {
  Write("road.csv", "time_s,height_m\n0,0\n0.5,0.02\n1,0\n");
  const Study s = Load("[road]\ntype = \"csv\"\npath = \"road.csv\"\n");
  EXPECT_EQ(s.config.road.csv_time, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(s.config.road.csv_height, (std::vector<double>{0, 0.02, 0}));

  // A trace written by the simulator is a valid road: time_s and road_m.
  Write("trace.csv", TraceHeader() + "\n" + "0,1,0,0,0,0,0,0,0,0,0,0,0,0,290\n" +
                         "0.001,2,0,0,0,0,0,0,0,0,0,0,0,0,290\n");
  const Study t = Load("[road]\ntype = \"csv\"\npath = \"trace.csv\"\n");
  EXPECT_EQ(t.config.road.csv_height, (std::vector<double>{1, 2}));

  Write("bad.csv", "time,height\n0,0\n0.5,1\n0.5,2\n");
  ExpectContains(LoadError("[road]\ntype = \"csv\"\npath = \"bad.csv\"\n"),
                 {File() + ":3:8: road.path = \"bad.csv\": ", (dir_ / "bad.csv").string() + ":4:",
                  "\"time\" = 0.5: must be > 0.5", "strictly increasing"});
  Write("cols.csv", "t,z\n0,0\n1,1\n");
  ExpectContains(LoadError("[road]\ntype = \"csv\"\npath = \"cols.csv\"\n"),
                 {"needs a time column (time_s or time)", "the columns are t, z"});
  ExpectContains(LoadError("[road]\ntype = \"csv\"\npath = \"nope.csv\"\n"),
                 {File() + ":3:8: road.path = \"nope.csv\"", "nope.csv: no such file"});
  ExpectContains(LoadError("[road]\ntype = \"csv\"\n"),
                 {File() + ":1:1: road.path is required for road.type = \"csv\""});
  Write("bom.csv", "\xEF\xBB\xBFtime,height\n0,0\n1,1\n");
  ExpectContains(LoadError("[road]\ntype = \"csv\"\npath = \"bom.csv\"\n"),
                 {"bom.csv:1:", "remove the byte-order mark"});
}

// ---- the resolved study

TEST_F(StudyFileTest, ResolvedStudyTomlRoundTrips) {
  const Study s = Load(
      "[study]\nname = \"round-trip\"\nkind = \"compare\"\ndescription = \"tab\\t \\\"quoted\\\" "
      "é\"\n"
      "[vehicle]\npreset = \"lin1997\"\nsprung_mass = 301.25\ntyre_contact = \"unilateral\"\n"
      "[actuator]\nbeta = 0.3\nvalve_time_constant = 0.0123456789012345678\n"
      "[controller]\ntype = \"pd\"\nrate = 2000\nkp = 24567.125\nkd = 0.1\n"
      "reference = \"zero\"\nacc_noise_std = 0.01\nnoise_seed = 9007199254740991\n"
      "[shaper]\ntype = \"zvdn\"\norder = 5\nfrequency = 1.1\ndamping = 0.3333333333333333\n"
      "[[shaper.modes]]\ntype = \"ei\"\nfrequency = 9.4\ntolerance = 0.07\n"
      "[[shaper.modes]]\ntype = \"zvd\"\nfrequency = 12.5\ndamping = 0.1\n"
      "[road]\ntype = \"sine\"\namplitude = 0.015\nfrequency = 2.5\nstart = 0.1\n"
      "[simulation]\nduration = 2.5\nintegrator = \"cvode\"\nrtol = 1e-9\nsubsteps = 3\n"
      "[metrics]\npsd_signal = \"body_acc_mps2\"\npsd_band_low = 0.25\npsd_band_high = 20\n"
      "[tune]\nalgorithm = \"LN_BOBYQA\"\nmax_evals = 200\n",
      {"controller.mass_estimate=1e-7"});
  const std::string text = ResolvedStudyToml(s);
  const Study r = ParseStudy(text, "resolved.toml", dir_);
  SCOPED_TRACE(text);
  ExpectSameConfig(s.config, r.config);
  EXPECT_EQ(r.meta.name, "round-trip");
  EXPECT_EQ(r.meta.kind, StudyKind::kCompare);
  EXPECT_EQ(r.meta.description, s.meta.description);
  EXPECT_EQ(r.psd.column, TraceColumn::kBodyAcc);
  EXPECT_EQ(r.psd.band_low, 0.25);
  EXPECT_EQ(r.psd.band_high, 20);
  EXPECT_EQ(r.document["tune"]["max_evals"].value<int>(), 200);
  // Resolving again gives the same text (after the first line, which names the source).
  const std::string again = ResolvedStudyToml(r);
  EXPECT_EQ(again.substr(again.find('\n')), text.substr(text.find('\n')));
  // Road keys of the active type only, each with its unit and range.
  ExpectContains(text, {"amplitude = 0.015  # m, [0, 1]: sine amplitude a",
                        "rate = 2000.0  # Hz, (0, 1e6]: sampling rate", "[[shaper.modes]]"});
  EXPECT_EQ(text.find("length ="), std::string::npos);

  // The default study round-trips too, and an iso8608 road.
  for (const std::string& src :
       {std::string(), std::string("[road]\ntype = \"iso8608\"\nclass = \"E\"\nseed = 7\n")}) {
    const Study d = Load(src);
    ExpectSameConfig(d.config, ParseStudy(ResolvedStudyToml(d), "d.toml", dir_).config);
  }
}

}  // namespace
}  // namespace afcis
