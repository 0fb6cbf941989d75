// The wave part of the translating-pulsating source (deep water): the Green function of the
// Neumann-Kelvin problem of a body moving at speed U in +x while oscillating at the encounter
// frequency omega (time factor e^{+i omega t}; in the body's frame the stream is -U in x and the
// free-surface condition (i omega - U d/dx)^2 phi + g dphi/dz = 0 on z = 0):
//   G = 1/r - 1/r1 + H,
//   H = (g / pi) Int_{-pi}^{pi} dtheta PV Int_0^inf k e^{k V} e^{i k (X cos th + Y sin th)} / D dk + residues,
//   D(k, th) = g k - (omega - k U cos th)^2,
// X = x - xi, Y = y - eta, V = z + zeta < 0 (Wehausen & Laitone 1960, sec. 13; Newman 1978). The
// radiation condition (omega -> omega - i eps) takes each real root k_j of D as -i pi sign(sigma_j)
// times its residue, sigma_j = omega - k_j U cos th the root's frequency in the fluid's frame.
// With tau = U omega / g < 1/4 every direction has two real roots; above 1/4 the directions with
// 1 + 4 tau cos th < 0 have none. At U = 0, H = 2/r1 + K F(KR, KV) (wave_term.hpp).
#pragma once
#include <Eigen/Dense>
#include <complex>

#include "seaload/core/types.hpp"

namespace seaload {

struct TranslatingPulsatingTerm {
  Complex value{0};
  Eigen::Matrix<Complex, 3, 1> gradient = Eigen::Matrix<Complex, 3, 1>::Zero();  // d/dx, d/dy, d/dz of the field point
  Complex d2_dx2{0};
};

// Slow reference evaluator by direct quadrature over th and k (real roots subtracted on windows
// symmetric about them, close ones together, complex ones near the axis as an arctangent; the
// 1/sqrt singularity where the roots meet taken away by th = th* + c u^2), for V < 0 and
// |tau| = |U omega / g| <= 0.22 or 0.27 <= |tau| <= 2 (the neighbourhood of 1/4, where the roots
// meet at th = pi, is not covered). About 0.3 s; for tests and for checking faster forms;
// NumericalError outside that domain.
TranslatingPulsatingTerm translating_pulsating_reference(Real X, Real Y, Real V, Real omega, Real U, Real gravity);

}  // namespace seaload
