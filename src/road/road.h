// Road profiles of docs/model.md section 4 behind one closed set of types. The
// simulator dispatches once per run with std::visit, so evaluating zr(t) and
// dzr/dt inside the loop is a direct (inlinable) call, never a virtual one.
#pragma once

#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include "road/bump_road.h"
#include "road/csv_road.h"
#include "road/iso8608_road.h"
#include "road/sine_road.h"
#include "road/step_road.h"
#include "road/tabulated_road.h"

namespace afcis {

enum class RoadType { kBump, kStep, kSine, kIso8608, kCsv };

std::optional<RoadType> RoadTypeFromName(std::string_view name);
const char* RoadTypeName(RoadType type);

// A road that ends at rest or at a constant (bump, step, csv): a response to it
// settles, so its settling time is defined. A sine or iso8608 road excites the
// car to the end (docs/model.md section 7: no settling time there).
bool IsTransientRoad(RoadType type);

struct RoadParams {
  RoadType type = RoadType::kBump;
  BumpParams bump;
  StepParams step;
  SineParams sine;
  Iso8608Params iso8608;
  CsvRoadParams csv;
  // Samples of a csv road, loaded by the study reader from csv.path.
  std::vector<double> csv_time;    // s, strictly increasing
  std::vector<double> csv_height;  // m
  bool operator==(const RoadParams&) const = default;
};

using Road = std::variant<BumpRoad, StepRoad, SineRoad, Iso8608Road, CsvRoad, TabulatedRoad>;

// The road evaluated directly (an iso8608 road sums its sinusoids at every call).
Road MakeRoad(const RoadParams& params);
// The same road for runs on `grid`: an iso8608 road as the shared table of its
// stage-grid values (road/tabulated_road.h), the other types as MakeRoad(params).
Road MakeRoad(const RoadParams& params, const StageGrid& grid);

}  // namespace afcis
