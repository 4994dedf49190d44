// Placeholder until the Ceres fit lands (being written in parallel): overwrite freely.
#include "app/fit_command.h"

#include <stdexcept>

namespace afcis {

nlohmann::json RunFit(const Study&, const RunContext&) {
  throw std::runtime_error("kind = \"fit\" is not available in this build");
}

}  // namespace afcis
