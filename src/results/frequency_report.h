// The outputs of a kind = "frequency" run, written from the computed responses:
//   frequency.csv  long form, one row per variant, method, output and frequency:
//                  variant,method,output,frequency_hz,gain,gain_db,phase_deg,re,im,distortion
//                  (gain_db = 20 log10 gain; phase unwrapped from the lowest frequency of
//                  each variant, method and output; distortion empty for "linear"; a
//                  sine row's frequency is the one adjusted to whole periods); rows
//                  grouped by variant, then method (linear, sine), then output
//                  (kResponseOutputList order), then frequency: bode_plot.h reads
//                  each series by its row range
//   modes.csv      variant,frequency_hz,damping,magnitude,stable,lambda_re,lambda_im,
//                  body_share,dominant_body: the closed loop's modes
//   report.md      each output's peak gain and where, the modes, the ISO 8608 RMS check
//   summary.json   the "modes" {variant: [{frequency_hz, damping, magnitude}]}, "stable"
//                  {variant: bool} and each variant's peaks, shaper and RMS check
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/json.h"
#include "road/iso8608_road.h"
#include "analysis/frequency_response.h"
#include "analysis/iso_road_rms.h"
#include "analysis/linearised_loop.h"
#include "analysis/sine_response.h"

namespace afcis {

struct FrequencyVariantResult {
  std::string name;
  nlohmann::json overrides;
  ShaperParams shaper;               // as the variant runs it (closed_loop design resolved)
  std::vector<FrequencyPoint> linear;  // empty unless the method is linear or both
  std::vector<SinePoint> sine;         // empty unless the method is sine or both
  std::vector<LoopMode> modes;
  std::optional<LoopMode> body_mode;
  bool stable = false;
  OutputRms predicted_rms{};
  SimulatedRms simulated_rms;
};

// The ISO 8608 road of the RMS check and how it ran.
struct IsoCheck {
  Iso8608Params road;
  double settle = 0.0;    // s
  double duration = 0.0;  // s, after settle
};

// Peak of |H| over a variant's points of one method: the gain and its frequency.
struct PeakGain {
  double gain = 0.0;
  double frequency_hz = 0.0;
};
PeakGain LinearPeak(const std::vector<FrequencyPoint>& points, int output);
PeakGain SinePeak(const std::vector<SinePoint>& points, int output);

std::string FrequencyCsv(const std::vector<FrequencyVariantResult>& variants);
// Per output, max - min of the unwrapped phases frequency.csv holds (degrees).
std::array<double, kResponseOutputs> PhaseSpanDeg(const std::vector<FrequencyVariantResult>& variants);
std::string ModesCsv(const std::vector<FrequencyVariantResult>& variants);

// The summary's kind-specific part (run_command adds the common keys).
nlohmann::json FrequencySummaryJson(const std::vector<FrequencyVariantResult>& variants,
                                    const IsoCheck& iso);

// report.md from the run's whole summary.json alone (FrequencySummaryJson plus
// "method", "frequencies", "sine" and the common keys), so `afcis report`
// rebuilds it.
std::string FrequencyReportMarkdown(const nlohmann::json& summary);

}  // namespace afcis
