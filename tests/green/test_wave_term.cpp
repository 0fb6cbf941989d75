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

TEST(WaveTerm, ProductionEvaluatorMatchesTheReference) {
  // Over the (X, V) domain the free-surface Green function meets: value and gradient to 1e-8
  // absolute (the functions are of order 1 here).
  Real worst = 0;
  for (Real X : {0.0, 0.01, 0.2, 1.0, 2.5, 7.0, 9.0, 17.0})
    for (Real V : {-0.2, -0.5, -1.5, -4.0, -10.0, -25.0}) {
      const WaveTerm r = wave_term_reference(X, V), f = wave_term(X, V);
      worst = std::max({worst, std::abs(r.value - f.value), std::abs(r.d_dv - f.d_dv), std::abs(r.d_dx - f.d_dx)});
      EXPECT_NEAR(f.value, r.value, 1e-8) << X << " " << V;
      EXPECT_NEAR(f.d_dv, r.d_dv, 1e-8) << X << " " << V;
      EXPECT_NEAR(f.d_dx, r.d_dx, 1e-7) << X << " " << V;
    }
  RecordProperty("worst_difference", std::to_string(worst));
  // On the free surface itself (V = 0) the integral term vanishes: I = -pi/2 (H0 + Y0).
  EXPECT_NEAR(wave_term(2.0, 0.0).value, -pi / 2 * (struve_h0(2.0) + std::cyl_neumann(0.0, 2.0)), 1e-14);
}
