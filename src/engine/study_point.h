// A study at one point of a run (docs/model.md "Derived values, variables and
// scenarios"): the one place where a point's configuration is made, for every
// kind and front end (tune, sweep, Pareto, compare variants, Python).
//
//   design     = base study + the scenario's own controller and shaper keys + the point,
//                on the base [vehicle] and [actuator]; then the design rule
//                (study/design_rule.h) on every key left derived (the point's keys are given)
//   simulated  = the scenario's plant and road + the point, with the design's
//                controller and shaper
//
// So a point with another kp has the shaper derived from that kp, and a payload
// scenario runs the controller designed for the nominal car (M' stays the nominal
// mass unless an online estimator follows it).
#pragma once

#include <vector>

#include "sim/sampled_loop.h"
#include "sim/simulation_config.h"
#include "study/point_values.h"
#include "study/study_file.h"
#include "study/study_variants.h"

namespace afcis {

// The configuration simulated at `point` (scenario: nullptr for the base study
// itself, else one of its [[objective.scenarios]]). Throws DesignError when a
// derived value is not valid at the point, StudyError-free otherwise: the point's
// values are range-checked by SetNumber (std::invalid_argument).
SimulationConfig ConfigAtPoint(const Study& base, const PointValues& point,
                               const Study* scenario = nullptr);

// The simulate study of that point as the workbench writes it back (tuned.toml,
// scenarios/*/tuned.toml, front/NNN.toml, knee.toml): config = ConfigAtPoint, every
// derived value explicit (commented "derived from ... at this point"), a closed-loop
// design written as its fixed result, the other kinds' sections dropped. Reading
// ResolvedStudyToml of it back gives the same configuration bit for bit.
Study StudyAtPoint(const Study& base, const PointValues& point, const Study* scenario = nullptr);

// ConfigAtPoint for each scenario of a tune or Pareto study (TuneSpec::scenarios).
std::vector<SimulationConfig> ScenarioConfigsAtPoint(const Study& base,
                                                     const std::vector<NamedStudy>& scenarios,
                                                     const PointValues& point);

// The outcome reported for a point ConfigAtPoint refused (DesignError): not
// simulated, counted as diverged at t = 0 with fault kNoDesign.
SimulationOutcome NoDesignOutcome();

}  // namespace afcis
