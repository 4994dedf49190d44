// Frequency response of the full nonlinear model: at each frequency every
// variant rides the sine road zr = a sin(2 pi f t) (from t = 0), in the batched
// kernel where the variants can share a batch (sim/batch_simulator.h), the
// frequencies spread over threads. After `settle` seconds a record of N samples
// holding a whole number m of periods is taken, the frequency adjusted to
// f = m rate / N so that it does (m = max(1, ceil(f_asked * min_record)),
// N = round(m rate / f_asked)); the first harmonic of each output and of zr is
//   Y = sum_k y_k e^{-j 2 pi m k / N}  over the record,
// H = Y_output / Y_road, and the harmonic distortion is the RMS of the remainder
// (the output less its mean and its fundamental) over the fundamental's RMS:
//   sqrt(var(y) - 2 |Y|^2 / N^2) / sqrt(2 |Y|^2 / N^2)   (Parseval over whole periods).
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "sim/sampled_loop.h"
#include "sim/simulation_config.h"
#include "analysis/frequency_response.h"

namespace afcis {

struct SineSettings {
  double amplitude = 0.005;  // m, > 0
  double settle = 10.0;      // s, >= 0: discarded before the record
  double min_record = 2.0;   // s, > 0: the record holds at least this and one period
  int jobs = 1;              // threads
  std::function<bool()> stop;  // if set and true, the frequencies not started are skipped (an interrupt)
};

// The samples of one frequency's run.
struct SineRecord {
  long settle_samples = 0;
  long record_samples = 0;  // N
  long periods = 0;         // m
  double frequency_hz = 0;  // m rate / N
};

// Throws std::invalid_argument unless 0 < f < rate / 2.
SineRecord PlanSineRecord(double frequency_hz, double rate, const SineSettings& settings);

struct SinePoint {
  double requested_hz = 0.0;
  double frequency_hz = 0.0;  // adjusted to whole periods of the record
  ResponseVector h{};
  std::complex<double> reference{};  // the reference's first harmonic over the road's
  std::array<double, kResponseOutputs> distortion{};
  SimulationOutcome outcome;  // a diverged run has NaN responses
};

// result[v][i]: variant v at frequencies_hz[i]. `done` (if set) is called once per
// finished frequency, from the worker threads. The variants' road sections and
// durations are replaced; every variant must have the same controller.rate.
std::vector<std::vector<SinePoint>> SineFrequencyResponse(
    std::span<const SimulationConfig> variants, std::span<const double> frequencies_hz,
    const SineSettings& settings, const std::function<void()>& done = {});

}  // namespace afcis
