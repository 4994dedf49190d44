#include "analysis/frequency_response.h"

#include <Eigen/LU>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "base/number_text.h"

namespace afcis {

std::string_view ResponseOutputName(ResponseOutput output) {
  switch (output) {
    case ResponseOutput::kBodyDisp: return "body_disp";
    case ResponseOutput::kBodyAcc: return "body_acc";
    case ResponseOutput::kSuspDefl: return "susp_defl";
    case ResponseOutput::kTyreDefl: return "tyre_defl";
  }
  return "?";
}

std::string_view ResponseOutputUnit(ResponseOutput output) {
  return output == ResponseOutput::kBodyAcc ? "(m/s^2)/m" : "m/m";
}

std::complex<double> ShaperTransfer(const ImpulseSequence& shaper, double omega) {
  std::complex<double> s{};
  for (const Impulse& imp : shaper) s += imp.amplitude * std::polar(1.0, -omega * imp.time);
  return s;
}

std::vector<FrequencyPoint> LinearFrequencyResponse(const LinearisedLoop& loop,
                                                    const ImpulseSequence& shaper,
                                                    ReferenceType reference,
                                                    std::span<const double> frequencies_hz) {
  using Complex = std::complex<double>;
  const Eigen::Index nz = loop.closed_loop.rows();
  const int n = loop.plant_states;
  // Solved in balanced coordinates z = D w: the states' units span 16 orders of magnitude.
  const Eigen::VectorXd d = BalanceFactors(loop.closed_loop);
  const Eigen::MatrixXcd f_balanced =
      (d.cwiseInverse().asDiagonal() * loop.closed_loop * d.asDiagonal()).cast<Complex>();
  const Eigen::MatrixXcd c_balanced = (loop.outputs * d.asDiagonal()).cast<Complex>();
  const Eigen::VectorXcd e_balanced = (d.cwiseInverse().asDiagonal() * loop.reference_input).cast<Complex>();
  std::vector<FrequencyPoint> points;
  points.reserve(frequencies_hz.size());
  for (const double f : frequencies_hz) {
    if (!(std::isfinite(f) && f > 0.0))
      throw std::invalid_argument("frequency response: frequency = " + FormatNumber(f) +
                                  " Hz: must be finite and > 0");
    const double omega = 2.0 * std::numbers::pi * f;
    const Complex s = reference == ReferenceType::kRoad ? ShaperTransfer(shaper, omega) : Complex{};
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(nz);
    rhs.head(n) = RoadInput(loop, omega);
    for (Eigen::Index i = 0; i < nz; ++i) rhs(i) /= d(i);
    rhs += e_balanced * ((loop.k_r + Complex(0.0, omega) * loop.k_dr) * s);
    const Eigen::MatrixXcd m =
        std::polar(1.0, omega * loop.period) * Eigen::MatrixXcd::Identity(nz, nz) - f_balanced;
    const Eigen::VectorXcd w = m.partialPivLu().solve(rhs);
    const Eigen::VectorXcd y = c_balanced * w;
    FrequencyPoint p;
    p.frequency_hz = f;
    for (int o = 0; o < kResponseOutputs; ++o) p.h[o] = y(o) + loop.road_feedthrough(o);
    p.reference = s;
    points.push_back(p);
  }
  return points;
}

std::vector<FrequencyPoint> LinearFrequencyResponse(const SimulationConfig& config,
                                                    std::span<const double> frequencies_hz) {
  return LinearFrequencyResponse(LineariseLoop(config), DesignShaper(config.shaper),
                                 config.controller.reference, frequencies_hz);
}

std::vector<double> LogSpacedFrequencies(double low, double high, int count) {
  if (!(low > 0.0 && high > low && std::isfinite(high) && count >= 2))
    throw std::invalid_argument("log-spaced frequencies: low = " + FormatNumber(low) +
                                ", high = " + FormatNumber(high) + ", count = " +
                                std::to_string(count) + ": need 0 < low < high and count >= 2");
  std::vector<double> f(count);
  const double step = std::log(high / low) / (count - 1);
  for (int i = 0; i < count; ++i) f[i] = low * std::exp(step * i);
  f.front() = low;
  f.back() = high;
  return f;
}

std::vector<double> UnwrappedPhaseDeg(std::span<const std::complex<double>> values) {
  std::vector<double> phase;
  phase.reserve(values.size());
  double last = std::nan("");  // the last finite phase
  for (const std::complex<double>& v : values) {
    double p = std::arg(v) * 180.0 / std::numbers::pi;
    if (p == -180.0) p = 180.0;
    if (std::isfinite(last) && std::isfinite(p)) p += 360.0 * std::round((last - p) / 360.0);
    if (std::isfinite(p)) last = p;
    phase.push_back(p);
  }
  return phase;
}

}  // namespace afcis
