// One logged sample per control instant t_k (MODEL.md section 6), and the
// CSV form with the exact header order, 17 significant digits per number.
#pragma once

#include <array>
#include <iosfwd>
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
};

inline constexpr int kTraceColumns = 14;

// The row's values in header order.
template <typename T>
std::array<T, kTraceColumns> Columns(const TraceRow<T>& r) {
  return {r.time_s,        r.road_m,      r.body_disp_m, r.body_vel_mps, r.wheel_disp_m,
          r.wheel_vel_mps, r.pressure_pa, r.spool_m,     r.body_acc_mps2, r.force_n,
          r.current_a,     r.reference_m, r.susp_defl_m, r.tyre_defl_m};
}

// Column c of a row without building the whole row: kTraceMembers[c].
template <typename T>
inline constexpr std::array<T TraceRow<T>::*, kTraceColumns> kTraceMembers{
    &TraceRow<T>::time_s,        &TraceRow<T>::road_m,         &TraceRow<T>::body_disp_m,
    &TraceRow<T>::body_vel_mps,  &TraceRow<T>::wheel_disp_m,   &TraceRow<T>::wheel_vel_mps,
    &TraceRow<T>::pressure_pa,   &TraceRow<T>::spool_m,        &TraceRow<T>::body_acc_mps2,
    &TraceRow<T>::force_n,       &TraceRow<T>::current_a,      &TraceRow<T>::reference_m,
    &TraceRow<T>::susp_defl_m,   &TraceRow<T>::tyre_defl_m};

template <typename T>
using Trace = std::vector<TraceRow<T>>;

inline constexpr const char* kTraceHeader =
    "time_s,road_m,body_disp_m,body_vel_mps,wheel_disp_m,wheel_vel_mps,pressure_pa,"
    "spool_m,body_acc_mps2,force_n,current_a,reference_m,susp_defl_m,tyre_defl_m";

inline constexpr std::array<std::string_view, 14> kTraceColumnNames{
    "time_s",      "road_m",        "body_disp_m", "body_vel_mps", "wheel_disp_m",
    "wheel_vel_mps", "pressure_pa", "spool_m",     "body_acc_mps2", "force_n",
    "current_a",   "reference_m",   "susp_defl_m", "tyre_defl_m"};

void WriteTraceCsv(const Trace<double>& trace, std::ostream& out);

}  // namespace afcis
