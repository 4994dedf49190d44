#include "base/json.h"

#include <stdexcept>

namespace afcis {

void JsonCheckFailed() { throw std::out_of_range("JSON: a key or element it needs is missing"); }

}  // namespace afcis
