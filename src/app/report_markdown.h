// report.md of a run from its own files, one renderer per kind
// (results/<kind>_report.h): `afcis run` writes it after summary.json, and
// `afcis report RUN_DIR` rebuilds the same file from the same files, reading
// nothing outside RUN_DIR. Every kind reads summary.json alone; the paper
// reproduction (a compare study with [reproduction]) also reads the run's
// resolved study.toml (its sections quote the study's car and settings).
// std::nullopt when it cannot be rebuilt from those: a paper study whose roads
// come from CSV files (they live outside RUN_DIR).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "base/json.h"

namespace afcis {

std::optional<std::string> ReportMarkdownOf(const nlohmann::json& summary, const std::filesystem::path& run_dir);

}  // namespace afcis
