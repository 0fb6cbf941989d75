// [[sweep]]: each variant runs as the study with its values set, into variants/NAME/, and the
// comparison table holds its design values; a variant equals the study file edited by hand; bad
// variants are refused before anything runs; a variant's failed check counts as the run's.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "seaload/core/files.hpp"
#include "seaload/study/runner.hpp"
#include "study/box_study.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

std::string study_text(const std::string& fore_mass, const std::string& extra) {
  std::string s = std::string(test::box_vessel) + R"([hydrodynamics]
omega_range = [0.5, 4.0, 15]
headings_deg = [180, 90]
[responses]
roll_damping_fraction = 0.1
[environment]
scatter = "climate.csv"
[design]
responses = ["heave", "roll"]
return_periods_years = [1]
[[design.sea_states]]
type = "issc"
hs = 1.0
tz = 5.0
[[checks]]
name = "roll"
result = "design.short_term[response=roll].rms"
below = 0.5
)" + extra;
  s.replace(s.rfind("mass = 6150.0"), 13, "mass = " + fore_mass);
  return s;
}

}  // namespace

TEST(SweepStudy, EachVariantIsTheStudyWithItsValuesSet) {
  test::TempDir dir;
  test::write_text(dir / "climate.csv", "Hs_m\\Tz_s,4.0,6.0\n0.5,30,10\n1.5,20,25\n2.5,5,10\n");
  test::write_text(dir / "s.toml", study_text("6150.0", R"([[sweep]]
name = "heavy bow"
set = { "vessel.mass.items.1.mass" = 7000.0, "responses.roll_damping_fraction" = 0.2 }
)"));
  const RunSummary summary = run_study(load_study(dir / "s.toml"), {dir / "out", {}});
  EXPECT_EQ(summary.failed_checks, 0);
  const auto results = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"];
  ASSERT_EQ(results["sweep"].size(), 1u);
  const auto& variant = results["sweep"][0];
  EXPECT_EQ(variant["name"], "heavy bow");
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / "variants" / "heavy bow" / "index.html"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / "sweep.csv"));
  // The same study edited by hand, run alone: the variant's design values exactly.
  std::string by_hand = study_text("7000.0", "");
  by_hand.replace(by_hand.find("roll_damping_fraction = 0.1"), 27, "roll_damping_fraction = 0.2");
  test::write_text(dir / "h.toml", by_hand);
  run_study(load_study(dir / "h.toml"), {dir / "hand", {}});
  const auto hand = nlohmann::json::parse(read_file(dir / "hand" / "summary.json"))["results"];
  const auto sub = nlohmann::json::parse(read_file(dir / "out" / "variants" / "heavy bow" / "summary.json"))["results"];
  ASSERT_EQ(hand["design"]["long_term"].size(), sub["design"]["long_term"].size());
  for (size_t k = 0; k < hand["design"]["long_term"].size(); ++k) {
    const Real a = hand["design"]["long_term"][k]["design_value"], b = sub["design"]["long_term"][k]["design_value"];
    EXPECT_EQ(a, b) << k;
    const Real base = results["design"]["long_term"][k]["design_value"];
    EXPECT_GT(std::abs(b - base), 1e-6 * base) << k;  // the variant differs from the study
  }
  const std::string roll_label = "roll long term, 1 years (rad)";
  EXPECT_EQ(variant["quantities"][roll_label].get<Real>(), hand["design"]["long_term"][3]["design_value"].get<Real>());
}

TEST(SweepStudy, BadVariantsAreRefusedAndAVariantsFailedCheckCounts) {
  test::TempDir dir;
  test::write_text(dir / "climate.csv", "Hs_m\\Tz_s,4.0,6.0\n0.5,30,10\n1.5,20,25\n2.5,5,10\n");
  auto refused = [&](const std::string& sweep, std::vector<std::string> words) {
    test::write_text(dir / "x.toml", study_text("6150.0", sweep));
    test::expect_input_error([&] { load_study(dir / "x.toml"); }, words);
  };
  refused("[[sweep]]\nname = \"a\"\nset = { \"vessel.generator.breadth\" = 3.0 }\n", {"[[sweep]] 'a'", "breadth"});
  refused("[[sweep]]\nname = \"a\"\nset = { \"fins.0.area\" = 3.0 }\n", {"[[sweep]] 'a'", "no 'fins'"});
  refused("[[sweep]]\nname = \"a\"\nset = { \"vessel.mass.items.5.mass\" = 3.0 }\n", {"[[sweep]] 'a'", "index 5"});
  refused("[[sweep]]\nname = \"a\"\n", {"set"});
  refused("[[sweep]]\nname = \"a\"\nset = { \"responses.roll_damping_fraction\" = 0.2 }\n[[sweep]]\nname = \"a\"\nset = { \"responses.roll_damping_fraction\" = 0.3 }\n",
          {"'a' names another variant"});
  refused("[[sweep]]\nname = \"a/b\"\nset = { \"responses.roll_damping_fraction\" = 0.2 }\n", {"name", "plain folder name"});
  // A variant whose roll check fails (a tiny limit set on the check itself).
  test::write_text(dir / "f.toml", study_text("6150.0", "[[sweep]]\nname = \"strict\"\nset = { \"checks.0.below\" = 1e-9 }\n"));
  const RunSummary summary = run_study(load_study(dir / "f.toml"), {dir / "f", {}});
  EXPECT_EQ(summary.failed_checks, 1);
  EXPECT_EQ(summary.checks, 2);
}
