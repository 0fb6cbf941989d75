// The production evaluator of the wave term I(X, V): three regions in rho = sqrt(X^2 + V^2).
//  - rho < 1: a table in polar variables (ln rho, theta = atan2(X, -V)) of the remainder after
//    the singular part S = -e^V [ln(rho - V) + rho] is taken off. S follows from the free-surface
//    identity dI/dV = I + 1/rho: with I = e^V f, df/dV = e^{-V}/rho = (1 - V + ...)/rho, and
//    d/dV[-ln(rho - V)] = 1/rho, d/dV[-rho] = -V/rho. What is left is O(rho^2 ln rho), smooth in ln rho.
//  - 1 <= rho < 4: a table in (X, V) with spacing 0.05, 4 <= rho <= 20 one with spacing 0.1 (the
//    functions are smooth there; the fine table keeps the cubic error of ln rho below 1e-5).
//  - rho > 20: the far-field expansion I = -pi e^V Y0(X) - sum_m m! P_m(-V/rho) / rho^{m+1}
//    (1/(u - 1) = -sum u^m away from the pole, with Int_0^inf u^m e^{-ua} J0(uX) du =
//    m! P_m(a/rho) / rho^{m+1}; the pole gives the Y0 standing wave).
// The tables hold the closed-form values (wave_term_closed_form) at the nodes; 4 x 4-point
// Lagrange interpolation. dI/dV = I + 1/rho exactly.
#include <array>
#include <cmath>
#include <vector>

#include "seaload/core/errors.hpp"
#include "green/lagrange_table.hpp"
#include "seaload/green/wave_term.hpp"

