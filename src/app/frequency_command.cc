#include "app/frequency_command.h"

#include <atomic>
#include <cmath>
#include <cstdio>

#include "base/interrupted.h"
#include "base/number_text.h"
#include "base/parallel_for.h"
#include "results/atomic_file.h"
#include "results/bode_plot.h"
#include "results/frequency_report.h"
#include "results/progress.h"
#include "results/run_warnings.h"
#include "engine/frequency_spec.h"

namespace afcis {
namespace {

using json = nlohmann::json;

// Modes for every variant, and the linear response where the method asks for it.
void RunLinear(const FrequencySpec& spec, const std::vector<double>& frequencies, int jobs,
               std::vector<FrequencyVariantResult>& out) {
  ParallelFor(static_cast<long>(out.size()), jobs, [&](long i) {
    const SimulationConfig& config = spec.variants[i].study.config;
    const LinearisedLoop loop = LineariseLoop(config);
    FrequencyVariantResult& r = out[i];
    r.modes = ClosedLoopModes(loop);
    r.body_mode = DominantBodyMode(r.modes);
    r.stable = true;
    for (const LoopMode& m : r.modes) r.stable = r.stable && m.stable;
    if (spec.Linear())
      r.linear = LinearFrequencyResponse(loop, DesignShaper(config.shaper), config.controller.reference,
                                         frequencies);
  });
}

IsoCheck IsoCheckOf(const Study& study, const FrequencySpec& spec) {
  IsoCheck iso;
  if (study.config.road.type == RoadType::kIso8608) iso.road = study.config.road.iso8608;
  iso.settle = spec.settle;
  iso.duration = study.config.simulation.duration;
  return iso;
}

EvaluationRow CatalogRow(long index, const FrequencyVariantResult& v) {
  const PeakGain body = v.linear.empty() ? SinePeak(v.sine, 0) : LinearPeak(v.linear, 0);
  bool diverged = v.simulated_rms.outcome.diverged;
  for (const SinePoint& s : v.sine) diverged = diverged || s.outcome.diverged;
  json metrics{{"peak_body_disp_gain", body.gain},
               {"peak_body_disp_hz", body.frequency_hz},
               {"stable", v.stable}};
  if (v.body_mode) {
    metrics["body_mode_hz"] = v.body_mode->frequency_hz;
    metrics["body_mode_damping"] = v.body_mode->damping;
  }
  // An unstable loop has no steady state: its linear "gain" is no result.
  return {index, 0, v.overrides.dump(), v.stable ? body.gain : std::nan(""), v.stable, diverged, metrics.dump()};
}

}  // namespace

json RunFrequency(const Study& study, const RunContext& ctx, Catalog& catalog, long run) {
  const FrequencySpec spec = ReadFrequencySpec(study);
  const std::vector<double> frequencies = LogSpacedFrequencies(spec.low, spec.high, spec.count);
  const long nv = static_cast<long>(spec.variants.size());
  std::vector<FrequencyVariantResult> results(nv);
  std::vector<SimulationConfig> configs;
  for (long i = 0; i < nv; ++i) {
    const NamedStudy& v = spec.variants[i];
    results[i].name = v.name;
    results[i].overrides = v.overrides;
    results[i].shaper = v.study.config.shaper;
    configs.push_back(v.study.config);
  }

  const long sine_units = spec.Sine() ? static_cast<long>(frequencies.size()) : 0;
  Progress progress("frequency " + study.meta.name, 2 + sine_units, ctx.quiet, ctx.interrupted);
  std::atomic<long> done{0};
  RunLinear(spec, frequencies, ctx.jobs, results);
  progress.Update(++done);
  if (spec.Sine()) {
    SineSettings settings;
    settings.amplitude = spec.amplitude;
    settings.settle = spec.settle;
    settings.jobs = ctx.jobs;
    settings.stop = [&ctx] { return ctx.Interrupted(); };
    const auto sine = SineFrequencyResponse(configs, frequencies, settings, [&] { progress.Update(++done); });
    // An interrupt between frequencies: the response is incomplete, nothing is kept.
    if (ctx.Interrupted()) throw Interrupted("frequency: stopped before every frequency of the sine dwell was run");
    for (long i = 0; i < nv; ++i) results[i].sine = sine[i];
  }
  const IsoCheck iso = IsoCheckOf(study, spec);
  const std::vector<SimulatedRms> simulated = SimulatedIsoRms(configs, iso.road, iso.settle, iso.duration);
  ParallelFor(nv, ctx.jobs, [&](long i) {
    results[i].predicted_rms = PredictedIsoRms(configs[i], iso.road);
    results[i].simulated_rms = simulated[i];
  });
  progress.Update(++done);
  progress.Finish();

  const std::filesystem::path dir = ctx.run_dir;
  WriteFileAtomically(dir / "frequency.csv", FrequencyCsv(results));
  WriteFileAtomically(dir / "modes.csv", ModesCsv(results));
  std::vector<BodeVariant> series;
  for (const FrequencyVariantResult& r : results)
    series.push_back({r.name, static_cast<int>(r.linear.size()), static_cast<int>(r.sine.size())});
  PlotBode(dir, "bode", study.meta.name + ": frequency response", "frequency.csv", series,
           PhaseSpanDeg(results));

  std::vector<EvaluationRow> rows;
  for (long i = 0; i < nv; ++i) rows.push_back(CatalogRow(i, results[i]));
  catalog.AddEvaluations(run, rows);

  json summary = FrequencySummaryJson(results, iso);
  std::vector<RunWarning> warnings;
  for (const FrequencyVariantResult& r : results)
    if (!r.stable)
      warnings.push_back({"unstable", "variant `" + r.name + "`: the closed loop is unstable (a mode of the "
                                      "linearised loop has |lambda| >= 1): its linear gains and predicted RMS "
                                      "describe no steady state"});
  for (const RunWarning& w : warnings) std::fprintf(stderr, "frequency: warning: %s\n", w.message.c_str());
  summary["warnings"] = WarningsJson(warnings);
  summary["method"] = FrequencyMethodName(spec.method);
  summary["frequencies"] = {{"low_hz", spec.low}, {"high_hz", spec.high}, {"count", spec.count}};
  if (spec.Sine()) summary["sine"] = {{"amplitude_m", spec.amplitude}, {"settle_s", spec.settle}};
  return summary;
}

}  // namespace afcis
