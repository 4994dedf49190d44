#include "road/csv_road.h"

#include <algorithm>

namespace afcis {

CsvRoad::CsvRoad(std::vector<double> time, std::vector<double> height)
    : time_(std::move(time)), height_(std::move(height)) {}

std::size_t CsvRoad::SegmentOf(double t) const {
  auto it = std::upper_bound(time_.begin(), time_.end(), t);
  return static_cast<std::size_t>(it - time_.begin()) - 1;
}

double CsvRoad::Height(double t) const {
  if (t < time_.front()) return 0.0;
  if (t >= time_.back()) return height_.back();
  const std::size_t i = SegmentOf(t);
  const double w = (t - time_[i]) / (time_[i + 1] - time_[i]);
  return height_[i] + w * (height_[i + 1] - height_[i]);
}

double CsvRoad::Slope(double t) const {
  if (t < time_.front() || t >= time_.back()) return 0.0;
  const std::size_t i = SegmentOf(t);
  return (height_[i + 1] - height_[i]) / (time_[i + 1] - time_[i]);
}

}  // namespace afcis
