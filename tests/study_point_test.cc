// The one rule for derived values and scenarios (docs/model.md "Derived values,
// variables and scenarios"), through engine/study_point.h: a point's design is
// derived at that point, against the formulas written out here and against the
// same study read with the point's values in the file; a scenario changes the
// plant, not the design; a written study reads back to the same configuration.
#include "engine/study_point.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "engine/simulated_study.h"
#include "study/resolved_study.h"
#include "study/study_keys.h"
#include "study/study_variants.h"
#include "analysis/closed_loop_shaper.h"

namespace afcis {
namespace {

// A light city car of our own (not the paper's), AFC with a derived 4-impulse shaper.
constexpr const char* kCityCar = R"(
[study]
name = "city"
[vehicle]
sprung_mass = 250
unsprung_mass = 35
spring_stiffness = 18000
damping = 1200
tyre_stiffness = 180000
[controller]
kp = 30000
kd = 1500
[shaper]
type = "zvdd"
[road]
type = "bump"
[simulation]
duration = 1
[[objective.scenarios]]
name = "nominal"
[[objective.scenarios]]
name = "payload"
"vehicle.sprung_mass" = 330
[[objective.scenarios]]
name = "own shaper"
"shaper.frequency" = 1.7
"vehicle.sprung_mass" = 330
)";

Study City(const std::string& extra = "") { return ParseStudy(std::string(kCityCar) + extra, "city.toml", "."); }

// Every model key of `a` equals `b`'s, exactly (the keys of its road type).
void ExpectSameKeys(const SimulationConfig& a, const SimulationConfig& b, const std::string& label) {
  const StudyMeta meta;
  const PsdOptions psd;
  const KeyView va{&meta, &a, &psd, 0}, vb{&meta, &b, &psd, 0};
  for (std::string_view section : kStudySections) {
    if (section == "study" || section == "metrics") continue;
    for (const KeySpec* key : SectionKeys(section, a.road.type)) {
      if (key->Numeric()) EXPECT_EQ(key->get_number(va), key->get_number(vb)) << label << ": " << key->path;
      else EXPECT_EQ(key->get_text(va), key->get_text(vb)) << label << ": " << key->path;
    }
  }
}

double Frequency(double kp, double ms) { return std::sqrt(kp / ms) / (2 * std::numbers::pi); }
double Damping(double kp, double kd, double ms) { return kd / (2 * std::sqrt(kp * ms)); }

TEST(StudyPoint, DerivedShaperFollowsThePointsGains) {
  const Study base = City();
  const SimulationConfig c = ConfigAtPoint(base, {{"controller.kp", 12000, {}}, {"controller.kd", 900, {}}});
  EXPECT_DOUBLE_EQ(c.controller.kp, 12000);
  EXPECT_DOUBLE_EQ(c.shaper.primary.frequency, Frequency(12000, 250));
  EXPECT_DOUBLE_EQ(c.shaper.primary.damping, Damping(12000, 900, 250));
  EXPECT_DOUBLE_EQ(c.controller.mass_estimate, 250);
  // The same as the study read with those values in the file (--set).
  const Study set = ParseStudy(kCityCar, "city.toml", ".", {"controller.kp=12000", "controller.kd=900"});
  EXPECT_EQ(c.shaper.primary.frequency, set.config.shaper.primary.frequency);
  EXPECT_EQ(c.shaper.primary.damping, set.config.shaper.primary.damping);
}

TEST(StudyPoint, AVariableOfADerivedKeyIsExplicitAtThePoint) {
  const SimulationConfig c =
      ConfigAtPoint(City(), {{"shaper.frequency", 2.5, {}}, {"controller.kp", 12000, {}}});
  EXPECT_DOUBLE_EQ(c.shaper.primary.frequency, 2.5);
  EXPECT_DOUBLE_EQ(c.shaper.primary.damping, Damping(12000, 1500, 250));
}

TEST(StudyPoint, AVehicleVariableMovesTheDerivedMassEstimate) {
  const SimulationConfig c = ConfigAtPoint(City(), {{"vehicle.sprung_mass", 300, {}}});
  EXPECT_DOUBLE_EQ(c.controller.mass_estimate, 300);
  EXPECT_DOUBLE_EQ(c.shaper.primary.frequency, Frequency(30000, 300));
}

TEST(StudyPoint, APayloadScenarioRunsTheNominalDesign) {
  const Study base = City();
  const std::vector<NamedStudy> scenarios = ReadNamedStudies(base, "objective.scenarios");
  const PointValues point{{"controller.kp", 12000, {}}};
  const std::vector<SimulationConfig> c = ScenarioConfigsAtPoint(base, scenarios, point);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_DOUBLE_EQ(c[1].vehicle.sprung_mass, 330);  // the plant carries the payload ...
  EXPECT_DOUBLE_EQ(c[1].controller.mass_estimate, 250);  // ... the controller does not know it
  EXPECT_EQ(c[1].shaper.primary.frequency, c[0].shaper.primary.frequency);
  EXPECT_DOUBLE_EQ(c[1].shaper.primary.frequency, Frequency(12000, 250));
  // A scenario that sets a design key tests that design; the rest stays derived.
  EXPECT_DOUBLE_EQ(c[2].shaper.primary.frequency, 1.7);
  EXPECT_DOUBLE_EQ(c[2].shaper.primary.damping, Damping(12000, 1500, 250));
  EXPECT_DOUBLE_EQ(c[2].controller.mass_estimate, 250);
}

TEST(StudyPoint, ClosedLoopDesignIsRedoneAtEveryPoint) {
  const Study base = City("");
  const Study closed = WithOverrides(base, {"shaper.design=\"closed_loop\""});
  const SimulationConfig c = ConfigAtPoint(closed, {{"controller.kp", 12000, {}}});
  SimulationConfig expected = closed.config;
  expected.controller.kp = 12000;
  const LoopMode mode = ClosedLoopDesignMode(expected);
  EXPECT_EQ(c.shaper.primary.frequency, mode.frequency_hz);
  EXPECT_EQ(c.shaper.primary.damping, mode.damping);
  EXPECT_NE(c.shaper.primary.frequency, closed.config.shaper.primary.frequency);
}

TEST(StudyPoint, AnInvalidDerivedDesignIsADesignError) {
  // kd / (2 sqrt(kp ms)) = 4000 / (2 sqrt(5000 * 250)) = 1.79: no underdamped mode to shape.
  EXPECT_THROW(ConfigAtPoint(City(), {{"controller.kp", 5000, {}}, {"controller.kd", 4000, {}}}), DesignError);
}

TEST(StudyPoint, AWrittenScenarioStudyReadsBackToTheSameConfiguration) {
  const Study base = City();
  const std::vector<NamedStudy> scenarios = ReadNamedStudies(base, "objective.scenarios");
  const PointValues point{{"controller.kp", 12000, {}}, {"controller.kd", 800, {}}};
  for (const NamedStudy& s : scenarios) {
    const Study written = StudyAtPoint(base, point, &s.study);
    EXPECT_EQ(written.meta.kind, StudyKind::kSimulate);
    const std::string text = ResolvedStudyToml(written);
    const Study back = ParseStudy(text, "written.toml", ".");
    SimulationConfig simulated = ConfigAtPoint(base, point, &s.study);
    simulated.shaper.design = ShaperDesign::kFixed;  // written as its result
    ExpectSameKeys(back.config, simulated, s.name);
    // Every derived value is explicit: editing kp no longer moves the shaper.
    const Study edited = ParseStudy(text, "written.toml", ".", {"controller.kp=40000"});
    EXPECT_EQ(edited.config.shaper.primary.frequency, back.config.shaper.primary.frequency) << s.name;
    EXPECT_EQ(edited.config.controller.mass_estimate, 250) << s.name;
    EXPECT_NE(text.find("derived from vehicle.sprung_mass = 250 kg at this point"), std::string::npos) << text;
  }
}

TEST(StudyPoint, AfcisSimulateOfAScenarioRunsTheBaseDesign) {
  const Study tune = City("[tune]\n");  // kind is given below: the scenarios are what matter
  const Study base = WithOverrides(tune, {"study.kind=\"tune\""});
  const Study payload = SimulatedStudy(base, "", "payload");
  EXPECT_EQ(payload.meta.kind, StudyKind::kSimulate);
  EXPECT_DOUBLE_EQ(payload.config.vehicle.sprung_mass, 330);
  EXPECT_DOUBLE_EQ(payload.config.controller.mass_estimate, 250);
  EXPECT_DOUBLE_EQ(payload.config.shaper.primary.frequency, Frequency(30000, 250));
}

}  // namespace
}  // namespace afcis
