#include <gtest/gtest.h>

#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "mesh_fixtures.hpp"
#include "test_util.hpp"

using namespace seaload;

TEST(Mass, ItemsCombineByTheParallelAxisTheorem) {
  // Two point masses: 1000 kg at (1, 0, 0), 3000 kg at (-1, 0, 2); worked by hand.
  const MassProperties m = combine_mass_items({{"a", 1000, {1, 0, 0}, Mat3::Zero()}, {"b", 3000, {-1, 0, 2}, Mat3::Zero()}});
  EXPECT_DOUBLE_EQ(m.mass, 4000);
  EXPECT_NEAR((m.centre_of_gravity - Vec3(-0.5, 0, 1.5)).norm(), 0, 1e-12);
  EXPECT_NEAR(m.inertia_about_cog(0, 0), 3000, 1e-9);
  EXPECT_NEAR(m.inertia_about_cog(1, 1), 6000, 1e-9);
  EXPECT_NEAR(m.inertia_about_cog(2, 2), 3000, 1e-9);
  EXPECT_NEAR(m.inertia_about_cog(0, 2), 3000, 1e-9);  // -sum m dx dz
  EXPECT_NEAR(m.inertia_about_cog(0, 1), 0, 1e-9);
  // An item's own inertia adds as it is.
  const MassProperties one = combine_mass_items({{"c", 10, {0, 0, 0}, inertia_from_radii_of_gyration(10, {1, 2, 3})}});
  EXPECT_NEAR(one.inertia_about_cog(2, 2), 90, 1e-12);
  test::expect_input_error([] { combine_mass_items({}); }, {"empty"});
}

TEST(Mass, RigidBodyMassMatrixAboutAnotherPoint) {
  MassProperties m;
  m.mass = 2.0;
  m.centre_of_gravity = Vec3(0, 0, -1);
  m.inertia_about_cog = inertia_from_radii_of_gyration(2.0, {1, 1, 1});
  const Mat6 M = rigid_body_mass_matrix(m, Vec3::Zero());
  EXPECT_NEAR((M - M.transpose()).norm(), 0, 1e-14);
  // Surge acceleration at a CoG 1 m below the reference point gives a pitch moment r x F = -m.
  EXPECT_NEAR(M(4, 0), -2.0, 1e-14);
  EXPECT_NEAR(M(3, 1), 2.0, 1e-14);
  EXPECT_NEAR(M(3, 3), 2.0 * (1 + 1), 1e-14);  // I_G + m d^2
  EXPECT_NEAR(M(5, 5), 2.0, 1e-14);
}

TEST(Stability, RestoringIsRhoGVTimesGmAndMetacentricHeights) {
  const Mesh mesh = test::box_mesh(4, 2, 1, 0.25);
  HydrostaticsOptions o;
  o.reference_point = Vec3(0, 0, 0.2);  // at the CoG
  const Hydrostatics h = compute_hydrostatics(mesh, o);
  MassProperties m;
  m.mass = h.water.density * h.volume;
  m.centre_of_gravity = Vec3(0, 0, 0.2);
  const Stability s = compute_stability(h, m);
  // GM = KB + BM - KG with KB, KG from the keel: 0.5 + (L B^3/12)/V - 1.2.
  EXPECT_NEAR(s.gm_transverse, 0.5 + (4.0 * 8 / 12) / 8 - 1.2, 1e-12);
  EXPECT_NEAR(s.gm_longitudinal, 0.5 + (2.0 * 64 / 12) / 8 - 1.2, 1e-12);
  const Real rgv = h.water.density * h.water.gravity * h.volume;
  EXPECT_NEAR(s.restoring(3, 3), rgv * s.gm_transverse, 1e-6);
  EXPECT_NEAR(s.restoring(4, 4), rgv * s.gm_longitudinal, 1e-6);
  EXPECT_NEAR(s.mass_imbalance, 0.0, 1e-14);
  // With a balanced mass, C44 does not depend on the reference point's height.
  o.reference_point = Vec3(0, 0, -3.0);
  const Stability s2 = compute_stability(compute_hydrostatics(mesh, o), m);
  EXPECT_NEAR(s2.restoring(3, 3), s.restoring(3, 3), 1e-6);
  // A CoG off the CoB shows in the imbalance report and in C46/C56.
  m.centre_of_gravity = Vec3(0.3, -0.1, 0.2);
  m.mass *= 1.1;
  const Stability s3 = compute_stability(h, m);
  EXPECT_NEAR(s3.mass_imbalance, 0.1, 1e-12);
  EXPECT_NEAR(s3.cog_cob_offset.x(), 0.3, 1e-12);
  EXPECT_NEAR(s3.cog_cob_offset.y(), -0.1, 1e-12);
  EXPECT_NEAR(s3.restoring(3, 5), m.mass * h.water.gravity * 0.3, 1e-6);  // -rho g V xB + m g xG (xB = 0)
  EXPECT_NEAR(s3.restoring(4, 5), m.mass * h.water.gravity * -0.1, 1e-6);
}
