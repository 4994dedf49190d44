// One logged sample per control instant t_k (docs/model.md section 6), and the
// CSV form: the header in schema order, 17 significant digits per number.
//
// kTraceSchema is the one list of the columns: each column's name (with its
// unit) and member, in header order, indexed by TraceColumn. The header, the
// row's values, a column by name and a column by index all derive from it.
#pragma once

#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace afcis {

template <typename T>
struct TraceRow {
  T time_s;
  T road_m;         // zr(t_k)
  T body_disp_m;    // zs
  T body_vel_mps;   // vs
  T wheel_disp_m;   // zu
  T wheel_vel_mps;  // vu
  T pressure_pa;    // pl
  T spool_m;        // xv
  T body_acc_mps2;  // as = d(vs)/dt at x(t_k)
  T force_n;        // fa = A pl(t_k)
  T current_a;      // i_k, the command computed at t_k
  T reference_m;    // r(t_k), the (shaped) reference
  T susp_defl_m;    // zs - zu
  T tyre_defl_m;    // zu - zr
  T mass_estimate_kg;  // M'_k, the AFC mass the command at t_k used (constant unless estimated)
};

// The columns in header order.
enum class TraceColumn {
  kTime, kRoad, kBodyDisp, kBodyVel, kWheelDisp, kWheelVel, kPressure,
  kSpool, kBodyAcc, kForce, kCurrent, kReference, kSuspDefl, kTyreDefl, kMassEstimate,
};
inline constexpr int kTraceColumns = 15;

template <typename T>
struct TraceColumnSpec {
  TraceColumn column;
  std::string_view name;  // the CSV header name, unit suffixed
  std::string_view unit;  // the same unit, written out (plot axes)
  T TraceRow<T>::*member;
};

template <typename T>
inline constexpr std::array<TraceColumnSpec<T>, kTraceColumns> kTraceSchema{{
    {TraceColumn::kTime, "time_s", "s", &TraceRow<T>::time_s},
    {TraceColumn::kRoad, "road_m", "m", &TraceRow<T>::road_m},
    {TraceColumn::kBodyDisp, "body_disp_m", "m", &TraceRow<T>::body_disp_m},
    {TraceColumn::kBodyVel, "body_vel_mps", "m/s", &TraceRow<T>::body_vel_mps},
    {TraceColumn::kWheelDisp, "wheel_disp_m", "m", &TraceRow<T>::wheel_disp_m},
    {TraceColumn::kWheelVel, "wheel_vel_mps", "m/s", &TraceRow<T>::wheel_vel_mps},
    {TraceColumn::kPressure, "pressure_pa", "Pa", &TraceRow<T>::pressure_pa},
    {TraceColumn::kSpool, "spool_m", "m", &TraceRow<T>::spool_m},
    {TraceColumn::kBodyAcc, "body_acc_mps2", "m/s^2", &TraceRow<T>::body_acc_mps2},
    {TraceColumn::kForce, "force_n", "N", &TraceRow<T>::force_n},
    {TraceColumn::kCurrent, "current_a", "A", &TraceRow<T>::current_a},
    {TraceColumn::kReference, "reference_m", "m", &TraceRow<T>::reference_m},
    {TraceColumn::kSuspDefl, "susp_defl_m", "m", &TraceRow<T>::susp_defl_m},
    {TraceColumn::kTyreDefl, "tyre_defl_m", "m", &TraceRow<T>::tyre_defl_m},
    {TraceColumn::kMassEstimate, "mass_estimate_kg", "kg", &TraceRow<T>::mass_estimate_kg},
}};

constexpr bool SchemaIsInEnumOrder() {
  for (int c = 0; c < kTraceColumns; ++c)
    if (static_cast<int>(kTraceSchema<double>[c].column) != c) return false;
  return static_cast<int>(TraceColumn::kMassEstimate) + 1 == kTraceColumns;
}
static_assert(SchemaIsInEnumOrder(), "kTraceSchema must list the columns in TraceColumn order");

constexpr int Index(TraceColumn c) { return static_cast<int>(c); }

// Column c of a row.
template <typename T>
const T& Value(const TraceRow<T>& row, TraceColumn c) {
  return row.*kTraceSchema<T>[Index(c)].member;
}

// The row's values in header order.
template <typename T>
std::array<T, kTraceColumns> Columns(const TraceRow<T>& row) {
  std::array<T, kTraceColumns> values;
  for (int c = 0; c < kTraceColumns; ++c) values[c] = row.*kTraceSchema<T>[c].member;
  return values;
}

constexpr std::string_view TraceColumnName(TraceColumn c) {
  return kTraceSchema<double>[Index(c)].name;
}

constexpr std::string_view TraceColumnUnit(TraceColumn c) {
  return kTraceSchema<double>[Index(c)].unit;
}

constexpr std::optional<TraceColumn> FindTraceColumn(std::string_view name) {
  for (const auto& spec : kTraceSchema<double>)
    if (spec.name == name) return spec.column;
  return std::nullopt;
}

template <typename T>
using Trace = std::vector<TraceRow<T>>;

// "time_s,road_m,...,tyre_defl_m,mass_estimate_kg".
std::string TraceHeader();

void WriteTraceCsv(const Trace<double>& trace, std::ostream& out);

}  // namespace afcis
