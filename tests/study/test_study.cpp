// Study files: valid ones load with their defaults resolved; bad ones fail with FILE:LINE:COL.
#include <gtest/gtest.h>

#include <limits>

#include "seaload/study/study.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {
const char* valid_study = R"(seaload_study = 1
name = "barge"

[vessel]
name = "Barge"

[vessel.generator]
shape = "box"
length = 20.0
beam = 8.0
draft = 2.5
panels = 600

[vessel.mass]
cog = [0.0, 0.0, 1.0]
radii_of_gyration = [3.0, 6.0, 6.5]

[hydrostatics]
rho = 1000.0
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}
}  // namespace

TEST(Study, ValidStudyLoadsWithDefaults) {
  test::TempDir dir;
  test::write_text(dir / "s.toml", valid_study);
  const Study s = load_study(dir / "s.toml");
  EXPECT_EQ(s.name, "barge");
  EXPECT_EQ(s.vessel->generator, "box");
  EXPECT_EQ(s.vessel->box.beam, 8.0);
  EXPECT_EQ(s.vessel->density.target_panels, 600);
  ASSERT_TRUE(s.vessel->mass.has_value());
  EXPECT_FALSE(s.vessel->mass->mass.has_value());  // rho * volume, resolved later
  EXPECT_EQ(s.hydrostatics.water.density, 1000.0);
  EXPECT_EQ(s.hydrostatics.water.gravity, default_gravity);
  EXPECT_EQ(s.hydrostatics.reference_point, Vec3(0, 0, 1));  // the CoG when none is given
  EXPECT_EQ(s.settings["hydrostatics"]["g"], default_gravity);
  EXPECT_FALSE(s.vessel->box.lid);
}

TEST(Study, UnknownKeyNamesItsLineAndTheValidKeys) {
  test::TempDir dir;
  test::write_text(dir / "s.toml", replace(valid_study, "beam = 8.0", "beam = 8.0\nbreadth = 8.0"));
  test::expect_input_error([&] { load_study(dir / "s.toml"); },
                           {"s.toml:11:1:", "unknown key 'breadth' in [vessel.generator]", "valid keys:", "beam", "draft"});
  test::write_text(dir / "t.toml", replace(valid_study, "name = \"barge\"", "name = \"barge\"\ncolour = \"red\""));
  test::expect_input_error([&] { load_study(dir / "t.toml"); }, {"t.toml:3:1:", "unknown key 'colour';", "vessel"});
}

TEST(Study, WrongTypeMissingMeshNegativeDraftAndMisplacedSections) {
  test::TempDir dir;
  test::write_text(dir / "a.toml", replace(valid_study, "length = 20.0", "length = \"twenty\""));
  test::expect_input_error([&] { load_study(dir / "a.toml"); },
                           {"a.toml:9:10:", "'length' in [vessel.generator] must be a number, found a string"});
  test::write_text(dir / "b.toml", "seaload_study = 1\nname = \"m\"\n[vessel]\nmesh = \"hull.gdf\"\n");
  test::expect_input_error([&] { load_study(dir / "b.toml"); }, {"b.toml:4:8:", "'mesh' in [vessel]", "hull.gdf", "does not exist"});
  test::write_text(dir / "c.toml", replace(valid_study, "draft = 2.5", "draft = -2.5"));
  test::expect_input_error([&] { load_study(dir / "c.toml"); }, {"c.toml:11:9:", "'draft'", "must be > 0, found -2.5"});
  test::write_text(dir / "d.toml", std::string(valid_study) + "\n[operability]\npolar = true\n");
  test::expect_input_error([&] { load_study(dir / "d.toml"); }, {"d.toml:21:1:", "[operability] limits the study's responses: it needs a [responses] section"});
  test::write_text(dir / "e.toml", replace(valid_study, "seaload_study = 1", "seaload_study = 2"));
  test::expect_input_error([&] { load_study(dir / "e.toml"); }, {"e.toml:1:17:", "reads version 1"});
  test::write_text(dir / "f.toml", replace(valid_study, "[hydrostatics]", "[hydrostatics"));
  test::expect_input_error([&] { load_study(dir / "f.toml"); }, {"f.toml:18:14:"});
  test::write_text(dir / "g.toml", replace(valid_study, "cog = [0.0, 0.0, 1.0]", "cog = [0.0, 1.0]"));
  test::expect_input_error([&] { load_study(dir / "g.toml"); }, {"g.toml:15:7:", "'cog'", "three numbers", "found an array of 2"});
  test::expect_input_error([&] { load_study(dir / "none.toml"); }, {"none.toml", "not found"});
}

