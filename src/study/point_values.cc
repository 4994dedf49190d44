#include "study/point_values.h"

#include "study/study_keys.h"

namespace afcis {

void ApplyPointValues(SimulationConfig& config, const PointValues& point) {
  for (const KeyValue& kv : point) {
    if (kv.text) SetText(config, kv.path, *kv.text);
    else SetNumber(config, kv.path, kv.number);
  }
}

}  // namespace afcis
