// The plain results of the public C++ API (<afcis/afcis.h>): standard types
// only, so that a program using the installed library needs none of the
// workbench's dependencies. Units are SI; MetricUnit(name) gives a metric's.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#if defined(AFCIS_BUILDING_LIBRARY)
#define AFCIS_API __attribute__((visibility("default")))
#else
#define AFCIS_API
#endif

namespace afcis {
// The public names live in an inline namespace: `afcis::Study` in a program
// is afcis::api::Study, a class of its own beside the workbench's internal
// types of the same name (other symbols, no clash inside the library).
inline namespace api {

namespace bridge {
struct StudyData;  // the validated study itself (src/api/bridge.cc)
}  // namespace bridge

// One simulation (afcis.Result in Python, `afcis simulate` on the command line).
struct Result {
  std::string study;                     // study.name
  std::map<std::string, double> metrics;  // docs/model.md section 7 by name: "rms_body_acc" (m/s^2), ...
  bool diverged = false;                 // the run stopped early; metrics are of what ran
  std::string reason;                    // why it diverged ("" if not)
  double divergence_time_s = 0;          // s, when it diverged (0 if not)
  // Every logged sample by column name ("time_s", "body_acc_mps2", ...), as traces.csv.
  std::map<std::string, std::vector<double>> trace;
  double wall_time_s = 0;  // s, of the simulation and metrics
};

// What Run takes beyond the study and run folder (the `afcis run` options).
struct RunSettings {
  std::filesystem::path results = "results";  // the folder of catalog.sqlite
  int jobs = 0;                               // threads; 0: all cores
  std::optional<std::uint64_t> seed;          // replaces the study's seed
  bool resume = false;                        // finish an interrupted sweep, tune or pareto run
  bool quiet = true;                          // no progress line on stderr
  const std::atomic<bool>* stop = nullptr;    // set to true: stop as Ctrl-C stops `afcis run`
};

// One run (afcis.run in Python): its folder holds summary.json and report.md.
struct RunOutput {
  std::string run_id;
  std::filesystem::path run_dir;
  std::string status;        // "finished", "diverged" (a simulate study) or "interrupted"
  std::string summary_json;  // the text of run_dir/summary.json
};

}  // namespace api
}  // namespace afcis
