// The [reproduction] section of the paper study (studies/paper_2008/compare.toml):
// the paper's reported figures and the settings of the studies beyond the paper.
//   paper                  text: the citation
//   reported_reduction_db  { variant = dB }: the paper's first-mode PSD reductions
//   reported_settling_s    s, (0, 1e4]: the paper's settling bound (default 2)
//   tune_max_evals         evaluations per start of each tuning (default 150)
//   tune_starts            starts of each tuning (default 2)
//   iso_class, iso_speed   the ISO 8608 road of the road comparison (C, 20 m/s)
//   mass_ratios            M'/ms of the mass-estimate study, each in [0, 10]
//   frequency_errors       relative shaper design-frequency errors, each in [-0.9, 5]
//   reach_max_evals        evaluations per start of the reduction-reach searches (default 150)
//   reach_starts           starts of each reduction-reach search (default 4)
//   reach_bump_height      [lower, upper] m of the bump height searched, in (0, 1] (0.02, 0.08)
#pragma once

#include <string>
#include <vector>

#include "base/json.h"
#include "study/study_file.h"

namespace afcis {

struct ReproductionSpec {
  std::string paper;
  nlohmann::json reported_reduction = nlohmann::json::object();  // variant -> dB (sorted by name)
  double reported_settling_s = 2.0;
  long tune_max_evals = 150;
  int tune_starts = 2;
  std::string iso_class = "C";
  double iso_speed = 20.0;
  std::vector<double> mass_ratios{0.5, 0.75, 1.0, 1.25, 1.5};
  std::vector<double> frequency_errors{-0.3, -0.2, -0.1, -0.05, 0.0, 0.05, 0.1, 0.2, 0.3};
  long reach_max_evals = 150;
  int reach_starts = 4;
  std::vector<double> reach_bump_height{0.02, 0.08};  // m: lower, upper
};

// Throws StudyError naming the file, line, key and rule.
ReproductionSpec ReadReproductionSpec(const Study& study);

}  // namespace afcis
