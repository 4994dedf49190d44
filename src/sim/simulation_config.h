// Everything one simulation needs, as plain values (the resolved study file).
#pragma once

#include "control/controller_params.h"
#include "control/input_shaper.h"
#include "model/actuator_params.h"
#include "model/presets.h"
#include "model/vehicle_params.h"
#include "road/road.h"

#include <string_view>

namespace afcis {

enum class Integrator { kRk4, kCvode };

struct SimulationParams {
  double duration = 5.0;  // s, > 0: samples k = 0..N, N = duration * rate
  Integrator integrator = Integrator::kRk4;
  int substeps = 2;       // RK4 steps per control period, 1..1000
  double rtol = 1e-10;    // CVODE relative tolerance, (0, 1e-2]; 1e-8 left 1e-5 relative error
};

struct SimulationConfig {
  Preset preset = Preset::kZain2008;
  VehicleParams vehicle;
  ActuatorParams<double> actuator;
  ControllerParams controller;
  ShaperParams shaper;
  RoadParams road;
  SimulationParams simulation;

  // N, the index of the last sample.
  long SampleCount() const;
};

// Sets the controller's model of the spring and damper (ControllerParams::
// model_spring_stiffness, model_damping) to config.vehicle's, as the study does
// for its design car. A configuration built by hand that runs an online mass
// estimator calls this once its vehicle is the design car (or sets both itself).
void MatchControllerModel(SimulationConfig& config);

// The sample and RK4 stage times of a run of `config`.
StageGrid StageGridOf(const SimulationConfig& config);

// The road every simulation of `config` runs on: with RK4 an iso8608 road is the
// shared stage-grid table (road/tabulated_road.h; exact at the stage times,
// interpolated at a shaper impulse's shifted times), with CVODE and for the other
// road types MakeRoad(config.road).
Road MakeSimulationRoad(const SimulationConfig& config);

// Whether a study key, as a tuning or sweep variable, changes the road or its
// stage grid (road.*, simulation.*, controller.rate): then the points cannot
// share one road and each builds its own.
bool KeyChangesSimulationRoad(std::string_view key_path);

}  // namespace afcis
