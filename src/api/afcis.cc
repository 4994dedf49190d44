// The public API over the bridge (bridge.h says why the two files).
#include "api/afcis.h"

#include "api/bridge.h"

namespace afcis {
inline namespace api {

std::string Study::name() const { return bridge::NameOf(*data_); }
std::string Study::kind() const { return bridge::KindOf(*data_); }
std::filesystem::path Study::source() const { return bridge::SourceOf(*data_); }

Study LoadStudy(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return Study(bridge::LoadData(file, overrides));
}

Result Simulate(const Study& study) { return bridge::SimulateData(*study.data_); }

RunOutput Run(const Study& study, const std::filesystem::path& out_dir, const RunSettings& settings) {
  return bridge::RunData(*study.data_, out_dir, settings);
}

RunOutput Run(const std::filesystem::path& study_file, const std::filesystem::path& out_dir,
              const RunSettings& settings) {
  return Run(LoadStudy(study_file), out_dir, settings);
}

std::string MetricUnit(const std::string& metric) { return bridge::UnitOf(metric); }

std::string Version() { return AFCIS_VERSION; }

}  // namespace api
}  // namespace afcis
