// The online mass estimators' study keys (docs/model.md section 2.1): units and
// ranges, the refusal on controllers without the AFC loop (naming the key and the
// type), theta_0 > 0, the controller's model of the spring and damper taken from
// the design's [vehicle], an override of controller.type dropping the keys, the
// resolved study reading back, and tuning and sweep variables naming the keys.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/study_point.h"
#include "engine/sweep_spec.h"
#include "engine/tune_spec.h"
#include "study/resolved_study.h"
#include "study/study_error.h"
#include "study/study_file.h"
#include "study/study_keys.h"

namespace afcis {
namespace {

Study Parse(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return ParseStudy(text, "e.toml", ".", overrides);
}

std::string ErrorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    Parse(text, overrides);
  } catch (const StudyError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a StudyError for\n" << text;
  return {};
}

void ExpectContains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

TEST(MassEstimatorStudy, KeysSetTheEstimatorAndTheModelFollowsTheVehicle) {
  const Study s = Parse(
      "[vehicle]\nspring_stiffness = 20000\ndamping = 1200\n"
      "[controller]\nmass_estimator = \"nn\"\nestimator_forgetting = 0.99\n"
      "estimator_p0 = 2.5\nnn_hidden = 12\nnn_rate = 0.1\n");
  const ControllerParams& c = s.config.controller;
  EXPECT_EQ(c.estimator.type, MassEstimatorType::kNn);
  EXPECT_EQ(c.estimator.forgetting, 0.99);
  EXPECT_EQ(c.estimator.p0, 2.5);
  EXPECT_EQ(c.estimator.hidden, 12);
  EXPECT_EQ(c.estimator.rate, 0.1);
  EXPECT_EQ(c.model_spring_stiffness, 20000.0);
  EXPECT_EQ(c.model_damping, 1200.0);
  // Defaults: fixed, and the model of the preset car.
  const Study d = Parse("");
  EXPECT_EQ(d.config.controller.estimator.type, MassEstimatorType::kFixed);
  EXPECT_EQ(d.config.controller.estimator.forgetting, 0.999);
  EXPECT_EQ(d.config.controller.estimator.p0, 1.0);
  EXPECT_EQ(d.config.controller.estimator.hidden, 6);
  EXPECT_EQ(d.config.controller.estimator.rate, 0.5);
  EXPECT_EQ(d.config.controller.model_spring_stiffness, d.config.vehicle.spring_stiffness);
  EXPECT_EQ(d.config.controller.model_damping, d.config.vehicle.damping);
}

TEST(MassEstimatorStudy, EveryKeyHasItsUnitAndRange) {
  ExpectContains(ErrorOf("[controller]\nmass_estimator = \"kalman\"\n"),
                 "controller.mass_estimator = \"kalman\": must be one of \"fixed\", \"rls\", \"nn\"");
  ExpectContains(ErrorOf("[controller]\nestimator_forgetting = 0\n"),
                 "controller.estimator_forgetting = 0: must be > 0");
  ExpectContains(ErrorOf("[controller]\nestimator_forgetting = 1.01\n"),
                 "controller.estimator_forgetting = 1.01: must be <= 1");
  ExpectContains(ErrorOf("[controller]\nestimator_p0 = 0\n"),
                 "controller.estimator_p0 = 0: must be > 0 s^4/m^2");
  ExpectContains(ErrorOf("[controller]\nnn_hidden = 65\n"), "controller.nn_hidden = 65: must be <= 64");
  ExpectContains(ErrorOf("[controller]\nnn_hidden = 0\n"), "controller.nn_hidden = 0: must be >= 1");
  ExpectContains(ErrorOf("[controller]\nnn_hidden = 6.5\n"), "must be an integer");
  ExpectContains(ErrorOf("[controller]\nnn_rate = 0\n"), "controller.nn_rate = 0: must be > 0");
  const KeySpec* p0 = FindKey("controller.estimator_p0");
  ASSERT_NE(p0, nullptr);
  EXPECT_EQ(p0->unit, "s^4/m^2");
}

TEST(MassEstimatorStudy, RefusedOnControllersWithoutTheAfcLoop) {
  std::string e = ErrorOf("[controller]\ntype = \"pd\"\nmass_estimator = \"rls\"\n");
  ExpectContains(e, "e.toml:3:18: controller.mass_estimator = \"rls\"");
  ExpectContains(e, "not to \"pd\"");
  e = ErrorOf("[controller]\ntype = \"passive\"\nnn_rate = 0.1\n");
  ExpectContains(e, "controller.nn_rate = 0.1");
  ExpectContains(e, "not to \"passive\"");
  e = ErrorOf("[controller]\ntype = \"pd\"\nestimator_forgetting = 0.9\n");
  ExpectContains(e, "controller.estimator_forgetting = 0.9");
  // theta_0 = 0 leaves an estimator nothing to scale by.
  ExpectContains(ErrorOf("[controller]\nmass_estimate = 0\nmass_estimator = \"nn\"\n"),
                 "controller.mass_estimate = 0: must be > 0 kg with controller.mass_estimator = \"nn\"");
  EXPECT_NO_THROW(Parse("[controller]\nmass_estimate = 0\n"));  // fixed: M' = 0 is plain PD + fa feedthrough
}

// The automatic passive car of a compare study is the study with
// controller.type = "passive": the override takes the estimator keys with it.
TEST(MassEstimatorStudy, AnOverrideToPassiveDropsTheEstimatorKeysWithANote) {
  const std::string text = "[controller]\nmass_estimator = \"rls\"\nestimator_p0 = 4\n";
  const Study s = Parse(text, {"controller.type=passive"});
  EXPECT_EQ(s.config.controller.estimator.type, MassEstimatorType::kFixed);
  EXPECT_EQ(s.config.controller.estimator.p0, 1.0);
  ASSERT_EQ(s.notes.size(), 2u);
  ExpectContains(s.notes[0], "controller.mass_estimator dropped");
  ExpectContains(s.notes[0], "--set controller.type=passive");
  EXPECT_EQ(Parse(text, {"controller.type=pd_afc"}).notes.size(), 0u);
}

TEST(MassEstimatorStudy, ResolvedStudyReadsBack) {
  for (const char* type : {"pd_afc", "pd", "passive"}) {
    const Study s = Parse(std::string("[controller]\ntype = \"") + type + "\"\n" +
                          (std::string(type) == "pd_afc" ? "mass_estimator = \"rls\"\nnn_hidden = 3\n" : ""));
    const Study back = Parse(ResolvedStudyToml(s));
    EXPECT_EQ(back.config.controller.estimator.type, s.config.controller.estimator.type) << type;
    EXPECT_EQ(back.config.controller.estimator.hidden, s.config.controller.estimator.hidden) << type;
    EXPECT_EQ(GetText(back.config, "controller.mass_estimator"),
              GetText(s.config, "controller.mass_estimator"));
  }
}

TEST(MassEstimatorStudy, TuningAndSweepVariablesNameTheKeys) {
  const Study tune = Parse(
      "[study]\nkind = \"tune\"\n[controller]\nmass_estimator = \"rls\"\n"
      "[objective]\nweights = { rms_body_acc = 1.0 }\n"
      "[tune]\nmax_evals = 5\n[[tune.variables]]\npath = \"controller.estimator_forgetting\"\n"
      "lower = 0.9\nupper = 1.0\n[[tune.variables]]\npath = \"controller.nn_rate\"\nlower = 0.1\n"
      "upper = 2\n");
  const TuneSpec t = ReadTuneSpec(tune);
  ASSERT_EQ(t.variables.size(), 2u);
  EXPECT_EQ(t.variables[0].name, "controller.estimator_forgetting");

  const Study sweep = Parse(
      "[study]\nkind = \"sweep\"\n[sweep]\nmethod = \"grid\"\n"
      "[[sweep.variables]]\npath = \"controller.mass_estimator\"\nvalues = [\"fixed\", \"rls\", \"nn\"]\n"
      "[[sweep.variables]]\npath = \"controller.nn_hidden\"\nvalues = [2, 64]\n");
  const SweepSpec w = ReadSweepSpec(sweep);
  ASSERT_EQ(w.variables.size(), 2u);
  const RoadType road = sweep.config.road.type;
  const SimulationConfig point = ConfigAtPoint(sweep, SweepPoint(w.variables, {0.9, 0.9}, road));
  EXPECT_EQ(point.controller.estimator.type, MassEstimatorType::kNn);
  EXPECT_EQ(point.controller.estimator.hidden, 64);
  EXPECT_EQ(point.controller.model_spring_stiffness, sweep.config.vehicle.spring_stiffness);
  Study pd = sweep;
  pd.config.controller.type = ControllerType::kPd;
  EXPECT_TRUE(FindKeyConflict(ConfigAtPoint(pd, SweepPoint(w.variables, {0.9, 0.0}, road)), sweep.psd));
}

// A scenario changes the plant, not the design: the controller's model of the
// spring stays the base car's when the scenario's car is stiffer and heavier.
TEST(MassEstimatorStudy, AScenarioOfAnotherCarKeepsTheDesignsModel) {
  const Study base = Parse(
      "[study]\nkind = \"tune\"\n[controller]\nmass_estimator = \"rls\"\n"
      "[[objective.scenarios]]\nname = \"stiff\"\n\"vehicle.spring_stiffness\" = 30000\n"
      "\"vehicle.sprung_mass\" = 400\n");
  const std::vector<NamedStudy> scenarios = ReadScenarios(base);
  ASSERT_EQ(scenarios.size(), 1u);
  const SimulationConfig c = ConfigAtPoint(base, {}, &scenarios[0].study);
  EXPECT_EQ(c.vehicle.spring_stiffness, 30000.0);
  EXPECT_EQ(c.controller.model_spring_stiffness, base.config.vehicle.spring_stiffness);
  EXPECT_EQ(c.controller.mass_estimate, base.config.vehicle.sprung_mass);
}

}  // namespace
}  // namespace afcis
