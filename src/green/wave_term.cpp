#include "seaload/green/wave_term.hpp"

#include <cmath>
#include <vector>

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
  w.ev_j0 = std::exp(V) * std::cyl_bessel_j(0.0, X);
  w.ev_j1 = std::exp(V) * std::cyl_bessel_j(1.0, X);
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

namespace {

// Gauss-Legendre nodes and weights on [0, 1], n = 32 (computed once by Newton on P_n).
struct GaussLegendre {
  std::vector<Real> x, w;
  explicit GaussLegendre(int n) {
    for (int i = 0; i < n; ++i) {
      Real z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        Real p0 = 1, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const Real p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);
        const Real dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x.push_back(0.5 * (1 - z));
      w.push_back(1.0 / ((1 - z * z) * dp * dp));
    }
  }
};

// H_nu(x) - Y_nu(x) = 2 (x/2)^nu / (sqrt(pi) Gamma(nu + 1/2)) Int_0^inf e^{-xt} (1 + t^2)^(nu - 1/2) dt
// (A&S 12.1.29), with s = x t on [0, 10] and [10, 45] by 32-point Gauss-Legendre: smooth and
// accurate to 1e-14 for x >= 8, where the power series loses digits.
Real struve_minus_neumann(int nu, Real x) {
  static const GaussLegendre gl(32);
  Real sum = 0;
  for (const auto& [lo, hi] : {std::pair{0.0, 10.0}, std::pair{10.0, 45.0}})
    for (size_t k = 0; k < gl.x.size(); ++k) {
      const Real s = lo + (hi - lo) * gl.x[k], t = s / x;
      sum += gl.w[k] * (hi - lo) * std::exp(-s) * (nu == 0 ? 1 / std::sqrt(1 + t * t) : std::sqrt(1 + t * t));
    }
  return nu == 0 ? 2 / (pi * x) * sum : 2 / pi * sum;  // the 1/x of dt = ds/x cancels x/2 for nu = 1
}

}  // namespace

Real struve_h0(Real x) {
  if (x > 8) return struve_minus_neumann(0, x) + std::cyl_neumann(0.0, x);
  // H0 = (2/pi) sum_k (-1)^k x^(2k+1) / ((2k+1)!!)^2 (A&S 12.1.3).
  Real term = x, sum = x;
  for (int k = 1; k < 200 && std::abs(term) > 1e-17 * std::abs(sum); ++k) {
    term *= -x * x / ((2.0 * k + 1) * (2.0 * k + 1));
    sum += term;
  }
  return 2 / pi * sum;
}

Real struve_h1(Real x) {
  if (x > 8) return struve_minus_neumann(1, x) + std::cyl_neumann(1.0, x);
  // H1 = (2/pi) sum_k (-1)^k x^(2k+2) / ((2k+1)!! (2k+3)!!) (A&S 12.1.3).
  Real term = x * x / 3, sum = term;
  for (int k = 1; k < 200 && std::abs(term) > 1e-17 * std::abs(sum); ++k) {
    term *= -x * x / ((2.0 * k + 1) * (2.0 * k + 3));
    sum += term;
  }
  return 2 / pi * sum;
}

WaveTerm wave_term_closed_form(Real X, Real V) {
  if (V > 0 || X < 0) throw NumericalError("wave_term_closed_form: needs X >= 0 and V <= 0");
  const Real a = -V, rho = std::hypot(X, V);
  if (rho == 0) throw NumericalError("wave_term_closed_form: singular at X = V = 0");
  WaveTerm w;
  if (X < 1e-5 * a) {
    // On the axis: I = -e^V Ei(-V); dI/dX = 0 by symmetry (the error is O(X^2)).
    w.value = -std::exp(V) * std::expint(a);
    w.d_dv = w.value + 1 / rho;
    w.ev_j0 = std::exp(V);
    return w;
  }
  // T = Int_0^a e^{-(a-s)} / sqrt(X^2 + s^2) ds and dT/dX = -X Int_0^a e^{-(a-s)} / (X^2 + s^2)^(3/2) ds,
  // with s = X sinh(u): ds / sqrt(X^2 + s^2) = du, smooth in u; split where the exponential turns.
  static const GaussLegendre gl(32);
  Real T = 0, dT = 0;
  if (a > 0) {
    const Real top = std::asinh(a / X);
    const Real knee = std::max(0.0, std::asinh(std::max(a - 8.0, 0.0) / X));  // below, e^{-(a-s)} < e^-8
    for (const auto& [lo, hi] : {std::pair{0.0, knee}, std::pair{knee, top}}) {
      if (hi <= lo) continue;
      for (size_t k = 0; k < gl.x.size(); ++k) {
        const Real u = lo + (hi - lo) * gl.x[k], ch = std::cosh(u);
        const Real e = std::exp(X * std::sinh(u) - a) * gl.w[k] * (hi - lo);
        T += e;
        dT -= e / (X * ch * ch);  // X / (X^2 + s^2)^(3/2) ds = du / (X cosh^2 u)
      }
    }
  }
  const Real ev = std::exp(V);
  const Real y0 = std::cyl_neumann(0.0, X), y1 = std::cyl_neumann(1.0, X);
  w.value = -pi / 2 * ev * (struve_h0(X) + y0) - T;
  w.d_dv = w.value + 1 / rho;  // the free-surface condition
  // d/dX (H0 + Y0) = 2/pi - H1 - Y1 (A&S 12.1.7, 9.1.28).
  w.d_dx = -pi / 2 * ev * (2 / pi - struve_h1(X) - y1) - dT;
  w.ev_j0 = ev * std::cyl_bessel_j(0.0, X);
  w.ev_j1 = ev * std::cyl_bessel_j(1.0, X);
  return w;
}

}  // namespace seaload
