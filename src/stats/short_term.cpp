#include "seaload/stats/short_term.hpp"

#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

ShortTermStatistics short_term_statistics(const ResponseMoments& m, Real duration_s) {
  if (!(m.m0 > 0) || !(m.m2 > 0)) throw NumericalError("the response spectrum is empty (m0 or m2 is zero)");
  ShortTermStatistics s;
  s.rms = std::sqrt(m.m0);
  s.significant_amplitude = 2 * s.rms;
  s.significant_double_amplitude = 4 * s.rms;
  s.tz = 2 * pi * std::sqrt(m.m0 / m.m2);
  s.t1 = m.m1 > 0 ? 2 * pi * m.m0 / m.m1 : 0;
  s.bandwidth = m.m4 > 0 ? std::sqrt(std::max(0.0, 1 - m.m2 * m.m2 / (m.m0 * m.m4))) : 1.0;
  s.cycles = duration_s / s.tz;
  if (s.cycles > 1) {
    const Real l = std::sqrt(2 * std::log(s.cycles));
    s.most_probable_maximum = s.rms * l;
    s.expected_maximum = s.rms * (l + 0.5772156649015329 / l);  // Euler's constant
  }
  return s;
}

Real rayleigh_exceedance(Real a, Real m0) { return a <= 0 ? 1.0 : std::exp(-a * a / (2 * m0)); }

Real rice_exceedance(Real x, Real m0, Real eps) {
  const Real s = std::sqrt(m0), r = std::sqrt(std::max(0.0, 1 - eps * eps));
  if (eps <= 0) return rayleigh_exceedance(x, m0);
  const Real eta = x / s;
  return normal_sf(eta / eps) + r * std::exp(-eta * eta / 2) * normal_cdf(r * eta / eps);
}

Real maximum_fractile(Real m0, Real cycles, Real p) {
  if (!(p > 0 && p < 1)) throw InputError("a fractile must be between 0 and 1");
  return std::sqrt(2 * m0 * std::log(cycles / -std::log(p)));
}

}  // namespace seaload
