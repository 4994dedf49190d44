#include "results/frequency_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/number_text.h"
#include "results/report_table.h"
#include "results/run_warnings.h"
#include "results/summary_json.h"

namespace afcis {
namespace {

using json = nlohmann::json;

std::string Cell(double v) { return std::isnan(v) ? std::string() : ExactText(v); }

double Db(double gain) { return 20.0 * std::log10(gain); }

// One series (variant, method, output) of frequency.csv.
void WriteSeries(std::ostringstream& csv, const std::string& variant, const char* method, int output,
                 const std::vector<double>& frequency, const std::vector<std::complex<double>>& h,
                 const std::vector<double>* distortion) {
  const std::vector<double> phase = UnwrappedPhaseDeg(h);
  const std::string prefix = variant + "," + method + "," +
                             std::string(ResponseOutputName(kResponseOutputList[output])) + ",";
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double gain = std::abs(h[i]);
    csv << prefix << Cell(frequency[i]) << "," << Cell(gain) << "," << Cell(Db(gain)) << ","
        << Cell(phase[i]) << "," << Cell(h[i].real()) << "," << Cell(h[i].imag()) << ","
        << (distortion ? Cell((*distortion)[i]) : std::string()) << "\n";
  }
}

std::string PeakText(const PeakGain& p) {
  if (std::isnan(p.gain)) return "n/a";
  return Sig(p.gain, 4) + " at " + Sig(p.frequency_hz, 3) + " Hz (" + Sig(Db(p.gain), 3) + " dB)";
}

std::string PeakText(const json& p) { return PeakText(PeakGain{JsonNumber(p, "gain"), JsonNumber(p, "frequency_hz")}); }

std::string ModeText(const json& m) {
  return Sig(JsonNumber(m, "frequency_hz"), 4) + " Hz, damping " + Sig(JsonNumber(m, "damping"), 3);
}

// Per output, the largest harmonic distortion over the sine points and where.
json MaxDistortionJson(const std::vector<SinePoint>& sine) {
  json j = json::object();
  for (int o = 0; o < kResponseOutputs; ++o) {
    PeakGain worst{std::nan(""), std::nan("")};
    for (const SinePoint& s : sine)
      if (!std::isnan(s.distortion[o]) && (std::isnan(worst.gain) || s.distortion[o] > worst.gain))
        worst = {s.distortion[o], s.frequency_hz};
    j[std::string(ResponseOutputName(kResponseOutputList[o]))] = {{"value", worst.gain},
                                                                  {"frequency_hz", worst.frequency_hz}};
  }
  return j;
}

json ModeJson(const LoopMode& m) {
  return {{"frequency_hz", m.frequency_hz}, {"damping", m.damping}, {"magnitude", m.magnitude}};
}

json OutputsJson(const OutputRms& values) {
  json j = json::object();
  for (int o = 0; o < kResponseOutputs; ++o)
    j[std::string(ResponseOutputName(kResponseOutputList[o]))] =
        std::isnan(values[o]) ? json(nullptr) : json(values[o]);
  return j;
}

json PeaksJson(const FrequencyVariantResult& v) {
  json peaks = json::object();
  auto add = [&](const char* method, auto peak_of) {
    json m = json::object();
    for (int o = 0; o < kResponseOutputs; ++o) {
      const PeakGain p = peak_of(o);
      m[std::string(ResponseOutputName(kResponseOutputList[o]))] = {
          {"gain", p.gain}, {"gain_db", Db(p.gain)}, {"frequency_hz", p.frequency_hz}};
    }
    peaks[method] = m;
  };
  if (!v.linear.empty()) add("linear", [&](int o) { return LinearPeak(v.linear, o); });
  if (!v.sine.empty()) add("sine", [&](int o) { return SinePeak(v.sine, o); });
  return peaks;
}

}  // namespace

PeakGain LinearPeak(const std::vector<FrequencyPoint>& points, int output) {
  PeakGain best{std::nan(""), std::nan("")};
  for (const FrequencyPoint& p : points)
    if (std::isnan(best.gain) || std::abs(p.h[output]) > best.gain) best = {std::abs(p.h[output]), p.frequency_hz};
  return best;
}