TEST(Study, MeshPathIsRelativeToTheStudyAndItemsGiveTheTotals) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "meshes");
  test::write_text(dir / "meshes" / "hull.gdf", "x\n1 9.81\n0 0\n1\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n");
  test::write_text(dir / "s.toml", R"(seaload_study = 1
name = "items"
[vessel]
mesh = "meshes/hull.gdf"
[[vessel.mass.items]]
name = "hull"
mass = 1000.0
position = [1.0, 0.0, 0.0]
[[vessel.mass.items]]
name = "deckhouse"
mass = 3000.0
position = [-1.0, 0.0, 2.0]
)");
  const Study s = load_study(dir / "s.toml");
  EXPECT_EQ(s.vessel->mesh_file, std::filesystem::absolute(dir / "meshes" / "hull.gdf"));
  ASSERT_TRUE(s.vessel->mass->mass.has_value());
  EXPECT_EQ(*s.vessel->mass->mass, 4000.0);
  EXPECT_NEAR((s.vessel->mass->centre_of_gravity - Vec3(-0.5, 0, 1.5)).norm(), 0.0, 1e-12);
  test::write_text(dir / "t.toml", R"(seaload_study = 1
name = "items"
[vessel]
mesh = "meshes/hull.gdf"
[vessel.mass]
mass = 5.0
[[vessel.mass.items]]
name = "hull"
mass = 1000.0
position = [1.0, 0.0, 0.0]
)");
  test::expect_input_error([&] { load_study(dir / "t.toml"); }, {"t.toml:6:8:", "'mass'", "cannot be given together"});
}

TEST(Study, WaterDepthTakesInfinityAsTheReadmeWritesIt) {
  // The README's [hydrodynamics] block says `depth = inf` (TOML's infinity), the default.
  test::TempDir dir;
  const std::string hydrodynamics = "\n[hydrodynamics]\nomega = [0.5, 1.0]\nheadings_deg = [180]\n";
  test::write_text(dir / "deep.toml", std::string(valid_study) + hydrodynamics + "depth = inf\n");
  EXPECT_EQ(load_study(dir / "deep.toml").hydrostatics.water.depth, std::numeric_limits<Real>::infinity());
  test::write_text(dir / "finite.toml", std::string(valid_study) + hydrodynamics + "depth = 30.0\n");
  EXPECT_EQ(load_study(dir / "finite.toml").hydrostatics.water.depth, 30.0);
  test::write_text(dir / "nan.toml", std::string(valid_study) + hydrodynamics + "depth = nan\n");
  test::expect_input_error([&] { load_study(dir / "nan.toml"); }, {"nan.toml:24:9:", "'depth' in [hydrodynamics] must be a number or inf, found nan"});
  test::write_text(dir / "minus.toml", std::string(valid_study) + hydrodynamics + "depth = -inf\n");
  test::expect_input_error([&] { load_study(dir / "minus.toml"); }, {"'depth' in [hydrodynamics] must be a number or inf"});
}

TEST(Study, WaveHeadingsAreDistinctDirectionsWithinAFullTurn) {
  test::TempDir dir;
  const std::string hydrodynamics = "\n[hydrodynamics]\nomega = [0.5, 1.0]\n";
  test::write_text(dir / "twice.toml", std::string(valid_study) + hydrodynamics + "headings_deg = [180, 180]\n");
  test::expect_input_error([&] { load_study(dir / "twice.toml"); }, {"twice.toml:23:16:", "'headings_deg' in [hydrodynamics] lists one wave direction twice: 180 and 180 deg"});
  test::write_text(dir / "turned.toml", std::string(valid_study) + hydrodynamics + "headings_deg = [-90, 90, 270]\n");
  test::expect_input_error([&] { load_study(dir / "turned.toml"); }, {"lists one wave direction twice: -90 and 270 deg"});
  test::write_text(dir / "far.toml", std::string(valid_study) + hydrodynamics + "headings_deg = [0, 540]\n");
  test::expect_input_error([&] { load_study(dir / "far.toml"); }, {"far.toml:23:16:", "'headings_deg' in [hydrodynamics] must be >= -360 and <= 360, found 540"});
  test::write_text(dir / "fine.toml", std::string(valid_study) + hydrodynamics + "headings_deg = [180, 135, 90, -45]\n");
  EXPECT_EQ(load_study(dir / "fine.toml").hydrodynamics->headings_deg.size(), 4u);
}
