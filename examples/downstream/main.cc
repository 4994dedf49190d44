// simulate_study STUDY.toml [key=value ...]: loads a study through the
// installed afcis library, simulates it once and prints its RMS body
// acceleration with the unit, as `afcis simulate` computes it.
#include <afcis/afcis.h>

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s STUDY.toml [key=value ...]\n", argv[0]);
    return 2;
  }
  try {
    const std::vector<std::string> overrides(argv + 2, argv + argc);
    const afcis::Study study = afcis::LoadStudy(argv[1], overrides);
    const afcis::Result result = afcis::Simulate(study);
    // %.17g: the double as summary.json stores it (it reads back to the same bits).
    std::printf("%s: rms_body_acc = %.17g %s%s\n", study.name().c_str(), result.metrics.at("rms_body_acc"),
                afcis::MetricUnit("rms_body_acc").c_str(), result.diverged ? " (diverged)" : "");
    return result.diverged ? 1 : 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
