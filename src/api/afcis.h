// The public C++ API of the AFCIS workbench, installed as <afcis/afcis.h>
// (`cmake --install`, then find_package(afcis CONFIG) and afcis::afcis): the
// C++ twins of the Python package's load_study, simulate and run.
//
//   const afcis::Study study = afcis::LoadStudy("studies/paper_2008/afc.toml");
//   const afcis::Result r = afcis::Simulate(study);
//   std::cout << r.metrics.at("rms_body_acc") << " " << afcis::MetricUnit("rms_body_acc") << "\n";
//   afcis::Run("studies/sweep_mass_mismatch.toml", "out/sweep");
//
// The numbers are those of the `afcis` command line, bit for bit: the same
// reader, kernel and metrics. Errors: std::invalid_argument for bad input,
// with the message `afcis` prints before exiting with status 2 (file, line,
// key, value, allowed range); std::runtime_error for a run that failed (I/O).
// A diverged simulation is a Result with diverged = true, not an exception.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "afcis_types.h"

namespace afcis {
inline namespace api {

class Study;

// Reads and validates a study file; overrides are `afcis --set` texts
// ("controller.kp=25000"). Relative paths in the study resolve against its folder.
AFCIS_API Study LoadStudy(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// One simulation of the study's configuration (`afcis simulate`; any kind's base study).
AFCIS_API Result Simulate(const Study& study);

// Runs the study as `afcis run` does (any kind) into out_dir (empty:
// results/<study>/<run-id>), with a row in settings.results/catalog.sqlite.
AFCIS_API RunOutput Run(const Study& study, const std::filesystem::path& out_dir = {},
                        const RunSettings& settings = {});
AFCIS_API RunOutput Run(const std::filesystem::path& study_file, const std::filesystem::path& out_dir = {},
                        const RunSettings& settings = {});

// A validated study: cheap to copy (shared, immutable); made by LoadStudy.
class AFCIS_API Study {
 public:
  std::string name() const;              // study.name
  std::string kind() const;              // "simulate", "compare", "tune", "sweep", "fit", "frequency", "pareto"
  std::filesystem::path source() const;  // the study file

 private:
  explicit Study(std::shared_ptr<const bridge::StudyData> data) : data_(std::move(data)) {}
  friend Study LoadStudy(const std::filesystem::path&, const std::vector<std::string>&);
  friend Result Simulate(const Study&);
  friend RunOutput Run(const Study&, const std::filesystem::path&, const RunSettings&);

  std::shared_ptr<const bridge::StudyData> data_;
};

// The unit of a metric of Result::metrics ("m/s^2" for "rms_body_acc");
// throws std::invalid_argument for a name that is no metric.
AFCIS_API std::string MetricUnit(const std::string& metric);

// The workbench version ("0.1.0").
AFCIS_API std::string Version();

}  // namespace api
}  // namespace afcis
