#include "seaload/green/wave_term.hpp"

#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

namespace {

// PV Int_0^inf f(u) / (u - 1) du for f decaying like e^{uV}: Int_0^2 (f(u) - f(1)) / (u - 1) du
// (the principal value of Int_0^2 du/(u-1) is 0) plus Int_2^U f(u)/(u-1) du, U where e^{uV}
// has fallen below 1e-18, in pieces of half an oscillation.
Real principal_value(const std::function<Real(Real)>& f, Real X, Real V) {
  const Real f1 = f(1.0);
  Real s = integrate([&](Real u) { return std::abs(u - 1) < 1e-9 ? 0.0 : (f(u) - f1) / (u - 1); }, 0.0, 1.0, 1e-13);
  s += integrate([&](Real u) { return std::abs(u - 1) < 1e-9 ? 0.0 : (f(u) - f1) / (u - 1); }, 1.0, 2.0, 1e-13);
  const Real top = 2.0 + 42.0 / -V;
  const Real piece = std::min(2.0, pi / std::max(X, 1e-3));
  for (Real a = 2.0; a < top; a += piece) s += integrate([&](Real u) { return f(u) / (u - 1); }, a, std::min(a + piece, top), 1e-13, 1e-18);
  return s;
}

}  // namespace

WaveTerm wave_term_reference(Real X, Real V) {
  if (!(V < 0) || X < 0) throw NumericalError("wave_term_reference: needs X >= 0 and V < 0");
  WaveTerm w;
  w.value = principal_value([&](Real u) { return std::exp(u * V) * std::cyl_bessel_j(0.0, u * X); }, X, V);
  // dI/dV = PV Int u e^{uV} J0 / (u-1) = I + Int_0^inf e^{uV} J0(uX) du = I + 1/sqrt(X^2 + V^2).
  const Real rho = std::hypot(X, V);
  w.d_dv = w.value + 1 / rho;
  // dI/dX = -PV Int u e^{uV} J1(uX) / (u-1) = -(I1 + Int_0^inf e^{uV} J1(uX) du),
  // Int_0^inf e^{uV} J1(uX) du = (1 + V/rho) / X (Laplace transform of J1).
  if (X > 0) {
    const Real i1 = principal_value([&](Real u) { return std::exp(u * V) * std::cyl_bessel_j(1.0, u * X); }, X, V);
    w.d_dx = -(i1 + (1 + V / rho) / X);
  }
  return w;
}

}  // namespace seaload
