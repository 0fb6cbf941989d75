// The wave term of the infinite-depth free-surface Green function (time factor e^{+i omega t}):
//   G = 1/r + 1/r1 + K F(X, V),  F = 2 I(X, V) - 2 pi i e^V J0(X),
//   I(X, V) = PV Int_0^inf e^{uV} J0(uX) / (u - 1) du,
// with K = omega^2/g, X = K R (horizontal distance), V = K (z + zeta) <= 0, r1 the distance to the
// image point (Wehausen & Laitone 1960, eq. 13.17, conjugated for e^{+i omega t}).
#pragma once
#include "seaload/core/types.hpp"

namespace seaload {

struct WaveTerm {
  Real value = 0;  // I(X, V)
  Real d_dx = 0;   // dI/dX
  Real d_dv = 0;   // dI/dV
};

// Slow reference evaluator by direct quadrature along the real axis, the pole removed by
// subtraction; for V < 0 (both points below the free surface). Accurate to about 1e-9; for tests.
WaveTerm wave_term_reference(Real X, Real V);

}  // namespace seaload
