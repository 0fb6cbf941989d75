// Closed-form wave fields the tests compare with.
#pragma once
#include <cmath>
#include <complex>

#include "seaload/core/types.hpp"

namespace seaload::test {

// McCamy & Fuchs (1954): the free-surface elevation round a vertical cylinder of radius a on the
// sea bed in the incident wave e^{-ikx} of unit amplitude (e^{+i omega t}), at (r, theta):
// sum eps_m (-i)^m [J_m(kr) - J_m'(ka) / H_m'(ka) H_m(kr)] cos(m theta), H = H^(2) = J - i Y;
// `scattered_only` leaves out the incident J_m(kr) terms.
inline Complex mccamy_fuchs_elevation(Real ka, Real kr, Real theta, bool scattered_only) {
  auto H = [](int n, Real x) { return Complex(std::cyl_bessel_j(n, x), -std::cyl_neumann(n, x)); };
  auto dJ = [](int n, Real x) { return n == 0 ? -std::cyl_bessel_j(1, x) : 0.5 * (std::cyl_bessel_j(n - 1, x) - std::cyl_bessel_j(n + 1, x)); };
  auto dH = [&](int n, Real x) { return n == 0 ? -H(1, x) : 0.5 * (H(n - 1, x) - H(n + 1, x)); };
  Complex eta = 0;
  for (int n = 0; n <= 30; ++n)
    eta += (n == 0 ? 1.0 : 2.0) * std::pow(Complex(0, -1), n) * ((scattered_only ? 0.0 : std::cyl_bessel_j(n, kr)) - dJ(n, ka) / dH(n, ka) * H(n, kr)) *
           std::cos(n * theta);
  return eta;
}

}  // namespace seaload::test