PeakGain SinePeak(const std::vector<SinePoint>& points, int output) {
  PeakGain best{std::nan(""), std::nan("")};
  for (const SinePoint& p : points) {
    const double g = std::abs(p.h[output]);
    if (!std::isnan(g) && (std::isnan(best.gain) || g > best.gain)) best = {g, p.frequency_hz};
  }
  return best;
}

std::string FrequencyCsv(const std::vector<FrequencyVariantResult>& variants) {
  std::ostringstream csv;
  csv << "variant,method,output,frequency_hz,gain,gain_db,phase_deg,re,im,distortion\n";
  for (const FrequencyVariantResult& v : variants) {
    for (int o = 0; o < kResponseOutputs; ++o) {
      if (v.linear.empty()) break;
      std::vector<double> f;
      std::vector<std::complex<double>> h;
      for (const FrequencyPoint& p : v.linear) {
        f.push_back(p.frequency_hz);
        h.push_back(p.h[o]);
      }
      WriteSeries(csv, v.name, "linear", o, f, h, nullptr);
    }
    for (int o = 0; o < kResponseOutputs; ++o) {
      if (v.sine.empty()) break;
      std::vector<double> f, distortion;
      std::vector<std::complex<double>> h;
      for (const SinePoint& p : v.sine) {
        f.push_back(p.frequency_hz);
        h.push_back(p.h[o]);
        distortion.push_back(p.distortion[o]);
      }
      WriteSeries(csv, v.name, "sine", o, f, h, &distortion);
    }
  }
  return csv.str();
}

std::array<double, kResponseOutputs> PhaseSpanDeg(const std::vector<FrequencyVariantResult>& variants) {
  std::array<double, kResponseOutputs> low, high;
  low.fill(INFINITY);
  high.fill(-INFINITY);
  auto extend = [&](int o, const std::vector<std::complex<double>>& h) {
    for (double p : UnwrappedPhaseDeg(h))
      if (std::isfinite(p)) {
        low[o] = std::min(low[o], p);
        high[o] = std::max(high[o], p);
      }
  };
  for (const FrequencyVariantResult& v : variants)
    for (int o = 0; o < kResponseOutputs; ++o) {
      std::vector<std::complex<double>> lin, sine;
      for (const FrequencyPoint& p : v.linear) lin.push_back(p.h[o]);
      for (const SinePoint& p : v.sine) sine.push_back(p.h[o]);
      extend(o, lin);
      extend(o, sine);
    }
  std::array<double, kResponseOutputs> span;
  for (int o = 0; o < kResponseOutputs; ++o) span[o] = high[o] >= low[o] ? high[o] - low[o] : 0.0;
  return span;
}

std::string ModesCsv(const std::vector<FrequencyVariantResult>& variants) {
  std::ostringstream csv;
  csv << "variant,frequency_hz,damping,magnitude,stable,lambda_re,lambda_im,body_share,dominant_body\n";
  for (const FrequencyVariantResult& v : variants)
    for (const LoopMode& m : v.modes) {
      const bool dominant = v.body_mode && v.body_mode->lambda == m.lambda;
      csv << v.name << "," << Cell(m.frequency_hz) << "," << Cell(m.damping) << "," << Cell(m.magnitude)
          << "," << (m.stable ? 1 : 0) << "," << Cell(m.lambda.real()) << "," << Cell(m.lambda.imag())
          << "," << Cell(m.body_share) << "," << (dominant ? 1 : 0) << "\n";
    }
  return csv.str();
}

