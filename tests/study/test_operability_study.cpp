// The [operability] study section on the box: the limiting Hs of an RMS criterion on heave is the
// limit over the RMS the design table gives in a 1 m sea of the same period and heading (fixed
// RAOs: RMS proportional to Hs), the operable share is the scatter diagram's cells below those
// limits summed by hand, and bad settings are refused before anything runs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <sstream>

#include "seaload/core/files.hpp"
#include "seaload/study/runner.hpp"
#include "study/box_study.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

// Headings every 45 deg (the operability's), no drag: the RAOs do not depend on the sea state. The
// tests write the scatter diagram climate.csv beside the study.
std::string box_study(const std::string& extra) {
  return std::string(test::box_vessel) + R"([hydrodynamics]
omega_range = [0.5, 4.0, 36]
headings_deg = [0, 45, 90, 135, 180]
[responses]
roll_damping_fraction = 0.1
[[responses.points]]
name = "bow"
position = [3.0, 0.0, 0.6]
quantities = ["relative_motion"]
[environment]
scatter = "climate.csv"
[design]
responses = ["heave"]
[[design.sea_states]]
type = "issc"
hs = 1.0
tz = 4.0
[[design.sea_states]]
type = "issc"
hs = 1.0
tz = 6.0
)" + extra;
}

const char* operability = R"([operability]
heading_step_deg = 45
[[operability.criteria]]
response = "heave"
statistic = "rms"
limit = 0.15
)";

}  // namespace

TEST(OperabilityStudy, LimitingHsFromTheDesignTablesRmsAndTheShareByHand) {
  test::TempDir dir;
  test::write_text(dir / "climate.csv", "Hs_m\\Tz_s,4.0,6.0\n0.5,30,10\n1.5,20,25\n2.5,5,10\n");
  test::write_text(dir / "s.toml", box_study(operability));
  run_study(load_study(dir / "s.toml"), {dir / "out", {}});
  const auto results = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"];
  std::map<std::pair<Real, Real>, Real> rms;  // (heading, Tz) -> RMS in Hs 1 m
  for (const auto& row : results["design"]["short_term"])
    rms[{row["heading_deg"].get<Real>(), row["sea_state"].get<std::string>().find("Tz 4") != std::string::npos ? 4.0 : 6.0}] = row["rms"];
  ASSERT_EQ(rms.size(), 10u);
  // operability_limiting_hs.csv: speed_kn,heading_deg,tz_s,limiting_hs_m,capped,governing,solved.
  std::ifstream csv(dir / "out" / "operability_limiting_hs.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "speed_kn,heading_deg,tz_s,limiting_hs_m,capped,governing_criterion,sea_states_solved");
  std::map<Real, std::map<Real, Real>> limit;  // heading -> Tz -> limiting Hs
  int rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string speed, heading, tz, hs, capped;
    std::getline(ss, speed, ','), std::getline(ss, heading, ','), std::getline(ss, tz, ','), std::getline(ss, hs, ','), std::getline(ss, capped, ',');
    const Real h = std::stod(heading), t = std::stod(tz), l = std::stod(hs);
    limit[h][t] = l;
    const Real expected = std::min(0.15 / rms.at({h, t}), 3.0);  // capped at the diagram's top, 3 m
    EXPECT_NEAR(l, expected, 1e-6 * expected) << h << " deg, Tz " << t;
    EXPECT_EQ(capped == "1", expected >= 3.0) << h << " deg, Tz " << t;
    ++rows;
  }
  EXPECT_EQ(rows, 10);
  // The share by hand: a cell counts by the part of its Hs class [0, 1], [1, 2], [2, 3] below the
  // limit; headings equally likely (0 and 180 deg half weight each on the mirrored 0-180 grid).
  const Real counts[3][2] = {{30, 10}, {20, 25}, {5, 10}}, edges[4] = {0, 1, 2, 3};
  Real overall = 0;
  for (const auto& [h, by_tz] : limit) {
    Real operable = 0;
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i)
        operable += counts[i][j] * std::clamp((by_tz.at(j == 0 ? 4.0 : 6.0) - edges[i]) / (edges[i + 1] - edges[i]), 0.0, 1.0);
    operable /= 100;
    overall += (h == 0 || h == 180 ? 0.5 : 1.0) / 4 * operable;
    bool found = false;
    for (const auto& cell : results["operability"]["cells"])
      if (cell["heading_deg"].get<Real>() == h) {
        EXPECT_NEAR(cell["percent"].get<Real>(), 100 * operable, 1e-7);  // the CSV's 10 digits
        found = true;
      }
    EXPECT_TRUE(found) << h;
  }
  EXPECT_NEAR(results["operability"]["percent"].get<Real>(), 100 * overall, 1e-7);
  EXPECT_LT(results["operability"]["percent"].get<Real>(), 100);  // the limit bites somewhere
  EXPECT_GT(results["operability"]["percent"].get<Real>(), 0);
  for (const char* file : {"operability.csv", "operability_polar.png", "operability_limiting_hs_polar.png"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / file)) << file;
}

