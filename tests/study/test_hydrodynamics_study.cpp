// The [hydrodynamics] study section: settings checked up front, the database in the report, and
// the cache reused when mesh and settings are unchanged.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "seaload/core/files.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/study/runner.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

const char* hemisphere_study = R"(seaload_study = 1
name = "hemisphere"
[vessel]
[vessel.generator]
shape = "sphere"
radius = 1.0
panels = 300
[vessel.mass]
cog = [0.0, 0.0, -0.2]
[hydrodynamics]
omega = [3.0, 1.5, 2.21435]
headings_deg = [180, 90]
)";

}  // namespace

TEST(HydrodynamicsStudy, WritesTheDatabaseAndReusesTheCache) {
  test::TempDir dir;
  test::write_text(dir / "h.toml", hemisphere_study);
  const Study s = load_study(dir / "h.toml");
  ASSERT_TRUE(s.hydrodynamics);
  EXPECT_EQ(s.hydrodynamics->omega, (std::vector<Real>{1.5, 2.21435, 3.0}));  // sorted
  run_study(s, {dir / "first", dir / "cache"});
  for (const char* f : {"hydrodb.nc", "radiation.csv", "excitation.csv", "added_mass.png", "damping.png", "sway_added_mass.png", "heave_excitation.png"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "first" / f)) << f;
  const auto first = nlohmann::json::parse(read_file(dir / "first" / "summary.json"));
  EXPECT_FALSE(first["results"]["hydrodynamics"]["from_cache"].get<bool>());
  EXPECT_EQ(first["results"]["hydrodynamics"]["symmetry_subproblems"], 4);
  const HydroDatabase a = read_hydrodb_netcdf(dir / "first" / "hydrodb.nc");
  ASSERT_EQ(a.omega.size(), 3u);
  ASSERT_EQ(a.wave_direction.size(), 2u);
  // The hemisphere's heave added mass near Hulme's 0.5861 at ka = omega^2 a / g = 0.5 (coarse mesh: 3 %).
  EXPECT_NEAR(a.added_mass[1](2, 2) / (1025 * 2 * pi / 3) / 0.5861, 1.0, 0.03);
  // Restoring and mass about the CoG come with the database.
  EXPECT_NEAR(a.hydrostatic_stiffness(2, 2), 1025 * 9.80665 * pi, 0.02 * 1025 * 9.80665 * pi);
  EXPECT_GT(a.inertia_matrix(0, 0), 0);

  run_study(s, {dir / "second", dir / "cache"});
  const auto second = nlohmann::json::parse(read_file(dir / "second" / "summary.json"));
  EXPECT_TRUE(second["results"]["hydrodynamics"]["from_cache"].get<bool>());
  EXPECT_EQ(second["results"]["hydrodynamics"]["cache_key"], first["results"]["hydrodynamics"]["cache_key"]);
  const HydroDatabase b = read_hydrodb_netcdf(dir / "second" / "hydrodb.nc");
  EXPECT_EQ(a.added_mass[2], b.added_mass[2]);
  EXPECT_EQ(a.froude_krylov[0], b.froude_krylov[0]);

  // A changed setting is a new key: solved again.
  std::string changed = hemisphere_study;
  changed.replace(changed.find("[180, 90]"), 9, "[180]");
  test::write_text(dir / "h2.toml", changed);
  run_study(load_study(dir / "h2.toml"), {dir / "third", dir / "cache"});
  const auto third = nlohmann::json::parse(read_file(dir / "third" / "summary.json"));
  EXPECT_FALSE(third["results"]["hydrodynamics"]["from_cache"].get<bool>());
}

TEST(HydrodynamicsStudy, BadSettingsNameTheKey) {
  test::TempDir dir;
  const std::string head = "seaload_study = 1\nname = \"h\"\n[vessel]\n[vessel.generator]\nshape = \"sphere\"\npanels = 100\n[hydrodynamics]\n";
  auto fails = [&](const std::string& body, std::initializer_list<std::string> words) {
    test::write_text(dir / "b.toml", head + body);
    test::expect_input_error([&] { load_study(dir / "b.toml"); }, words);
  };
  fails("headings_deg = [180]\n", {"exactly one of", "omega"});
  fails("omega = [1.0]\nperiods = [5.0]\n", {"exactly one of"});
  fails("omega = [1.0]\nfrequency_count = 3\n", {"frequency_count"});
  fails("omega_range = [2.0, 1.0, 5]\n", {"omega_range", "from <= to"});
  fails("omega = [-1.0]\n", {"omega"});
  fails("omega = [1.0]\ndepth = -30.0\n", {"depth", "> 0"});
  fails("omega = [1.0]\nformulation = \"source\"\n", {"lid = false"});
  // Without a vessel there is nothing to solve.
  test::write_text(dir / "nv.toml", "seaload_study = 1\nname = \"h\"\n[environment]\nscatter = \"x.csv\"\n[hydrodynamics]\nomega = [1.0]\n");
  EXPECT_THROW(load_study(dir / "nv.toml"), InputError);
}
