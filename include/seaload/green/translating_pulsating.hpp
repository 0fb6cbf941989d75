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
#include <array>
#include <complex>
#include <functional>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

struct TranslatingPulsatingTerm {
  Complex value{0};
  Eigen::Matrix<Complex, 3, 1> gradient = Eigen::Matrix<Complex, 3, 1>::Zero();  // d/dx, d/dy, d/dz of the field point
  Complex d2_dx2{0};
};

// Slow reference evaluator by direct quadrature over th and k (real roots subtracted on windows
// symmetric about them, close ones together, complex ones near the axis as an arctangent; the
// 1/sqrt singularity where the roots meet taken away by th = th* + c u^2; just below 1/4, where
// they nearly meet against the motion, the directions graded by a sinh there; just above it, by
// a sine between the meeting directions and a cosh beyond), for V < 0 and |tau| = |U omega / g|
// <= 2 except within 1e-8 of 1/4, where H grows like ln(1 / |1 - 4 tau|). About 0.1-0.3 s; for
// tests and for checking faster forms; NumericalError outside that domain.
TranslatingPulsatingTerm translating_pulsating_reference(Real X, Real Y, Real V, Real omega, Real U, Real gravity);

// Faster evaluator, the same domain: the wavenumber integral in closed form. With
// D = -s^2 (k - k1)(k - k2), s = U cos th, the partial fractions of k^n / D leave
// J(k_j) = Int_0^inf e^{k zeta} / (k - k_j) dk, zeta = V + i (X cos th + Y sin th), which is
// e^{w} E1(w), w = k_j zeta, plus the part of the residue e^{w} the rotation of the path onto the
// ray of fastest decay sweeps (half of it, i pi sign(Im w) e^{w}, for a root on the real axis:
// the principal value); one integral over th remains (Noblesse 1982's single-integral idea),
// taken adaptively (Gauss-Kronrod, to `tolerance` of each component's integral of |f|, at most
// 1e-3) in two parts, the exponential integrals (smooth in th) and the waves (the terms in
// e^{w}: no exponential integral, but they turn many times), with cuts where either is sharp:
// where X cos th + Y sin th = 0 (a peak |V| / R wide), where a complex root's w crosses E1's cut
// or its real part vanishes, and, for the waves, about cos th = 0, where the second root's short
// waves turn ~R / |V| times near the surface (Chen & Wu 2001). Against the
// same at 1e-13: within 5e-6 up to R / |V| = 630 (V down to -0.004, tau -0.5 to 1.6), 3.2e-6 over
// 300 random points (tau -0.8 to 1.6, V -3e-3 to -3); 0.22-0.28 ms a point on average at R / |V|
// 1.5 to 6 (bench/bench_translating_pulsating, default tolerance 1e-9; 0.33-0.43 by the two
// parts' sum in one integral), tens of ms where R / |V| is in the hundreds.
TranslatingPulsatingTerm translating_pulsating(Real X, Real Y, Real V, Real omega, Real U, Real gravity, Real tolerance = 1e-9);

// The exponential integral E1(z) = Int_z^inf e^{-t} / t dt of a complex argument, principal
// branch (cut along the negative real axis; Im z = +0 takes its upper side): the power series
// for |z| <= 4 (to 30 left of the imaginary axis), the continued fraction beyond, the asymptotic
// series for |z| > 30 (A&S 5.1).
Complex exponential_integral_e1(Complex z);

}  // namespace seaload

namespace seaload {

// The box of (X, |Y|, V) a body's panel pairs span (V = z + zeta, at most v_max < 0).
struct TranslatingPulsatingBox {
  Real x_min = 0, x_max = 0, y_max = 0, v_min = 0, v_max = 0;
};

// H and its derivatives at one (omega, U) tabulated over a box by the closed-form evaluator and
// interpolated by tricubic Lagrange polynomials, for the many panel pairs of one solve. The V
// nodes are layers, each with X and Y nodes of its own depth d = |V|: fine ones d / 6 apart (H
// varies on the scale of the pairs' depth); from X = 0 and Y = 0 the steps grow by 1.25 up to the
// waves' scale (0.5 / K, K = omega^2 / g, for the radiated waves, 0.5 U^2 / g for the Kelvin
// waves) or a sixth of the box's mean depth, so a surface-piercing body's box (v_max near 0)
// stays affordable. A wave system of wavenumber k sets the fine nodes too (to 0.5 / k, not below
// |v_max| / 10) in the layers it reaches: where e^{k v_max} > 1e-3 and e^{-k (d - |v_max|)} >
// 1e-3 for the radiated waves (their share of H is all of the damping), 1e-2 for the Kelvin
// waves; deeper layers are coarse. The layers' steps grow the same way from V = v_max. On Wu & Eatock Taylor's sphere (V from -6 r to -2 r) value and gradient within
// 1.3e-3 of their largest, falling like h^3.3; on a shallow box (V from -0.5 to -0.05, X and Y
// to 0.3, Fr 0.4 on r = 0.25) within 6.3e-3 (the wake near the surface). H is even in Y (the
// gradient's y part odd), so only |Y| is tabulated. InputError when v_max >= 0 or a point falls
// outside the box; NumericalError outside the evaluator's domain.
class TranslatingPulsatingTable {
 public:
  using Points = std::function<void(const std::function<void(Real X, Real Y, Real V)>&)>;
  TranslatingPulsatingTable(const TranslatingPulsatingBox& box, Real omega, Real U, Real gravity, const Points& points = {});
  TranslatingPulsatingTerm operator()(Real X, Real Y, Real V) const;
  int nodes() const { return evaluated_; }  // the nodes evaluated

 private:
  // One V node's X and Y nodes (y's first two the mirror images of its 2nd and 3rd) and where its
  // values start.
  struct Layer {
    std::vector<Real> x, y;
    size_t offset = 0;
    int nx() const { return static_cast<int>(x.size()); }
    int ny() const { return static_cast<int>(y.size()); }
    size_t index(int ix, int iy) const { return offset + static_cast<size_t>(ix) * y.size() + static_cast<size_t>(iy); }
  };
  TranslatingPulsatingBox box_;
  std::vector<Real> v_;  // the layers' V, increasing
  std::vector<Layer> layers_;
  std::vector<std::array<Complex, 5>> values_;  // value, d/dX, d/dY, d/dV, d2/dX2; at Layer::index
  std::vector<char> covered_;  // with `points`: each layer's X-Y stencils (by their first node's index) that may be asked for
  int evaluated_ = 0;
};

}  // namespace seaload
