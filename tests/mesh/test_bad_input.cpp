// Bad mesh input: a clear error naming the file (and line), or a warning where it can be fixed.
#include <gtest/gtest.h>

#include <sstream>

#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/mesh/operations.hpp"
#include "mesh_fixtures.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {
const char* two_panel_header = "test mesh\n1.0 9.81\n0 0\n2\n";
const char* one_panel = "0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n";
}  // namespace

TEST(BadMeshInput, GdfWithTruncatedPanelList) {
  test::TempDir dir;
  test::write_text(dir / "cut.gdf", std::string(two_panel_header) + one_panel + "0 0 -2\n1 0 -2\n");
  test::expect_input_error([&] { read_mesh_file(dir / "cut.gdf"); },
                           {"cut.gdf:10", "truncated", "NPAN = 2", "panel 2 is incomplete"});
}

TEST(BadMeshInput, GdfWithNanCoordinate) {
  test::TempDir dir;
  test::write_text(dir / "nan.gdf", std::string(two_panel_header) + one_panel + "0 0 -2\n1 nan -2\n1 1 -2\n0 1 -2\n");
  test::expect_input_error([&] { read_mesh_file(dir / "nan.gdf"); }, {"nan.gdf:10", "not a finite number", "panel 2"});
}

TEST(BadMeshInput, NemohVertexIndexOutOfRange) {
  test::TempDir dir;
  test::write_text(dir / "bad.dat",
                   "2 0\n1 0 0 -1\n2 1 0 -1\n3 1 1 -1\n4 0 1 -1\n0 0. 0. 0.\n1 2 3 4\n1 2 3 99\n0 0 0 0\n");
  test::expect_input_error([&] { read_mesh_file(dir / "bad.dat"); },
                           {"bad.dat:8", "panel 2 refers to node 99", "4 nodes"});
}

TEST(BadMeshInput, StlWithZeroAreaTriangle) {
  test::TempDir dir;
  test::write_text(dir / "flat.stl",
                   "solid t\n"
                   "facet normal 0 0 -1\n outer loop\n  vertex 0 0 -1\n  vertex 0 1 -1\n  vertex 1 0 -1\n endloop\nendfacet\n"
                   "facet normal 0 0 -1\n outer loop\n  vertex 0 0 -1\n  vertex 1 1 -1\n  vertex 2 2 -1\n endloop\nendfacet\n"
                   "endsolid t\n");
  test::expect_input_error([&] { read_mesh_file(dir / "flat.stl"); }, {"flat.stl:9", "facet 2 has zero area"});
}

TEST(BadMeshInput, InwardNormalsAreFlippedWithAWarning) {
  Mesh inward = test::box_mesh(4, 2, 1, 0.5);
  for (Face& f : inward.faces) f = {f[3], f[2], f[1], f[0]};
  std::stringstream s;
  write_gdf(inward, s);
  Mesh back = read_gdf(s, "inward.gdf");
  const PreparationReport report = prepare_wetted_mesh(back, "inward.gdf");
  EXPECT_EQ(report.normals_flipped, static_cast<int>(inward.faces.size()));
  EXPECT_NEAR(enclosed_volume(back), 8.0, 1e-9);
  // Every normal now points out of the box: away from its centre (0, 0, -0.5).
  for (const Face& f : back.faces) {
    const PanelGeometry g = panel_geometry(back, f);
    EXPECT_GT(g.normal.dot(g.centroid - Vec3(0, 0, -0.5)), 0.0);
  }
}

TEST(BadMeshInput, OpenWettedSurfaceNamesTheHole) {
  Mesh m = test::box_mesh(1, 1, 1, 0.5);
  // Remove one bottom panel (all its corners at z = -1).
  for (size_t i = 0; i < m.faces.size(); ++i)
    if (panel_geometry(m, m.faces[i]).centroid.z() < -0.99) {
      m.faces.erase(m.faces.begin() + static_cast<long>(i));
      break;
    }
  test::TempDir dir;
  write_mesh_file(m, dir / "holed.gdf");
  test::expect_input_error([&] { read_mesh_file(dir / "holed.gdf"); },
                           {"holed.gdf", "not closed by the waterplane", "4 open edge(s)", "-1)"});
}

TEST(BadMeshInput, UnknownExtensionAndMissingFile) {
  test::TempDir dir;
  test::expect_input_error([&] { read_mesh_file(dir / "x.obj"); }, {"unknown mesh format '.obj'"});
  test::expect_input_error([&] { read_mesh_file(dir / "missing.gdf"); }, {"missing.gdf", "not found"});
}

TEST(BadMeshInput, DuplicatePanelIsNamed) {
  // The same panel twice (corners in another order): one surface counted twice, which would make
  // the panel solver's influence matrix singular.
  test::TempDir dir;
  test::write_text(dir / "dup.gdf", std::string(two_panel_header) + one_panel + "1 0 -1\n1 1 -1\n0 1 -1\n0 0 -1\n");
  test::expect_input_error([&] { read_mesh_file(dir / "dup.gdf"); }, {"dup.gdf", "panels 1 and 2", "same corners"});
}