json FrequencySummaryJson(const std::vector<FrequencyVariantResult>& variants, const IsoCheck& iso) {
  json modes = json::object(), stable = json::object(), list = json::array();
  for (const FrequencyVariantResult& v : variants) {
    json m = json::array();
    for (const LoopMode& mode : v.modes) m.push_back(ModeJson(mode));
    modes[v.name] = m;
    stable[v.name] = v.stable;
    const ShaperMode& p = v.shaper.primary;
    json entry{{"name", v.name},
               {"overrides", v.overrides},
               {"stable", v.stable},
               {"body_mode", v.body_mode ? ModeJson(*v.body_mode) : json(nullptr)},
               {"shaper",
                {{"type", ShaperTypeName(p.type)},
                 {"design", v.shaper.design == ShaperDesign::kClosedLoop ? "closed_loop" : "fixed"},
                 {"frequency_hz", p.frequency},
                 {"damping", p.damping}}},
               {"peaks", PeaksJson(v)},
               {"iso8608_rms",
                {{"predicted", OutputsJson(v.predicted_rms)},
                 {"simulated", OutputsJson(v.simulated_rms.rms)},
                 {"simulation_diverged", v.simulated_rms.outcome.diverged}}}};
    if (!v.sine.empty()) {
      long diverged = 0;
      for (const SinePoint& s : v.sine) diverged += s.outcome.diverged;
      entry["sine_diverged_points"] = diverged;
      entry["max_distortion"] = MaxDistortionJson(v.sine);
    }
    list.push_back(entry);
  }
  json units = json::object();
  for (ResponseOutput o : kResponseOutputList)
    units[std::string(ResponseOutputName(o))] = std::string(ResponseOutputUnit(o));
  return {{"kind", "frequency"},
          {"modes", modes},
          {"stable", stable},
          {"variants", list},
          {"gain_units", units},
          {"iso8608_check",
           {{"class", std::string(1, iso.road.road_class)},
            {"speed_mps", iso.road.speed},
            {"band_low", iso.road.band_low},
            {"band_high", iso.road.band_high},
            {"count", iso.road.count},
            {"seed", iso.road.seed},
            {"settle_s", iso.settle},
            {"duration_s", iso.duration}}}};
}

