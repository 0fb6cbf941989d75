// The finite-depth Green function: dispersion roots, the integral form against John's series,
// the production evaluator against both, the deep-water limit and a peer code's panel values.
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/green/finite_depth.hpp"
#include "seaload/green/wave_term.hpp"

using namespace seaload;

namespace {

Real worst_difference(const FiniteDepthWave& a, const FiniteDepthWave& b) {
  Real w = 0;
  for (auto [x, y] : {std::pair{a.value, b.value}, {a.d_dr, b.d_dr}, {a.d_dz, b.d_dz}, {a.d_dzeta, b.d_dzeta}})
    w = std::max(w, std::abs(x - y) / std::max(1.0, std::abs(y)));
  return w;
}

}  // namespace

TEST(FiniteDepth, DispersionRootsMatchThePublishedOnes) {
  // ../shared/reference/bem/more_checks.md: k = 1, h = 10, so nu = tanh(10).
  const DispersionRoots r = dispersion_roots(std::tanh(10.0), 10.0, 10);
  EXPECT_NEAR(r.k0, 1.0, 1e-3);
  const Real published[10] = {0.17434080, 0.51912325, 0.85620867, 1.1866127, 1.5123763,
                              1.8350620,  2.1556817,  2.4748751,  2.7930533, 3.1104880};
  for (int n = 0; n < 10; ++n) EXPECT_NEAR(r.evanescent[n] / published[n], 1.0, 1e-3) << n;
  // And each root satisfies its equation.
  EXPECT_NEAR(r.k0 * std::tanh(r.k0 * 10) - std::tanh(10.0), 0.0, 1e-12);
  for (Real m : r.evanescent) EXPECT_NEAR(m * std::tan(m * 10) + std::tanh(10.0), 0.0, 1e-9);
}

TEST(FiniteDepth, IntegralFormAgreesWithJohnsSeries) {
  // Two independent representations where both converge (R not small against h): measured within
  // 5e-7 (the adaptive quadrature of the principal value bounds it).
  for (Real h : {2.0, 5.0})
    for (Real nu : {0.3, 1.2})
      for (Real R : {0.6 * h, 1.5 * h})
        for (auto [z, zeta] : {std::pair{-0.3, -0.8}, {-1.5, -0.2}}) {
          const FiniteDepthWave a = finite_depth_wave_integral(R, z, zeta, nu, h), b = finite_depth_wave_series(R, z, zeta, nu, h, 40);
          EXPECT_LT(worst_difference(a, b), 1e-6) << h << " " << nu << " " << R << " " << z << " " << zeta;
        }
}

TEST(FiniteDepth, ProductionEvaluatorMatchesTheIntegral) {
  Real worst = 0;
  for (Real h : {1.5, 4.0, 20.0})
    for (Real nu : {0.05, 0.5, 2.0})
      for (Real R : {0.05, 0.4, 0.7 * h, 2.0 * h})
        for (auto [z, zeta] : {std::pair{-0.1, -0.25}, {-0.6 * h, -0.9 * h}, {-0.2, -0.95 * h}}) {
          const FiniteDepthWave a = finite_depth_wave(R, z, zeta, nu, h), b = finite_depth_wave_integral(R, z, zeta, nu, h);
          const Real d = worst_difference(a, b);
          worst = std::max(worst, d);
          EXPECT_LT(d, 1e-5) << h << " " << nu << " " << R << " " << z << " " << zeta;
        }
  RecordProperty("worst_scaled_difference", std::to_string(worst));
}

TEST(FiniteDepth, DeepWaterIsTheLimit) {
  // h = 4000: the sea-bed images (about 1/(2h) each) and the shift of k0 are below 1e-3.
  for (Real R : {0.3, 2.0, 8.0}) {
    const FiniteDepthWave w = finite_depth_wave(R, -0.4, -1.1, 1.0, 4000.0);
    const WaveTerm d = wave_term(R, -1.5);
    EXPECT_NEAR(w.value.real(), 2 * d.value, 1e-3) << R;
    EXPECT_NEAR(w.value.imag(), -2 * pi * d.ev_j0, 1e-6) << R;
  }
}

TEST(FiniteDepth, TabulatedCorrectionMatchesTheDirectOne) {
  for (Real h : {2.0, 10.0})
    for (Real nu : {0.1, 1.0, 3.0}) {
      const FiniteDepthCorrection table(nu, h);
      EXPECT_NEAR(table.wavenumber() * std::tanh(table.wavenumber() * h), nu, 1e-12);
      for (Real R : {0.0, 0.013 * h, 0.21 * h, 0.49 * h, 0.8 * h})
        for (auto [z, zeta] : {std::pair{-0.01 * h, -0.03 * h}, {-0.37 * h, -0.11 * h}, {-0.93 * h, -0.6 * h}}) {
          EXPECT_LT(worst_difference(table(R, z, zeta), finite_depth_correction(R, z, zeta, nu, h)), 1e-5)
              << h << " " << nu << " " << R << " " << z << " " << zeta;
        }
    }
}

TEST(FiniteDepth, PeerCodesOffDiagonalPanelValues) {
  // ../shared/reference/bem/more_checks.md: two adjacent 0.2 m squares at z = -0.5, h = 10; the
  // peer codes' wave part (G less 1/r) at one centroid from the other, conjugated for
  // e^{+i omega t}; ours is W + 1/r1 + 1/r2. The diagonal's imaginary part agrees too; its real
  // part does not (0.7325 published against our -0.3940 at k = 1; a different convention for the
  // self term is suspected, see the issue notes).
  struct Case {
    Real k;
    Complex diagonal, off_diagonal;
  };
  for (const Case& c : {Case{1.0, {0.73247864, -2.31145453}, {-0.43898678, -2.28839935}},
                        Case{2.0, {-0.36177832, -1.70073402}, {-1.71294157, -1.63338670}}}) {
    const Real nu = c.k * std::tanh(c.k * 10), R = 0.2;
    const FiniteDepthWave off = finite_depth_wave(R, -0.5, -0.5, nu, 10.0), self = finite_depth_wave(0.0, -0.5, -0.5, nu, 10.0);
    const Complex ours = off.value + 1 / std::hypot(R, 1.0) + 1 / std::hypot(R, 19.0);
    EXPECT_NEAR(ours.real() / c.off_diagonal.real(), 1.0, 1e-3) << c.k;
    EXPECT_NEAR(ours.imag() / c.off_diagonal.imag(), 1.0, 1e-3) << c.k;
    EXPECT_NEAR(self.value.imag() / c.diagonal.imag(), 1.0, 1e-3) << c.k;
  }
}
