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
