#include "seaload/environment/spreading.hpp"

#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

Real Spreading::density(Real theta) const {
  if (kind == SpreadingKind::cos_2s) {
    // D = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^2s(theta/2), |theta| <= pi (Longuet-Higgins et al. 1963).
    if (std::abs(theta) > pi) return 0.0;
    const Real s = exponent;
    return std::exp(std::lgamma(s + 1) - std::lgamma(s + 0.5)) / (2 * std::sqrt(pi)) * std::pow(std::cos(theta / 2), 2 * s);
  }
  // D = Gamma(n/2+1) / (sqrt(pi) Gamma(n/2+1/2)) cos^n(theta), |theta| <= pi/2 (DNV-RP-C205 3.5.8).
  if (std::abs(theta) > pi / 2) return 0.0;
  const Real n = exponent;
  return std::exp(std::lgamma(n / 2 + 1) - std::lgamma(n / 2 + 0.5)) / std::sqrt(pi) * std::pow(std::cos(theta), n);
}

std::vector<SpreadingDirection> discretise(const Spreading& spreading, int count) {
  if (count < 1) throw InputError("the number of spreading directions must be at least 1");
  if (!(spreading.exponent > 0)) throw InputError("the spreading exponent must be positive");
  if (count == 1) return {{0.0, 1.0}};
  const Real half = spreading.kind == SpreadingKind::cos_2s ? pi : pi / 2;
  const Real width = 2 * half / count;
  std::vector<SpreadingDirection> out;
  Real total = 0;
  for (int i = 0; i < count; ++i) {
    const Real lo = -half + i * width;
    const Real w = integrate([&](Real t) { return spreading.density(t); }, lo, lo + width, 1e-12);
    out.push_back({lo + width / 2, w});
    total += w;
  }
  for (auto& d : out) d.weight /= total;
  return out;
}

}  // namespace seaload
