#include "study/estimator_overrides.h"

#include <array>

namespace afcis {

std::vector<std::string> DropEstimatorKeys(toml::table& controller, std::string_view type_name,
                                           const std::string& label) {
  constexpr std::array<std::string_view, 5> kKeys{
      "mass_estimator", "estimator_forgetting", "estimator_p0", "nn_hidden", "nn_rate"};
  std::vector<std::string> notes;
  if (type_name == "pd_afc") return notes;
  for (std::string_view key : kKeys) {
    if (!controller.contains(key)) continue;
    controller.erase(key);
    notes.push_back("controller." + std::string(key) +
                    " dropped: an online mass estimator needs controller.type = \"pd_afc\", not \"" +
                    std::string(type_name) + "\" (" + label + ")");
  }
  return notes;
}

}  // namespace afcis