TEST(OperabilityStudy, HeadingProbabilitiesFromTheStatisticsWeighTheCells) {
  // All the headings' probability on 135 deg: the overall operability is that heading's cell's.
  test::TempDir dir;
  test::write_text(dir / "climate.csv", "Hs_m\\Tz_s,4.0,6.0\n0.5,30,10\n1.5,20,25\n2.5,5,10\n");
  test::write_text(dir / "headings.csv", "heading_deg,probability\n135,1.0\n");
  test::write_text(dir / "s.toml", box_study(std::string(operability) + "[statistics]\nresponses = [\"heave\"]\nheadings = \"headings.csv\"\n"));
  run_study(load_study(dir / "s.toml"), {dir / "out", {}});
  const auto o = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"]["operability"];
  Real at_135 = -1;
  for (const auto& cell : o["cells"])
    if (cell["heading_deg"].get<Real>() == 135) at_135 = cell["percent"];
  EXPECT_GT(at_135, 0);
  EXPECT_NEAR(o["percent"].get<Real>(), at_135, 1e-9 * at_135);
}

TEST(OperabilityStudy, BadSettingsAreRefusedUpFront) {
  test::TempDir dir;
  test::write_text(dir / "climate.csv", "Hs_m\\Tz_s,4.0\n0.5,1\n");
  auto refused = [&](const std::string& section, std::vector<std::string> words) {
    test::write_text(dir / "x.toml", box_study(section));
    test::expect_input_error([&] { load_study(dir / "x.toml"); }, words);
  };
  const std::string table = std::string("criteria_table = \"") + SEALOAD_TEST_SOURCE + "/../criteria/nordforsk1987.csv\"\n";
  refused("[operability]\n[[operability.criteria]]\nresponse = \"roll\"\ntable_limit = \"roll_rms_deg\"\n", {"table_limit", "criteria_table"});
  refused("[operability]\n" + table + "category = \"tankers\"\n[[operability.criteria]]\nresponse = \"roll\"\ntable_limit = \"roll_rms_deg\"\n",
          {"category", "merchant ships"});
  refused("[operability]\n" + table + "category = \"cruise liner\"\n[[operability.criteria]]\nresponse = \"bow_relative_motion\"\n"
          "table_limit = \"slamming_probability\"\n",
          {"table_limit", "no slamming_probability criterion"});
  refused("[operability]\n" + table + "category = \"merchant ships\"\n[[operability.criteria]]\nresponse = \"roll\"\n"
          "table_limit = \"roll_rms_deg\"\nlimit = 0.1\n",
          {"limit", "the table's"});
  refused("[operability]\n[[operability.criteria]]\nresponse = \"heave\"\nstatistic = \"exceedance_probability\"\nlimit = 0.05\n",
          {"threshold", "level"});
  refused("[operability]\n[[operability.criteria]]\nresponse = \"heave\"\nstatistic = \"slamming_probability\"\nlimit = 1.5\n", {"limit"});
  refused("[operability]\nspeeds_kn = [0.0, 5.0]\n[[operability.criteria]]\nresponse = \"heave\"\nlimit = 0.1\n", {"speeds_kn", "within"});
  refused("[operability]\n[[operability.criteria]]\nresponse = \"heave\"\nlimit = 0.1\ncolour = 1\n", {"colour"});
  refused("[operability]\n", {"at least one [[operability.criteria]]"});
  // A response the study does not compute is refused when the stage runs.
  test::write_text(dir / "y.toml", box_study("[operability]\n[[operability.criteria]]\nresponse = \"nothing\"\nlimit = 0.1\n"));
  test::expect_input_error([&] { run_study(load_study(dir / "y.toml"), {dir / "y", {}}); }, {"[operability]", "'nothing'"});
}
