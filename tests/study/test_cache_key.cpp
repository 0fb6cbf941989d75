// The hydrodynamic cache key hashes the settings as parsed (settings_json): every setting of
// [hydrodynamics], [hydrostatics] and the mesh generator changes it. The keys a section accepts are
// taken from load_study's own "valid keys" error, so a key added to the schema without a case
// here fails this test.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "seaload/study/runner.hpp"
#include "study/stages.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

using Section = std::map<std::string, std::string>;  // key -> TOML value

struct StudyText {
  Section generator = {{"shape", "\"sphere\""}, {"radius", "1.0"}, {"centre_z", "0.0"}, {"lid", "false"}, {"panels", "200"}};
  Section hydrostatics = {{"rho", "1025.0"}, {"g", "9.81"}, {"reference_point", "[0.0, 0.0, -0.2]"}};
  Section hydrodynamics = {{"omega", "[1.0, 2.0]"}, {"headings_deg", "[180]"}, {"depth", "50.0"}, {"lid", "false"},
                           {"symmetry", "true"}, {"formulation", "\"potential\""}, {"max_memory_gib", "8.0"}};
  std::string toml() const {
    std::ostringstream s;
    s << "seaload_study = 1\nname = \"k\"\n";
    for (const auto& [title, section] : {std::pair{"vessel.generator", &generator}, std::pair{"hydrostatics", &hydrostatics},
                                         std::pair{"hydrodynamics", &hydrodynamics}}) {
      s << "[" << title << "]\n";
      for (const auto& [k, v] : *section) s << k << " = " << v << "\n";
    }
    return s.str();
  }
};

std::string cache_key(const StudyText& text) {
  test::TempDir dir;
  test::write_text(dir / "k.toml", text.toml());
  const Study st = load_study(dir / "k.toml");
  return detail::hydrodynamics_cache_key(st, build_vessel_mesh(*st.vessel));
}

// The keys load_study accepts in a section, from its error for an unknown one.
std::set<std::string> valid_keys(StudyText text, Section StudyText::*section) {
  (text.*section)["not_a_key"] = "1";
  test::TempDir dir;
  test::write_text(dir / "k.toml", text.toml());
  try {
    load_study(dir / "k.toml");
  } catch (const InputError& e) {
    const std::string what = e.what(), marker = "valid keys: ";
    std::stringstream list(what.substr(what.find(marker) + marker.size()));
    std::set<std::string> keys;
    for (std::string k; std::getline(list, k, ',');) keys.insert(k.substr(k.find_first_not_of(' ')));
    return keys;
  }
  ADD_FAILURE() << "an unknown key was accepted";
  return {};
}

}  // namespace

TEST(CacheKey, EverySettingOfTheSolveChangesIt) {
  const StudyText base;
  const std::string key = cache_key(base);
  EXPECT_EQ(cache_key(base), key);  // the same study, the same key
  // Each key's change (and the keys it replaces, for exclusive alternatives).
  struct Change {
    Section StudyText::*section;
    std::string key, value, replaces;
  };
  const std::vector<Change> changes = {
      {&StudyText::generator, "shape", "\"cylinder\"", "centre_z"},
      {&StudyText::generator, "radius", "1.1", ""},
      {&StudyText::generator, "centre_z", "-0.1", ""},
      {&StudyText::generator, "lid", "true", ""},
      {&StudyText::generator, "panels", "240", ""},
      {&StudyText::generator, "panel_size", "0.2", "panels"},
      {&StudyText::hydrostatics, "rho", "1000.0", ""},
      {&StudyText::hydrostatics, "g", "9.80665", ""},
      {&StudyText::hydrostatics, "reference_point", "[0.0, 0.0, -0.3]", ""},
      {&StudyText::hydrodynamics, "omega", "[1.0, 2.5]", ""},
      {&StudyText::hydrodynamics, "omega_range", "[1.0, 2.0, 3]", "omega"},
      {&StudyText::hydrodynamics, "periods", "[3.0, 6.0]", "omega"},
      {&StudyText::hydrodynamics, "headings_deg", "[180, 90]", ""},
      {&StudyText::hydrodynamics, "depth", "40.0", ""},
      {&StudyText::hydrodynamics, "lid", "true", ""},
      {&StudyText::hydrodynamics, "symmetry", "false", ""},
      {&StudyText::hydrodynamics, "solver_surface", "false", ""},
      {&StudyText::hydrodynamics, "formulation", "\"source\"", ""},
      {&StudyText::hydrodynamics, "max_memory_gib", "4.0", ""},
  };
  // A database from a file is read, never cached: its keys have no case; nor the forward-speed
  // method's (the database is the zero-speed solves either way).
  const std::set<std::string> not_solve_settings = {"database", "forward_speed", "compare_forward_speed"};
  for (Section StudyText::*section : {&StudyText::generator, &StudyText::hydrostatics, &StudyText::hydrodynamics})
    for (const std::string& k : valid_keys(base, section)) {
      if (not_solve_settings.count(k)) continue;
      const bool covered = std::any_of(changes.begin(), changes.end(), [&](const Change& c) { return c.section == section && c.key == k; });
      EXPECT_TRUE(covered) << "key '" << k << "' has no case in this test";
    }
  for (const Change& c : changes) {
    StudyText changed = base;
    (changed.*c.section)[c.key] = c.value;
    if (!c.replaces.empty()) (changed.*c.section).erase(c.replaces);
    EXPECT_NE(cache_key(changed), key) << c.key << " = " << c.value;
  }
}
