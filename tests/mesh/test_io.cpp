// Every reader round-trips through its writer.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "seaload/core/files.hpp"
#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/mesh/operations.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

Mesh sample_mesh() {
  CylinderParameters p;
  p.radius = 2.0;
  p.draft = 3.0;
  p.lid = true;
  MeshDensity d;
  d.panel_size = 0.6;
  return generate_cylinder(p, d);  // quads and triangles, with a lid
}

void expect_same_panels(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.faces.size(), b.faces.size());
  ASSERT_EQ(a.lid_faces.size(), b.lid_faces.size());
  const auto ga = panel_geometries(a, a.faces), gb = panel_geometries(b, b.faces);
  for (size_t i = 0; i < ga.size(); ++i) {
    EXPECT_NEAR((ga[i].centroid - gb[i].centroid).norm(), 0.0, 1e-9) << "panel " << i;
    EXPECT_NEAR((ga[i].normal - gb[i].normal).norm(), 0.0, 1e-9) << "panel " << i;
    EXPECT_NEAR(ga[i].area, gb[i].area, 1e-9) << "panel " << i;
    EXPECT_EQ(corner_count(a.faces[i]), corner_count(b.faces[i]));
  }
  EXPECT_EQ(a.symmetry.about_x0, b.symmetry.about_x0);
  EXPECT_EQ(a.symmetry.about_y0, b.symmetry.about_y0);
}

// The same surface, possibly triangulated differently: compare integral properties.
void expect_same_surface(const Mesh& a, const Mesh& b) {
  const Hydrostatics ha = compute_hydrostatics(a), hb = compute_hydrostatics(b);
  EXPECT_NEAR(ha.volume, hb.volume, 1e-5 * ha.volume);
  EXPECT_NEAR(ha.wetted_area, hb.wetted_area, 1e-5 * ha.wetted_area);
  EXPECT_NEAR((ha.centre_of_buoyancy - hb.centre_of_buoyancy).norm(), 0.0, 1e-5);
  EXPECT_EQ(a.lid_faces.empty(), b.lid_faces.empty());
}

}  // namespace

TEST(MeshIO, GdfRoundTripKeepsPanelsLidAndSymmetryFlags) {
  const Mesh full = sample_mesh();
  for (Symmetry sym : {Symmetry{false, false}, Symmetry{false, true}, Symmetry{true, true}}) {
    const Mesh m = sym.any() ? keep_symmetric_part(full, sym) : full;
    std::stringstream s;
    write_gdf(m, s);
    Mesh back = read_gdf(s, "mem.gdf");
    prepare_wetted_mesh(back, "mem.gdf");
    expect_same_panels(m, back);
  }
}

TEST(MeshIO, NemohRoundTrip) {
  const Mesh m = keep_symmetric_part(sample_mesh(), {false, true});
  std::stringstream s;
  write_nemoh(m, s);
  Mesh back = read_nemoh(s, "mem.dat");
  prepare_wetted_mesh(back, "mem.dat");
  expect_same_panels(m, back);
}

TEST(MeshIO, StlRoundTripAsciiAndBinary) {
  const Mesh m = sample_mesh();
  for (bool binary : {false, true}) {
    std::stringstream s;
    write_stl(m, s, binary);
    Mesh back = read_stl(s.str(), "mem.stl");
    prepare_wetted_mesh(back, "mem.stl");
    for (const Face& f : back.faces) EXPECT_TRUE(is_triangle(f));
    expect_same_surface(m, back);
  }
}

TEST(MeshIO, FilesByExtensionAndVtk) {
  test::TempDir dir;
  const Mesh m = keep_symmetric_part(sample_mesh(), {true, true});
  for (const char* name : {"m.gdf", "m.dat", "m.stl"}) {
    write_mesh_file(m, dir / name);
    const Mesh back = read_mesh_file(dir / name, {true, true});  // expanded to the full mesh
    expect_same_surface(expand_symmetry(m), back);
  }
  write_mesh_file(m, dir / "m.vtk");
  std::ifstream vtk(dir / "m.vtk");
  std::string first;
  std::getline(vtk, first);
  EXPECT_EQ(first, "# vtk DataFile Version 3.0");
  const Mesh full = expand_symmetry(m);
  std::stringstream expected;
  expected << "POLYGONS " << full.faces.size() + full.lid_faces.size();
  const std::string text = read_file(dir / "m.vtk");
  EXPECT_NE(text.find(expected.str()), std::string::npos);
  EXPECT_NE(text.find("SCALARS lid int 1"), std::string::npos);
  test::expect_input_error([&] { write_mesh_file(m, dir / "m.obj"); }, {"unknown mesh format", ".obj"});
  EXPECT_FALSE(std::filesystem::exists(dir / "m.obj"));
}
