// Numbers in catalogue JSON that give back the same double bit for bit:
// finite values as JSON numbers (nlohmann writes the shortest text that reads
// back exactly), and the non-finite ones, which JSON lacks, as the text "nan",
// "inf" or "-inf" (plain JSON would write null and lose which one it was).
#pragma once

#include <vector>

#include "base/json.h"

namespace afcis {

nlohmann::json ExactNumber(double v);
// Throws std::runtime_error for anything else than a number or those three texts.
double ExactNumberOf(const nlohmann::json& j);
nlohmann::json ExactNumbers(const std::vector<double>& values);
std::vector<double> ExactNumbersOf(const nlohmann::json& array);

}  // namespace afcis
