// Rankine panel integrals against closed forms, a peer code's published values, finite
// differences and the far-field Gauss rule.
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/green/rankine.hpp"

using namespace seaload;

namespace {
// The two adjacent 0.2 m squares of the peer consistency test (reference more_checks.md), at
// z = -0.5, corners ordered counter-clockwise about +z.
FlatPanel square(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  FlatPanel p = make_flat_panel({a, b, c, d});
  return p.normal.z() > 0 ? p : make_flat_panel({d, c, b, a});
}
}  // namespace

TEST(Rankine, PeerValuesAndTheSquareClosedForm) {
  const FlatPanel p0 = square({-0.6, -0.2, -0.5}, {-0.6, -0.4, -0.5}, {-0.8, -0.4, -0.5}, {-0.8, -0.2, -0.5});
  const FlatPanel p1 = square({-0.6, 0, -0.5}, {-0.6, -0.2, -0.5}, {-0.8, -0.2, -0.5}, {-0.8, 0, -0.5});
  // Square of side s seen from its centre: 2 s ln(3 + 2 sqrt 2) = 0.70510 for s = 0.2.
  EXPECT_NEAR(rankine_exact(p0, p0.centroid).potential, 2 * 0.2 * std::log(3 + 2 * std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(rankine_exact(p0, p0.centroid).potential, 0.70509887, 1e-7);
  EXPECT_NEAR(rankine_exact(p0, p1.centroid).potential, 0.20760995, 1e-7);
  EXPECT_NEAR(rankine_exact(p1, p0.centroid).potential, 0.20760995, 1e-7);
}

TEST(Rankine, GradientIsTheDerivativeOfThePotentialAndJumpsByFourPi) {
  const FlatPanel p = make_flat_panel({{0, 0, -1}, {1.0, 0.1, -1}, {0.9, 1.2, -0.9}, {-0.1, 0.8, -1.05}});
  for (const Vec3& P : {Vec3(0.3, 0.4, -0.7), Vec3(2.0, -1.0, -1.3), Vec3(0.5, 0.5, -1.2), Vec3(1.1, 0.2, -0.95)}) {
    const PanelIntegral I = rankine_exact(p, P);
    const Real e = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Vec3 d = Vec3::Zero();
      d[k] = e;
      const Real fd = (rankine_exact(p, P + d).potential - rankine_exact(p, P - d).potential) / (2 * e);
      EXPECT_NEAR(I.gradient[k], fd, 1e-6) << "component " << k;
    }
  }
  // Just off the panel's centre the normal derivative tends to -2 pi on the normal's side and
  // +2 pi on the other: the source-density jump of 4 pi.
  const Real above = rankine_exact(p, p.centroid + 1e-9 * p.normal).gradient.dot(p.normal);
  const Real below = rankine_exact(p, p.centroid - 1e-9 * p.normal).gradient.dot(p.normal);
  EXPECT_NEAR(above, -2 * pi, 1e-6);
  EXPECT_NEAR(below, 2 * pi, 1e-6);
  EXPECT_NEAR(rankine_exact(p, p.centroid).gradient.dot(p.normal), -2 * pi, 1e-12);  // on the panel: the normal's side
}

TEST(Rankine, CoplanarPointBesideThePanelHasNoSolidAngle) {
  // A point in the panel's plane but outside it: the normal velocity is the in-plane limit, with no
  // 2 pi jump (coplanar neighbours occur in any mesh with flat parts).
  const FlatPanel p = make_flat_panel({{0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {0, 1, -1}});
  const Vec3 beside(1.7, 0.4, -1.0);
  const Real e = 1e-7;
  const Real fd = (rankine_exact(p, beside + Vec3(0, 0, e)).potential - rankine_exact(p, beside - Vec3(0, 0, e)).potential) / (2 * e);
  EXPECT_NEAR(rankine_exact(p, beside).gradient.z(), fd, 1e-6);
  EXPECT_NEAR(rankine_exact(p, beside).gradient.z(), 0.0, 1e-9);
}

TEST(Rankine, FarFieldGaussRuleAgreesWithTheExactIntegral) {
  const FlatPanel p = make_flat_panel({{0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {0, 1, -1}});
  for (Real dist : {4.5, 8.0, 20.0}) {
    const Vec3 P = p.centroid + dist * p.diameter * Vec3(0.6, 0.0, -0.8);
    const PanelIntegral exact = rankine_exact(p, P), gauss = rankine(p, P);
    EXPECT_NEAR(gauss.potential / exact.potential, 1.0, 2e-5) << dist;
    EXPECT_NEAR((gauss.gradient - exact.gradient).norm() / exact.gradient.norm(), 0.0, 2e-4) << dist;
  }
  // Very far: the panel is a point source of strength = area.
  const Vec3 P(0.5, 0.5, -1001);
  EXPECT_NEAR(rankine_exact(p, P).potential, 1.0 / 1000, 1e-9);
}