namespace seaload {

namespace {

constexpr Real near_radius = 1.0;  // below: the polar table
constexpr Real fine_radius = 4.0;  // below: the fine Cartesian table
constexpr Real far_radius = 20.0;  // beyond: the far-field expansion
constexpr Real tiny_radius = 1e-4; // below: the closed form (only where panels touch the free surface at very low frequency)

// Singular part S and dS/dX near the origin.
struct Singular {
  Real value, d_dx;
};
Singular singular_part(Real X, Real V, Real rho) {
  const Real ev = std::exp(V);
  return {-ev * (std::log(rho - V) + rho), -ev * (X / (rho * (rho - V)) + X / rho)};
}

using detail::Axis;
// Four tabulated quantities per node: I (or its remainder), dI/dX (or its remainder), e^V J0, e^V J1.
using Table = detail::LagrangeTable<Real, 4>;
using Quantities = Table::Quantities;

struct WaveTables {
  Table polar;         // (ln rho, theta)
  Table fine, coarse;  // (X, V)
  WaveTables() {
    polar.a = {std::log(tiny_radius), 0.05, 0};
    polar.a.n = static_cast<int>(std::ceil((std::log(1.25) - polar.a.lo) / polar.a.step)) + 1;
    polar.b = {0.0, pi / 2 / 60, 61};
    polar.nodes.resize(static_cast<size_t>(polar.a.n) * polar.b.n);
    for (int i = 0; i < polar.a.n; ++i)
      for (int j = 0; j < polar.b.n; ++j) {
        const Real rho = std::exp(polar.a.node(i)), th = polar.b.node(j);
        const Real X = rho * std::sin(th), V = std::min(0.0, -rho * std::cos(th));
        const WaveTerm w = wave_term_closed_form(X, V);
        const Singular s = singular_part(X, V, rho);
        polar.nodes[i * polar.b.n + j] = {w.value - s.value, w.d_dx - s.d_dx, w.ev_j0, w.ev_j1};
      }
    fine = cartesian_table(0.05, near_radius, fine_radius);
    coarse = cartesian_table(0.1, fine_radius, far_radius);
  }
  // Nodes with spacing h over [0, top] x [-top, 0], filled where a stencil of a point with
  // lo <= rho <= hi can reach.
  static Table cartesian_table(Real h, Real lo, Real hi) {
    Table t;
    const Real top = hi + 4 * h;
    t.a = {0.0, h, static_cast<int>(std::ceil(top / h)) + 1};
    t.b = {-t.a.node(t.a.n - 1), h, t.a.n};
    t.nodes.assign(static_cast<size_t>(t.a.n) * t.b.n, Quantities{0, 0, 0, 0});
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < t.a.n; ++i)
      for (int j = 0; j < t.b.n; ++j) {
        const Real X = t.a.node(i), V = std::min(0.0, t.b.node(j));
        const Real rho = std::hypot(X, V);
        if (rho < lo - 3 * h || rho > hi + 3 * h) continue;
        const WaveTerm w = wave_term_closed_form(X, V);
        t.nodes[i * t.b.n + j] = {w.value, w.d_dx, w.ev_j0, w.ev_j1};
      }
    return t;
  }
};

const WaveTables& tables() {
  static const WaveTables t;  // built on first use (about 0.1 s), thread-safe
  return t;
}

// J0, J1, Y0, Y1 for x >= 12 by Hankel's asymptotic expansion (A&S 9.2.5-9.2.10): the smallest
// term there is below 1e-10.
struct Bessel {
  Real j0, j1, y0, y1;
};
Bessel bessel_large(Real x) {
  Bessel out{};
  for (int nu = 0; nu <= 1; ++nu) {
    const Real mu = 4.0 * nu * nu;
    Real P = 0, Q = 0, term = 1;
    for (int k = 0; k < 14; ++k) {
      if (k > 0) term *= (mu - (2.0 * k - 1) * (2.0 * k - 1)) / (k * 8.0 * x);
      const int sign = (k / 2) % 2 == 0 ? 1 : -1;
      (k % 2 == 0 ? P : Q) += sign * term;
    }
    const Real chi = x - (0.5 * nu + 0.25) * pi, amp = std::sqrt(2 / (pi * x));
    const Real c = std::cos(chi), s = std::sin(chi);
    (nu == 0 ? out.j0 : out.j1) = amp * (P * c - Q * s);
    (nu == 0 ? out.y0 : out.y1) = amp * (P * s + Q * c);
  }
  return out;
}

WaveTerm far_field(Real X, Real V, Real rho) {
  // The standing wave pi e^V (Y0, Y1, J0, J1) is left out where e^V < 1e-13 (V < -30): there it is
  // below 1e-12 (|Y0|, |Y1| < 1 for X >= 1), and near the axis (X < 1, so V < -19.9) the standing
  // wave -pi e^V Y0 and its compensating part of the series are both below 1e-8 (Y0 is singular
  // at X = 0, I is not). The Bessel functions are most of the far field's cost.
  const Real ev = std::exp(V), c = -V / rho, s = X / rho;
  const Bessel b = ev < 1e-13 ? Bessel{0.0, 0.0, 0.0, 0.0}
                   : X >= 12  ? bessel_large(X)
                   : X >= 1   ? Bessel{std::cyl_bessel_j(0.0, X), std::cyl_bessel_j(1.0, X), std::cyl_neumann(0.0, X), std::cyl_neumann(1.0, X)}
                              : Bessel{std::cyl_bessel_j(0.0, X), std::cyl_bessel_j(1.0, X), 0.0, 0.0};
  // Legendre P_m(c) and P'_{m+1}(c) by the recurrences (m+1) P_{m+1} = (2m+1) c P_m - m P_{m-1},
  // P'_{m+1} = c P'_m + (m+1) P_m; terms m! P_m / rho^{m+1} and m! s P'_{m+1} / rho^{m+2}.
  Real p_prev = 0, p = 1, dp = 0;  // P_{m-1}, P_m, P'_m
  Real series = 0, series_dx = 0, factor = 1 / rho;  // factor = m! / rho^{m+1}
  for (int m = 0; m <= 12; ++m) {
    const Real dp_next = c * dp + (m + 1) * p;
    series += factor * p;
    series_dx += factor * s * dp_next / rho;
    const Real p_next = ((2 * m + 1) * c * p - m * p_prev) / (m + 1);
    p_prev = p, p = p_next, dp = dp_next;
    factor *= (m + 1) / rho;
  }
  WaveTerm w;
  w.value = -pi * ev * b.y0 - series;
  w.d_dx = pi * ev * b.y1 + series_dx;
  w.d_dv = w.value + 1 / rho;
  w.ev_j0 = ev * b.j0;
  w.ev_j1 = ev * b.j1;
  return w;
}

}  // namespace

WaveTerm wave_term(Real X, Real V) {
  if (V > 0 || X < 0) throw NumericalError("wave_term: needs X >= 0 and V <= 0");
  const Real rho = std::sqrt(X * X + V * V);
  if (rho > far_radius) return far_field(X, V, rho);
  if (rho < tiny_radius) return wave_term_closed_form(X, V);
  WaveTerm w;
  if (rho < near_radius) {
    const Quantities q = tables().polar.interpolate(std::log(rho), std::atan2(X, -V));
    const Singular s = singular_part(X, V, rho);
    w.value = q[0] + s.value;
    w.d_dx = q[1] + s.d_dx;
    w.ev_j0 = q[2];
    w.ev_j1 = q[3];
  } else {
    const Quantities q = (rho < fine_radius ? tables().fine : tables().coarse).interpolate(X, V);
    w.value = q[0];
    w.d_dx = q[1];
    w.ev_j0 = q[2];
    w.ev_j1 = q[3];
  }
  w.d_dv = w.value + 1 / rho;
  return w;
}

}  // namespace seaload
