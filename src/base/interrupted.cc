#include "base/interrupted.h"

namespace afcis {

std::atomic<bool>& StopRequested() {
  static std::atomic<bool> requested{false};
  return requested;
}

}  // namespace afcis