std::string FrequencyReportMarkdown(const json& summary) {
  const json& study = summary["configuration"]["study"];
  const json& variants = summary["variants"];
  const json& f = summary["frequencies"];
  std::ostringstream md;
  md << "# " << study.value("name", "") << ": frequency response\n\n";
  md << DescriptionMarkdown(summary) << WarningsMarkdown(summary.value("warnings", json::array()));
  md << "Method `" << summary.value("method", "") << "`: " << f.value("count", 0L)
     << " log-spaced frequencies from " << FormatNumber(JsonNumber(f, "low_hz")) << " to "
     << FormatNumber(JsonNumber(f, "high_hz")) << " Hz. ";
  if (summary.contains("sine"))
    md << "Sine roads of amplitude " << FormatNumber(JsonNumber(summary["sine"], "amplitude_m")) << " m, "
       << FormatNumber(JsonNumber(summary["sine"], "settle_s"))
       << " s discarded, then a record of whole periods (at least 2 s) at the frequency adjusted to fit it. ";
  md << "Gains are the complex ratio of each output's first harmonic to the road's, at the controller's "
        "samples (body acceleration in (m/s^2)/m, the others m/m). All points: `frequency.csv`; modes: "
        "`modes.csv`.\n\n![Bode plots](bode.png)\n\n## Peak gains\n\n";
  MarkdownTable peaks({"variant", "method", "body_disp", "body_acc", "susp_defl", "tyre_defl"});
  for (const json& v : variants)
    for (const char* method : {"linear", "sine"}) {
      if (!v["peaks"].contains(method)) continue;
      // An unstable loop has no steady state: its linear gains are no result.
      const bool unstable = !v.value("stable", true) && std::string(method) == "linear";
      std::vector<std::string> cells{v.value("name", ""), method};
      for (ResponseOutput o : kResponseOutputList)
        cells.push_back(unstable ? "**unstable**" : PeakText(v["peaks"][method][std::string(ResponseOutputName(o))]));
      peaks.Row(cells);
    }
  md << peaks.Render() << "\n## Closed-loop modes\n\nEigenvalues lambda of the linearised sampled-data loop, "
     << "s = ln(lambda) / T; the body mode is the stable oscillatory mode in which the body moves most "
        "relative to the wheel.\n\n";
  MarkdownTable modes({"variant", "stable", "body mode", "shaper (type, design: frequency, damping)", "all modes"});
  for (const json& v : variants) {
    std::string all;
    for (const json& m : summary["modes"][v.value("name", "")]) all += (all.empty() ? "" : "; ") + ModeText(m);
    const json& p = v["shaper"];
    const std::string shaper = p.value("type", "") == "none"
                                   ? "none"
                                   : p.value("type", "") + ", " + p.value("design", "") + ": " +
                                         Sig(JsonNumber(p, "frequency_hz"), 4) + " Hz, " +
                                         Sig(JsonNumber(p, "damping"), 3);
    modes.Row({v.value("name", ""), v.value("stable", false) ? "yes" : "**no**",
               v["body_mode"].is_object() ? ModeText(v["body_mode"]) : "none", shaper, all});
  }
  const json& iso = summary["iso8608_check"];
  const double speed = JsonNumber(iso, "speed_mps");
  md << modes.Render() << "\n## RMS on an ISO 8608 road: linear prediction and simulation\n\n"
     << "Class " << iso.value("class", "") << " at " << Sig(speed) << " m/s, band " << Sig(JsonNumber(iso, "band_low"))
     << "-" << Sig(JsonNumber(iso, "band_high")) << " cycle/m (" << Sig(speed * JsonNumber(iso, "band_low"), 3) << "-"
     << Sig(speed * JsonNumber(iso, "band_high"), 3) << " Hz). Predicted: sqrt(integral of |H(f)|^2 G(f) df) "
     << "with the road's temporal PSD G(f) = Gd(f/v)/v; simulated: the nonlinear model on the road's "
     << "realisation (" << iso.value("count", 0L) << " sinusoids, seed " << iso.value("seed", 0L) << "), RMS over "
     << Sig(JsonNumber(iso, "duration_s")) << " s after " << Sig(JsonNumber(iso, "settle_s"))
     << " s. The ratio shows how linear the loop is on this road (and the realisation's own scatter).\n\n";
  MarkdownTable rms({"variant", "body_disp (m)", "body_acc (m/s^2)", "susp_defl (m)", "tyre_defl (m)"});
  for (const json& v : variants) {
    const json& r = v["iso8608_rms"];
    std::vector<std::string> cells{v.value("name", "") + (r.value("simulation_diverged", false) ? " (diverged)" : "")};
    const bool stable = v.value("stable", true);
    for (ResponseOutput o : kResponseOutputList) {
      const std::string name(ResponseOutputName(o));
      const double predicted = JsonNumber(r["predicted"], name.c_str());
      const double simulated = JsonNumber(r["simulated"], name.c_str());
      cells.push_back(stable ? Sig(predicted, 4) + " / " + Sig(simulated, 4) + " (" + Sig(simulated / predicted, 3) + ")"
                             : "**unstable** / " + Sig(simulated, 4));
    }
    rms.Row(cells);
  }
  md << "Each cell: predicted / simulated (simulated / predicted).\n\n" << rms.Render();
  if (summary.contains("sine")) {
    md << "\n## Harmonic distortion (sine)\n\nRMS of the remainder over the fundamental's RMS, the largest over "
          "the frequencies:\n\n";
    MarkdownTable d({"variant", "body_disp", "body_acc", "susp_defl", "tyre_defl"});
    for (const json& v : variants) {
      std::vector<std::string> cells{v.value("name", "")};
      for (ResponseOutput o : kResponseOutputList) {
        const json& w = v["max_distortion"][std::string(ResponseOutputName(o))];
        const double value = JsonNumber(w, "value");
        cells.push_back(std::isnan(value) ? "n/a" : Sig(value, 3) + " at " + Sig(JsonNumber(w, "frequency_hz"), 3) + " Hz");
      }
      d.Row(cells);
    }
    md << d.Render();
  }
  return md.str();
}

}  // namespace afcis
