// The [frequency] section of a kind = "frequency" study, and its variants:
//   method     "linear" (default: the linearised sampled-data loop), "sine" (the
//              nonlinear model on sine roads) or "both"
//   low, high  Hz (0.1, 30): the grid's ends, high < controller.rate / 2 of every variant
//   count      frequencies, log-spaced (200), 2..100000
//   amplitude  m (0.005): the sine road's amplitude (sine)
//   settle     s (10): discarded before each sine record and before the ISO 8608
//              check's simulation.duration seconds
// [[variants]] as in compare (name + overrides); the passive car comes first,
// always, named "passive" (no variant may take that name).
#pragma once

#include <string>
#include <vector>

#include "study/study_file.h"
#include "study/study_variants.h"

namespace afcis {

enum class FrequencyMethod { kLinear, kSine, kBoth };

struct FrequencySpec {
  FrequencyMethod method = FrequencyMethod::kLinear;
  double low = 0.1;         // Hz
  double high = 30.0;       // Hz
  int count = 200;
  double amplitude = 0.005;  // m
  double settle = 10.0;      // s
  std::vector<NamedStudy> variants;  // the passive car first

  bool Linear() const { return method != FrequencyMethod::kSine; }
  bool Sine() const { return method != FrequencyMethod::kLinear; }
};

// "linear", "sine", "both".
const char* FrequencyMethodName(FrequencyMethod method);

// Throws StudyError naming the file, line, key, value and rule.
FrequencySpec ReadFrequencySpec(const Study& study);

}  // namespace afcis
