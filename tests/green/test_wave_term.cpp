// The reference evaluator of the wave term against closed forms and identities.
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/green/wave_term.hpp"

using namespace seaload;

TEST(WaveTermReference, OnTheVerticalAxisItIsTheExponentialIntegral) {
  // X = 0: PV Int_0^inf e^{-a u} / (u - 1) du = -e^{-a} Ei(a), a = -V.
  for (Real V : {-0.05, -0.3, -1.0, -4.0, -12.0}) EXPECT_NEAR(wave_term_reference(0, V).value, -std::exp(V) * std::expint(-V), 1e-9) << V;
}

TEST(WaveTermReference, DerivativesMatchFiniteDifferences) {
  // dI/dV and dI/dX come from closed-form identities (the free-surface condition and Laplace
  // transforms of J0, J1); central differences of the value check them independently.
  for (Real X : {0.3, 1.0, 4.0, 12.0})
    for (Real V : {-0.2, -1.0, -3.0}) {
      const WaveTerm w = wave_term_reference(X, V);
      const Real h = 1e-4;
      const Real dv = (wave_term_reference(X, V + h).value - wave_term_reference(X, V - h).value) / (2 * h);
      const Real dx = (wave_term_reference(X + h, V).value - wave_term_reference(X - h, V).value) / (2 * h);
      EXPECT_NEAR(w.d_dv, dv, 1e-6) << X << " " << V;
      EXPECT_NEAR(w.d_dx, dx, 1e-6) << X << " " << V;
    }
}

TEST(WaveTermReference, FarFieldIsAStandingBesselWavePlusTheImageCorrection) {
  // For rho = sqrt(X^2 + V^2) >> 1: I = -pi e^V Y0(X) - sum_n d^n/dV^n (1/rho) (expanding
  // 1/(u-1) = -(1 + u + ...) where e^{uV} J0 has its weight): -1/rho, then V/rho^3 and
  // (X^2 - 2V^2)/rho^5, together below (|V| + 1)/rho^3 <= 3/rho^3 at these points. The -1/rho makes
  // G -> 1/r - 1/r1 far away, as it must.
  for (Real X : {25.0, 40.0})
    for (Real V : {-1.0, -2.0}) {
      const Real rho = std::hypot(X, V);
      const Real far = -pi * std::exp(V) * std::cyl_neumann(0.0, X) - 1 / rho;
      EXPECT_NEAR(wave_term_reference(X, V).value, far, 3 / (rho * rho * rho)) << X << " " << V;
    }
}

TEST(WaveTerm, StruveFunctionsAgainstTheirIntegralRepresentations) {
  // H0(x) = (2/pi) Int_0^{pi/2} sin(x cos t) dt (A&S 12.1.7) and H1 = 2/pi - H0' (A&S 12.1.10),
  // across the switch from the series to the Laplace integral at x = 8.
  auto h0 = [](Real x) {
    Real s = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) s += std::sin(x * std::cos((i + 0.5) * (pi / 2) / n));
    return 2 / pi * s * (pi / 2) / n;
  };
  for (Real x : {0.1, 1.0, 5.0, 7.9, 8.1, 12.0, 25.0, 60.0}) {
    EXPECT_NEAR(struve_h0(x), h0(x), 1e-8) << x;
    const Real d = 1e-4;
    EXPECT_NEAR(struve_h1(x), 2 / pi - (struve_h0(x + d) - struve_h0(x - d)) / (2 * d), 1e-7) << x;
  }
}

TEST(WaveTerm, ClosedFormMatchesTheReference) {
  // Over the (X, V) domain the free-surface Green function meets: value and gradient to 1e-8
  // absolute (the functions are of order 1 here).
  Real worst = 0;
  for (Real X : {0.0, 0.01, 0.2, 1.0, 2.5, 7.0, 9.0, 17.0})
    for (Real V : {-0.2, -0.5, -1.5, -4.0, -10.0, -25.0}) {
      const WaveTerm r = wave_term_reference(X, V), f = wave_term_closed_form(X, V);
      worst = std::max({worst, std::abs(r.value - f.value), std::abs(r.d_dv - f.d_dv), std::abs(r.d_dx - f.d_dx)});
      EXPECT_NEAR(f.value, r.value, 1e-8) << X << " " << V;
      EXPECT_NEAR(f.d_dv, r.d_dv, 1e-8) << X << " " << V;
      EXPECT_NEAR(f.d_dx, r.d_dx, 1e-7) << X << " " << V;
    }
  RecordProperty("worst_difference", std::to_string(worst));
  // On the free surface itself (V = 0) the integral term vanishes: I = -pi/2 (H0 + Y0).
  EXPECT_NEAR(wave_term_closed_form(2.0, 0.0).value, -pi / 2 * (struve_h0(2.0) + std::cyl_neumann(0.0, 2.0)), 1e-14);
}

namespace {

// |a - b| relative to |b|, or absolute where |b| < 1.
Real scaled_difference(Real a, Real b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

}  // namespace

TEST(WaveTerm, TabulatedEvaluatorMatchesTheClosedFormOverTheWholeDomain) {
  // Points between the table nodes (an irrational stride) over the polar table near the origin,
  // the Cartesian table, the switch radii 1 and 20 and the far-field expansion, the free surface
  // V = 0 and the vertical axis X = 0 included: value, both derivatives and the e^V J0, e^V J1 parts.
  Real worst = 0, worst_x = 0, worst_v = 0;
  auto check = [&](Real X, Real V) {
    if (std::hypot(X, V) < 1e-6) return;
    const WaveTerm f = wave_term(X, V), r = wave_term_closed_form(X, V);
    for (Real d : {scaled_difference(f.value, r.value), scaled_difference(f.d_dx, r.d_dx), scaled_difference(f.d_dv, r.d_dv),
                   std::abs(f.ev_j0 - r.ev_j0), std::abs(f.ev_j1 - r.ev_j1)})
      if (d > worst) worst = d, worst_x = X, worst_v = V;
  };
  for (Real X = 0; X < 60; X += X < 3 ? 0.0173 : 0.0871)
    for (Real V = 0; V > -45; V -= -V < 3 ? 0.0191 : 0.0937) check(X, V);
  // Near the origin on a logarithmic ring of radii, every direction.
  for (Real lr = -9; lr < 1; lr += 0.037)
    for (Real th = 0; th <= pi / 2 + 1e-12; th += pi / 2 / 37) check(std::exp(lr) * std::sin(th), std::min(0.0, -std::exp(lr) * std::cos(th)));
  RecordProperty("worst_scaled_difference", std::to_string(worst));
  EXPECT_LT(worst, 1e-5) << "at X = " << worst_x << ", V = " << worst_v;
}

TEST(WaveTerm, TabulatedEvaluatorMatchesTheReference) {
  // The same against the independent quadrature (V < 0), closing the chain reference -> closed
  // form -> table.
  // (The reference is slow near the free surface at large X: a few points suffice, the closed
  // form's test covers the rest.)
  for (Real X : {0.0, 0.05, 0.7, 1.3, 6.2, 23.0})
    for (Real V : {-0.95, -3.3, -14.0, -30.0}) {
      const WaveTerm f = wave_term(X, V), r = wave_term_reference(X, V);
      EXPECT_LT(scaled_difference(f.value, r.value), 1e-5) << X << " " << V;
      EXPECT_LT(scaled_difference(f.d_dx, r.d_dx), 1e-5) << X << " " << V;
      EXPECT_LT(scaled_difference(f.d_dv, r.d_dv), 1e-5) << X << " " << V;
    }
}
