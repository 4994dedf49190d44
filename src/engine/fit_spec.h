// The [fit] section of a `kind = "fit"` study, read and checked, and the
// reference traces it names, loaded and checked (tuners/hydraulic_fit.h fits them).
//
// A reference trace is a CSV file with a time_s column and named signal columns;
// a trace written by `afcis simulate` (docs/model.md section 6) is one as it is.
// Time must be strictly increasing and uniform (every step within 1e-9
// relative of the mean step); cells must be finite numbers (csv_table.h).
// Paths are relative to the study file's directory.
//
// [fit] keys (every key is checked; unknown keys are errors):
//   mode           "actuator" (default) | "vehicle"
//                  actuator: the pressure and spool equations driven by the
//                    measured current_a (held over each sample period) and the
//                    measured piston velocity (piston_vel_mps, else body_vel_mps -
//                    wheel_vel_mps, a cubic spline between samples).
//                  vehicle: the closed loop re-simulated with RK4 from a study's
//                    configuration (vehicle, controller, road, shaper, duration,
//                    rate, substeps) with the candidate parameters; the trace must
//                    have that simulation's sample grid. Use it for traces whose
//                    inputs are noisy: the measured inputs of actuator mode are
//                    assumed exact (output-error least squares).
//   traces         non-empty array of trace files, each "data/a.csv" or
//                  { path = "data/a.csv", study = "data/gen_a.toml" }; `study`
//                  (vehicle mode only) names the study whose configuration made
//                  the trace, default the fit study itself. Fitted jointly.
//   holdout        array like traces (default []): evaluated with the fitted
//                  parameters, not fitted; their RMS residuals are reported.
//   parameters     non-empty array of distinct names from "alpha", "beta",
//                  "gamma", "valve_time_constant", "valve_gain" (required). They
//                  start at the study's [actuator] values (which must be > 0:
//                  the fit is in log space); the others are held there.
//   signal         the measured signal to fit, weight 1 (default "force_n"), or
//   [[fit.signals]] name = "force_n", weight = 1.0 (> 0), one table per signal;
//                  not both. actuator: force_n | pressure_pa | spool_m;
//                  vehicle: any trace column but time_s, road_m, reference_m.
//                  Residuals are (model - measured) / RMS(measured), times sqrt(weight).
//   loss           "none" (default) | "huber" | "cauchy": robust loss per sample
//   loss_scale     (0, 1e6], default 0.05: where the robust loss bends, in units
//                  of the signal's RMS (0.05 = residuals beyond 5 % are outliers)
//   jacobian       "autodiff" (default, ceres::Jet through the integrator) | "numeric"
//                  (central differences, for comparison)
//   lower_factor   (0, 1], default 1e-2 \  bounds start * factor, within the
//   upper_factor   [1, 1e6], default 1e2 /  [actuator] key's own range
//   max_iterations integer in [1, 10000], default 100
//   substeps       integer in [1, 1000], default 2: RK4 steps per sample period
//                  (actuator mode; vehicle mode uses simulation.substeps)
//   initial_state  "trace" (default) | "rest" (actuator mode): pl(t0) from
//                  pressure_pa (else force_n / area, else 0) and xv(t0) from spool_m
//                  (else 0), or pl = xv = 0 (a trace that starts at rest, with noise)
//
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "study/study_file.h"
#include "tuners/hydraulic_fit.h"

namespace afcis {

// One entry of fit.traces or fit.holdout.
struct FitTraceSource {
  std::string label;                        // the path as written
  std::filesystem::path file;               // resolved against the study's directory
  std::optional<std::filesystem::path> study;  // vehicle mode: the study that made the trace
  const toml::node* node = nullptr;  // for messages
  std::string where;                 // "fit.traces[0]"
};

struct FitSpec {
  FitMode mode = FitMode::kActuator;
  std::vector<FitTraceSource> traces, holdout;
  std::vector<HydraulicParameter> parameters;
  std::vector<std::pair<TraceColumn, double>> signals;  // column, weight
  FitLoss loss = FitLoss::kNone;
  double loss_scale = 0.05;
  FitJacobian jacobian = FitJacobian::kAutodiff;
  double lower_factor = 1e-2, upper_factor = 1e2;
  int max_iterations = 100;
  int substeps = 2;
  bool initial_from_trace = true;
};

// Throws StudyError naming the file, line, key and rule.
FitSpec ReadFitSpec(const Study& study);

struct FitTraces {
  std::vector<ReferenceTrace> traces, holdout;
  std::vector<std::string> warnings;  // e.g. a trace study that integrates with CVODE
};

// Reads every trace of spec.traces and spec.holdout (and, in vehicle mode, the
// study that made each); throws StudyError at the first bad file, cell or grid.
FitTraces LoadFitTraces(const Study& study, const FitSpec& spec);

}  // namespace afcis
