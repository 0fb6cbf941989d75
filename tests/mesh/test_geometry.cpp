#include <gtest/gtest.h>

#include "seaload/mesh/mesh.hpp"

using namespace seaload;

TEST(PanelGeometry, FlatQuadAndTriangle) {
  Mesh m;
  // Unit square in z = -1, counter-clockwise seen from below (the fluid under a deck): normal -z.
  m.vertices = {{0, 0, -1}, {0, 1, -1}, {1, 1, -1}, {1, 0, -1}, {2, 0, -1}};
  const PanelGeometry q = panel_geometry(m, {0, 1, 2, 3});
  EXPECT_NEAR(q.area, 1.0, 1e-14);
  EXPECT_NEAR((q.normal - Vec3(0, 0, -1)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((q.centroid - Vec3(0.5, 0.5, -1)).norm(), 0.0, 1e-14);
  EXPECT_EQ(q.warp, 0.0);
  EXPECT_NEAR(q.aspect_ratio, 1.0, 1e-14);
  const PanelGeometry t = panel_geometry(m, {3, 2, 4, -1});
  EXPECT_NEAR(t.area, 0.5, 1e-14);
  EXPECT_NEAR((t.centroid - Vec3(4.0 / 3, 1.0 / 3, -1)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(t.aspect_ratio, std::sqrt(2.0), 1e-14);
}

TEST(PanelGeometry, WarpedQuadUsesItsMeanPlane) {
  Mesh m;
  const Real w = 0.1;  // corners alternately w above and below the plane z = 0
  m.vertices = {{0, 0, w}, {1, 0, -w}, {1, 1, w}, {0, 1, -w}};
  const PanelGeometry g = panel_geometry(m, {0, 1, 2, 3});
  EXPECT_NEAR((g.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(g.area, 1.0, 1e-14);  // area projected on the mean plane
  EXPECT_NEAR(g.warp, w, 1e-14);
  EXPECT_NEAR((g.centroid - Vec3(0.5, 0.5, 0)).norm(), 0.0, 1e-14);
  // The centroid does not depend on which corner comes first.
  const PanelGeometry rotated = panel_geometry(m, {1, 2, 3, 0});
  EXPECT_NEAR((rotated.centroid - g.centroid).norm(), 0.0, 1e-14);
}
