#include "control/input_shaper.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace afcis {

std::optional<ShaperType> ShaperTypeFromName(std::string_view name) {
  if (name == "none") return ShaperType::kNone;
  if (name == "zv") return ShaperType::kZv;
  if (name == "zvd") return ShaperType::kZvd;
  if (name == "zvdd") return ShaperType::kZvdd;
  if (name == "zvdn") return ShaperType::kZvdn;
  if (name == "ei") return ShaperType::kEi;
  return std::nullopt;
}

const char* ShaperTypeName(ShaperType type) {
  switch (type) {
    case ShaperType::kNone: return "none";
    case ShaperType::kZv: return "zv";
    case ShaperType::kZvd: return "zvd";
    case ShaperType::kZvdd: return "zvdd";
    case ShaperType::kZvdn: return "zvdn";
    case ShaperType::kEi: return "ei";
  }
  return "?";
}

namespace {

// Binomial sequence C(n, j) K^j / (1 + K)^n at j Td/2: zv (n=1), zvd (2), zvdd (3).
ImpulseSequence Binomial(int n, double k, double half_period) {
  ImpulseSequence seq;
  const double norm = std::pow(1.0 + k, n);
  double binom = 1.0;
  for (int j = 0; j <= n; ++j) {
    seq.push_back({j * half_period, binom * std::pow(k, j) / norm});
    binom = binom * (n - j) / (j + 1);
  }
  return seq;
}

}  // namespace

ImpulseSequence DesignShaper(const ShaperMode& mode) {
  if (mode.type == ShaperType::kNone) return {{0.0, 1.0}};
  const double root = std::sqrt(1.0 - mode.damping * mode.damping);
  const double k = std::exp(-mode.damping * std::numbers::pi / root);
  const double half_period = 0.5 / (mode.frequency * root);
  switch (mode.type) {
    case ShaperType::kZv: return Binomial(1, k, half_period);
    case ShaperType::kZvd: return Binomial(2, k, half_period);
    case ShaperType::kZvdd: return Binomial(3, k, half_period);
    case ShaperType::kZvdn: return Binomial(mode.order, k, half_period);
    case ShaperType::kEi: {
      const double v = mode.tolerance;
      return {{0.0, (1.0 + v) / 4.0}, {half_period, (1.0 - v) / 2.0},
              {2.0 * half_period, (1.0 + v) / 4.0}};
    }
    case ShaperType::kNone: break;
  }
  return {{0.0, 1.0}};
}

ImpulseSequence Convolve(const ImpulseSequence& a, const ImpulseSequence& b) {
  ImpulseSequence out;
  out.reserve(a.size() * b.size());
  for (const Impulse& x : a)
    for (const Impulse& y : b) out.push_back({x.time + y.time, x.amplitude * y.amplitude});
  std::sort(out.begin(), out.end(),
            [](const Impulse& l, const Impulse& r) { return l.time < r.time; });
  // Merge impulses that land on the same time (within 1 ns).
  ImpulseSequence merged;
  for (const Impulse& imp : out) {
    if (!merged.empty() && std::abs(imp.time - merged.back().time) < 1e-9) {
      merged.back().amplitude += imp.amplitude;
    } else {
      merged.push_back(imp);
    }
  }
  return merged;
}

ImpulseSequence DesignShaper(const ShaperParams& params) {
  ImpulseSequence seq = DesignShaper(params.primary);
  for (const ShaperMode& mode : params.extra_modes) seq = Convolve(seq, DesignShaper(mode));
  return seq;
}

double ResidualVibration(const ImpulseSequence& sequence, double omega, double zeta) {
  const double omega_d = omega * std::sqrt(1.0 - zeta * zeta);
  const double t_last = sequence.back().time;
  double c = 0.0;
  double s = 0.0;
  for (const Impulse& imp : sequence) {
    // exp(zeta omega (t_j - t_N)) keeps the terms bounded for long sequences.
    const double decay = std::exp(zeta * omega * (imp.time - t_last));
    c += imp.amplitude * decay * std::cos(omega_d * imp.time);
    s += imp.amplitude * decay * std::sin(omega_d * imp.time);
  }
  return std::sqrt(c * c + s * s);
}

}  // namespace afcis
