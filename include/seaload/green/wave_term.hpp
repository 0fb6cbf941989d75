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
  Real ev_j0 = 0;  // e^V J0(X): the standing wave of the imaginary part
  Real ev_j1 = 0;  // e^V J1(X) (its X derivative is -e^V J1)
};

// Production evaluator: tabulated (see wave_table.cpp) with Lagrange interpolation, the
// logarithmic singularity at X = V = 0 subtracted, and the far-field expansion beyond
// sqrt(X^2 + V^2) = 20. Within 1e-5 of the closed form over the whole domain, value and gradient
// (tests); about 70 ns against 3 microseconds for the closed form.
WaveTerm wave_term(Real X, Real V);

// Newman's (1985) closed form
//   I = -pi/2 e^V [H0(X) + Y0(X)] - Int_V^0 e^{V-t} / sqrt(X^2 + t^2) dt
// (H0 Struve, Y0 Bessel of the second kind), the integral by Gauss-Legendre after t = -X sinh w;
// valid for V <= 0 including the free surface V = 0 (X > 0). Agrees with the reference to 1e-8
// (tests), about 1 microsecond; builds the table.
WaveTerm wave_term_closed_form(Real X, Real V);

// Struve functions H0, H1 (power series for x <= 8, the Laplace integral of A&S 12.1.29 beyond;
// Abramowitz & Stegun 12.1.3).
Real struve_h0(Real x);
Real struve_h1(Real x);

// Slow reference evaluator by direct quadrature along the real axis, the pole removed by
// subtraction; for V < 0 (both points below the free surface). Accurate to about 1e-9; for tests.
WaveTerm wave_term_reference(Real X, Real V);

}  // namespace seaload
