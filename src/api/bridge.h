// Between the public API (afcis.h, afcis.cc) and the workbench's own types:
// bridge.cc is the one file that includes both the library's internal headers
// and the public result types, and afcis.cc the one that sees the public
// afcis::Study. The two Study classes are different types with one spelling
// (the public one in afcis' inline namespace api), so no file may see both.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "api/afcis_types.h"

namespace afcis::inline api::bridge {

std::shared_ptr<const StudyData> LoadData(const std::filesystem::path& file,
                                          const std::vector<std::string>& overrides);
std::string NameOf(const StudyData& study);
std::string KindOf(const StudyData& study);
std::filesystem::path SourceOf(const StudyData& study);
Result SimulateData(const StudyData& study);
RunOutput RunData(const StudyData& study, const std::filesystem::path& out_dir, const RunSettings& settings);
std::string UnitOf(const std::string& metric);

}  // namespace afcis::api::bridge
