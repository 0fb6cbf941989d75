#include <gtest/gtest.h>

#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/operations.hpp"
#include "mesh_fixtures.hpp"
#include "test_util.hpp"

using namespace seaload;

TEST(Clipping, WholeSphereIsCutToItsImmersedPart) {
  // A whole sphere of radius 1 centred 0.3 above the origin, then cut at z = 0: the result is
  // the spherical cap below the waterline, whose volume is pi h^2 (3R - h) / 3 with h = 0.7.
  SphereParameters whole;
  whole.radius = 1.0;
  whole.centre_z = -2.0;  // generated fully submerged...
  MeshDensity d;
  d.panel_size = 0.05;
  Mesh m = generate_sphere(whole, d);
  for (Vec3& v : m.vertices) v.z() += 2.3;  // ...then lifted so its centre is at z = +0.3
  const int changed = clip_at_waterline(m);
  EXPECT_GT(changed, 0);
  EXPECT_TRUE(open_edges(m).empty());
  for (const Vec3& v : m.vertices) EXPECT_LE(v.z(), 0.0);
  const Real h = 0.7, exact = pi * h * h * (3 - h) / 3;
  EXPECT_NEAR(enclosed_volume(m) / exact, 1.0, 2e-3);
  // The same cap generated directly agrees to the discretisation error.
  SphereParameters cap;
  cap.centre_z = 0.3;
  EXPECT_NEAR(enclosed_volume(generate_sphere(cap, d)) / exact, 1.0, 2e-3);
}

TEST(Merging, DuplicateVerticesAreMergedAndDegeneratePanelsDropped) {
  Mesh m;
  m.vertices = {{0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {1, 1, -1 + 1e-12}, {0, 1, -1}, {0, 0, -1}};
  m.faces = {{0, 1, 2, 4}, {5, 1, 3, 4}, {0, 1, 5, -1}};  // the last collapses to a line
  merge_duplicate_vertices(m);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.faces.size(), 2u);
  EXPECT_EQ(m.faces[0], m.faces[1]);
}

TEST(Symmetry, DetectedKeptAndExpanded) {
  const Mesh full = test::box_mesh(6, 2, 1.5, 0.4);
  const Symmetry s = detect_symmetry(full);
  EXPECT_TRUE(s.about_x0);
  EXPECT_TRUE(s.about_y0);
  const Mesh quarter = keep_symmetric_part(full, {true, true});
  EXPECT_EQ(quarter.faces.size() * 4, full.faces.size());
  const Mesh back = expand_symmetry(quarter);
  EXPECT_EQ(back.faces.size(), full.faces.size());
  EXPECT_EQ(back.vertices.size(), full.vertices.size());
  EXPECT_NEAR(enclosed_volume(back), 18.0, 1e-9);
  EXPECT_TRUE(open_edges(quarter).empty());  // the cut along the symmetry planes is not a hole

  // Shifted off the plane x = 0, the box is no longer symmetric about it.
  Mesh shifted = full;
  for (Vec3& v : shifted.vertices) v.x() += 0.1;
  EXPECT_FALSE(detect_symmetry(shifted).about_x0);
  EXPECT_TRUE(detect_symmetry(shifted).about_y0);
  test::expect_input_error([&] { keep_symmetric_part(shifted, {true, true}); }, {"not symmetric about x = 0"});
}

TEST(Orientation, ConsistentAndOutwardPerConnectedPart) {
  // Two separate boxes with a few panels flipped in each: both parts end up pointing out.
  const Mesh a = test::box_mesh(1, 1, 1, 0.5);
  Mesh m = a;
  const int nv = static_cast<int>(a.vertices.size());
  for (const Vec3& v : a.vertices) m.vertices.push_back(v + Vec3(5, 0, 0));
  for (Face f : a.faces) {
    for (int k = 0; k < 4; ++k) f[k] += nv;
    m.faces.push_back({f[3], f[2], f[1], f[0]});  // second box entirely inward
  }
  m.faces[0] = {m.faces[0][3], m.faces[0][2], m.faces[0][1], m.faces[0][0]};  // one panel of the first
  EXPECT_GT(orient_normals(m), static_cast<int>(a.faces.size()) / 2);
  EXPECT_NEAR(enclosed_volume(m), 2.0, 1e-12);
  for (const Face& f : m.faces) {
    const PanelGeometry g = panel_geometry(m, f);
    const Vec3 centre(g.centroid.x() > 2.5 ? 5 : 0, 0, -0.5);
    EXPECT_GT(g.normal.dot(g.centroid - centre), 0.0);
  }
  EXPECT_EQ(mesh_quality(m).components, 2);
}
