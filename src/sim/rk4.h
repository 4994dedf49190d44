// Classical fourth-order Runge-Kutta step of the quarter car with the valve
// current held (zero-order hold) and the road evaluated at each stage time:
//   k1 = f(x, zr(t)), k2 = f(x + h/2 k1, zr(t + h/2)), k3 = f(x + h/2 k2, zr(t + h/2)),
//   k4 = f(x + h k3, zr(t + h)),  x += h/6 (k1 + 2 k2 + 2 k3 + k4).
// Stages 2 and 3 share their road time, so the caller passes three road heights.
#pragma once

#include "model/quarter_car.h"

namespace afcis {

template <typename T>
void Rk4Step(const QuarterCar<T>& plant, State<T>& x, const T& current, double zr_start,
             double zr_mid, double zr_end, double h) {
  State<T> k1, k2, k3, k4, y;
  plant.Derivative(x, current, T(zr_start), k1);
  for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + (0.5 * h) * k1[i];
  plant.Derivative(y, current, T(zr_mid), k2);
  for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + (0.5 * h) * k2[i];
  plant.Derivative(y, current, T(zr_mid), k3);
  for (int i = 0; i < kStateSize; ++i) y[i] = x[i] + h * k3[i];
  plant.Derivative(y, current, T(zr_end), k4);
  for (int i = 0; i < kStateSize; ++i)
    x[i] += (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

// Advances the plant over one control period in `substeps` RK4 steps.
template <typename T, typename RoadT>
class Rk4Stepper {
 public:
  Rk4Stepper(const QuarterCar<T>& plant, const RoadT& road, int substeps)
      : plant_(plant), road_(road), substeps_(substeps) {}

  // x(t0) -> x(t1) with `current` held; zr_start = zr(t0) already known to the caller.
  // Returns nullptr on success (RK4 itself cannot fail; divergence is checked outside).
  const char* Advance(State<T>& x, const T& current, double t0, double t1, double zr_start) {
    const double h = (t1 - t0) / substeps_;
    double zr0 = zr_start;
    for (int j = 0; j < substeps_; ++j) {
      const double ts = t0 + j * h;
      const double zr_mid = road_.Height(ts + 0.5 * h);
      const double zr_end = road_.Height(j + 1 == substeps_ ? t1 : ts + h);
      Rk4Step(plant_, x, current, zr0, zr_mid, zr_end, h);
      zr0 = zr_end;
    }
    return nullptr;
  }

 private:
  const QuarterCar<T>& plant_;
  const RoadT& road_;
  int substeps_;
};

}  // namespace afcis
