// The metrics of docs/model.md section 7, over all logged samples k = 0..N.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "sim/trace.h"

namespace afcis {

// Mode level: Welch PSD (Hann window, segment min(N+1, 4096) samples, 50 %
// overlap, one-sided density) of one trace column; the maximum in a band, in dB.
struct PsdOptions {
  TraceColumn column = TraceColumn::kSuspDefl;
  double band_low = 0.5;    // Hz, >= 0
  double band_high = 3.0;   // Hz, > band_low, <= rate / 2
  int max_segment = 4096;   // samples
};

// What a metric needs to know beyond the trace itself.
struct MetricContext {
  double rate = 1000.0;              // Hz: sample rate of the trace
  double tyre_stiffness = 190000.0;  // N/m
  double static_load = 3423.69;      // (ms + mu) g, N
  double deflection_limit = 0.06;    // m
  bool unilateral = false;           // tyre contact may be lost
  double final_reference = 0.0;      // r_end, m: reference at the last sample
  bool settling_defined = true;      // transient road (IsTransientRoad); else settling_time is NaN
  PsdOptions psd;
};

struct Metrics {
  double rms_body_acc = 0;         // m/s^2
  double peak_body_acc = 0;        // m/s^2
  double iso2631_wk_rms = 0;       // m/s^2
  double vdv = 0;                  // m/s^1.75
  double max_susp_defl = 0;        // m
  double defl_violation = 0;       // m
  double defl_violation_time = 0;  // -
  double rms_tyre_defl = 0;        // m
  double max_tyre_load_ratio = 0;  // -
  double contact_loss_time = 0;    // -
  double settling_time = 0;        // s; NaN (not reported) unless the road is transient
  double rms_current = 0;          // A
  double peak_force = 0;           // N
  double mode_psd_db = 0;          // dB re 1 unit^2/Hz
  double final_mass_estimate = 0;  // kg: M' at the last sample
};

struct MetricInfo {
  std::string_view name;
  std::string_view unit;
  double Metrics::*member;
};

inline constexpr std::array<MetricInfo, 15> kMetricTable{{
    {"rms_body_acc", "m/s^2", &Metrics::rms_body_acc},
    {"peak_body_acc", "m/s^2", &Metrics::peak_body_acc},
    {"iso2631_wk_rms", "m/s^2", &Metrics::iso2631_wk_rms},
    {"vdv", "m/s^1.75", &Metrics::vdv},
    {"max_susp_defl", "m", &Metrics::max_susp_defl},
    {"defl_violation", "m", &Metrics::defl_violation},
    {"defl_violation_time", "fraction of the run", &Metrics::defl_violation_time},
    {"rms_tyre_defl", "m", &Metrics::rms_tyre_defl},
    {"max_tyre_load_ratio", "-", &Metrics::max_tyre_load_ratio},
    {"contact_loss_time", "fraction of the run", &Metrics::contact_loss_time},
    {"settling_time", "s", &Metrics::settling_time},
    {"rms_current", "A", &Metrics::rms_current},
    {"peak_force", "N", &Metrics::peak_force},
    {"mode_psd_db", "dB", &Metrics::mode_psd_db},
    {"final_mass_estimate", "kg", &Metrics::final_mass_estimate},
}};

std::optional<MetricInfo> FindMetric(std::string_view name);

// ISO 2631-1 comfort label for a weighted RMS acceleration (m/s^2).
std::string_view ComfortLabel(double weighted_rms);

}  // namespace afcis
