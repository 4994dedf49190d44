#include "road/road.h"

namespace afcis {

std::optional<RoadType> RoadTypeFromName(std::string_view name) {
  if (name == "bump") return RoadType::kBump;
  if (name == "step") return RoadType::kStep;
  if (name == "sine") return RoadType::kSine;
  if (name == "iso8608") return RoadType::kIso8608;
  if (name == "csv") return RoadType::kCsv;
  return std::nullopt;
}

const char* RoadTypeName(RoadType type) {
  switch (type) {
    case RoadType::kBump: return "bump";
    case RoadType::kStep: return "step";
    case RoadType::kSine: return "sine";
    case RoadType::kIso8608: return "iso8608";
    case RoadType::kCsv: return "csv";
  }
  return "?";
}

bool IsTransientRoad(RoadType type) {
  return type == RoadType::kBump || type == RoadType::kStep || type == RoadType::kCsv;
}

Road MakeRoad(const RoadParams& p) {
  switch (p.type) {
    case RoadType::kBump: return BumpRoad(p.bump);
    case RoadType::kStep: return StepRoad(p.step);
    case RoadType::kSine: return SineRoad(p.sine);
    case RoadType::kIso8608: return Iso8608Road(p.iso8608);
    case RoadType::kCsv: return CsvRoad(p.csv_time, p.csv_height);
  }
  return BumpRoad(p.bump);
}

Road MakeRoad(const RoadParams& p, const StageGrid& grid) {
  if (p.type == RoadType::kIso8608) return TabulatedRoad(SharedRoadTable(p.iso8608, grid));
  return MakeRoad(p);
}

}  // namespace afcis
