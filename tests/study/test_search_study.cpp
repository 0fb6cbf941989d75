// The [[search]] study section: the worst condition for a response with several local maxima
// over heading and speed against a dense brute force of the same transfer functions (the design
// table at every heading and speed of a fine grid), its complete log, and its refusals.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/study/runner.hpp"
#include "study/box_study.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

// The box with a midship cut, headings every 4 deg and speeds every
// 0.5 kn (the brute force), ISSC Hs 2 m, Tz 5 s.
std::string box_study(const std::string& search) {
  std::ostringstream headings, speeds;
  for (int h = 0; h <= 180; h += 4) headings << (h ? ", " : "") << h;
  for (int v = 0; v <= 8; ++v) speeds << (v ? ", " : "") << 0.5 * v;
  return std::string(test::box_vessel) + R"([hydrodynamics]
omega_range = [0.5, 2.5, 21]
headings_deg = [)" + headings.str() + R"(]
[responses]
roll_damping_fraction = 0.1
[[responses.cuts]]
name = "midship"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
components = ["My"]
[speeds]
knots = [)" + speeds.str() + R"(]
[design]
responses = ["midship_My"]
[[design.sea_states]]
type = "issc"
hs = 2.0
tz = 5.0
)" + search;
}

const char* search_section = R"([[search]]
name = "midship"
response = "midship_My"
statistic = "mpm"
sea_state = "fixed"
heading_deg = [0, 180]
speed_kn = [0, 4]
evaluations = 150
polish_evaluations = 40
[search.sea_state_spectrum]
type = "issc"
hs = 2.0
tz = 5.0
)";

}  // namespace

TEST(SearchStudy, ReachesTheBruteForceMaximumOfAResponseWithSeveralLocalMaxima) {
  test::TempDir dir;
  test::write_text(dir / "s.toml", box_study(search_section));
  run_study(load_study(dir / "s.toml"), {dir / "out", {}});
  const auto results = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"];
  // The brute force: the design table's MPM at 46 headings x 9 speeds (414 conditions).
  Real brute = 0, brute_heading = 0, brute_speed = 0;
  std::map<Real, std::vector<std::pair<Real, Real>>> by_speed;
  for (const auto& row : results["design"]["short_term"]) {
    const Real v = row["most_probable_maximum"], h = row["heading_deg"], u = row["speed_kn"];
    by_speed[u].push_back({h, v});
    if (v > brute) brute = v, brute_heading = h, brute_speed = u;
  }
  ASSERT_EQ(by_speed.size(), 9u);
  // Several local maxima over heading (following seas and near head seas at least).
  int local_maxima = 0;
  for (auto& [u, values] : by_speed) {
    std::sort(values.begin(), values.end());
    for (size_t i = 0; i < values.size(); ++i)
      local_maxima += (i == 0 || values[i].second > values[i - 1].second) && (i + 1 == values.size() || values[i].second > values[i + 1].second);
  }
  EXPECT_GE(local_maxima, 9 + 5);  // more than one at most speeds
  const auto& found = results["search"][0];
  const int evaluations = found["evaluations"];
  EXPECT_LT(evaluations, 414 / 2);
  // Within the brute force's resolution (4 deg, 0.5 kn): at least its largest value less 1 %.
  EXPECT_GE(found["value"].get<Real>(), 0.99 * brute);
  EXPECT_NEAR(found["heading_deg"].get<Real>(), brute_heading, 8.0);
  EXPECT_NEAR(found["speed_kn"].get<Real>(), brute_speed, 1.0);
  // The condition recomputed with its own exact solve: the grid's interpolation error there.
  EXPECT_NEAR(found["exact_value"].get<Real>(), found["value"].get<Real>(), 0.01 * found["value"].get<Real>());
  // The log: a header and one row per evaluation, the best of them the value found.
  std::ifstream log(dir / "out" / found["log"].get<std::string>());
  std::string line;
  std::getline(log, line);
  EXPECT_EQ(line, "evaluation,phase,heading_deg,speed_kn,hs_m,period_s,value,unit");
  int rows = 0;
  Real best = 0;
  while (std::getline(log, line)) {
    ++rows;
    best = std::max(best, std::stod(line.substr(line.find_last_of(',', line.rfind(',') - 1) + 1)));
  }
  EXPECT_EQ(rows, evaluations);
  EXPECT_NEAR(best, found["value"].get<Real>(), 1e-8 * best);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / "search_midship_conditions.png"));
}

TEST(SearchStudy, BadSearchesAreRefusedWithTheirKey) {
  test::TempDir dir;
  auto refused = [&](const std::string& from, const std::string& to, const std::string& expected) {
    std::string s = search_section;
    s.replace(s.find(from), from.size(), to);
    test::write_text(dir / "bad.toml", box_study(s));
    try {
      load_study(dir / "bad.toml");
      ADD_FAILURE() << "accepted: " << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused("heading_deg = [0, 180]", "heading_deg = [180, 0]", "heading_deg");
  refused("evaluations = 150", "evaluations = 150\nbudget = 3", "budget");
  refused("sea_state = \"fixed\"", "sea_state = \"contour\"", "joint_model");
  refused("statistic = \"mpm\"", "statistic = \"largest\"", "statistic");
  refused("evaluations = 150", "algorithm = \"simplex\"", "algorithm");
}

TEST(SearchStudy, PolarsFromTheGridMatchTheDesignTableAtTheStudysHeadingsAndSpeeds) {
  // Every 4 deg the polars' headings are the study's: at rest the table's RAOs come from the
  // database's own diffraction potentials, at speed from its grid at the study's headings; the
  // polars from the grid at their own headings (by the adjoint functionals).
  test::TempDir dir;
  std::string study = box_study("");
  study.replace(study.find("[[design.sea_states]]"), 0, "polars = [\"midship_My\"]\npolar_statistic = \"significant\"\npolar_heading_step_deg = 4\n");
  test::write_text(dir / "p.toml", study);
  run_study(load_study(dir / "p.toml"), {dir / "out", {}});
  const auto design = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"]["design"];
  ASSERT_EQ(design["polars"].size(), 9u);  // one sea state x 9 speeds
  int compared = 0;
  for (const auto& polar : design["polars"])
    for (size_t h = 0; h < polar["heading_deg"].size(); ++h)
      for (const auto& row : design["short_term"])
        if (row["speed_kn"] == polar["speed_kn"] && std::abs(row["heading_deg"].get<Real>() - polar["heading_deg"][h].get<Real>()) < 1e-9) {
          const Real a = row["significant_amplitude"], b = polar["value"][h];
          EXPECT_NEAR(b, a, 1e-6 * a) << polar["speed_kn"] << " kn, " << row["heading_deg"] << " deg";
          ++compared;
        }
  EXPECT_GT(compared, 9 * 40);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / "design_polar_midship_My.png"));
}

TEST(SearchStudy, TheScattersPopulatedCellsBoundTheSeaState) {
  // One populated cell, Hs 1-3 m and Tz 4-6 s (the others empty), heading and speed held: without
  // drag the RAOs do not depend on the sea state, so the MPM grows with Hs and the worst sea state
  // is at the cell's top, Hs 3 m (a bound of the search's fraction of the populated Hs), at the
  // worst period within 4-6 s. The search must stay in the cell and reach at least the design
  // table's MPM at Hs 3 m and Tz 4, 5 and 6 s.
  test::TempDir dir;
  test::write_text(dir / "climate.csv", "Hs_m\\Tz_s,5.0,7.0\n2.0,1,0\n4.0,0,0\n");  // classes 1-3-5 m, 4-6-8 s
  std::string study = std::string(test::box_vessel) + R"([hydrodynamics]
omega_range = [0.5, 4.0, 36]
headings_deg = [150]
[responses]
roll_damping_fraction = 0.1
[environment]
scatter = "climate.csv"
[design]
responses = ["heave"]
)";
  for (int tz : {4, 5, 6}) study += "[[design.sea_states]]\ntype = \"issc\"\nhs = 3.0\ntz = " + std::to_string(tz) + ".0\n";
  study += R"([[search]]
name = "heave"
response = "heave"
statistic = "mpm"
sea_state = "scatter"
heading_deg = [150, 150]
speed_kn = [0, 0]
evaluations = 80
polish_evaluations = 30
)";
  test::write_text(dir / "s.toml", study);
  run_study(load_study(dir / "s.toml"), {dir / "out", {}});
  const auto results = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"];
  Real table = 0;
  for (const auto& row : results["design"]["short_term"]) table = std::max(table, row["most_probable_maximum"].get<Real>());
  const auto& found = results["search"][0];
  EXPECT_GE(found["value"].get<Real>(), table * (1 - 1e-6));
  EXPECT_NEAR(found["hs_m"].get<Real>(), 3.0, 0.03);
  EXPECT_GE(found["period_s"].get<Real>(), 4.0);
  EXPECT_LE(found["period_s"].get<Real>(), 6.0);
  // Every logged point lies in the cell.
  std::ifstream log(dir / "out" / found["log"].get<std::string>());
  std::string line;
  std::getline(log, line);
  EXPECT_EQ(line, "evaluation,phase,heading_deg,speed_kn,tz_s,fraction_of_populated_hs,hs_m,period_s,value,unit");
  int rows = 0;
  while (std::getline(log, line)) {
    std::vector<Real> v;
    std::stringstream ss(line);
    std::string cell;
    for (int k = 0; std::getline(ss, cell, ','); ++k)
      if (k >= 2 && k <= 8) v.push_back(std::stod(cell));
    EXPECT_GE(v[4], 1.0 - 1e-12) << line;  // Hs within the populated class
    EXPECT_LE(v[4], 3.0 + 1e-12) << line;
    EXPECT_GE(v[5], 4.0 - 1e-12) << line;  // the periods of the populated class only
    EXPECT_LE(v[5], 6.0 + 1e-12) << line;
    ++rows;
  }
  EXPECT_EQ(rows, found["evaluations"].get<int>());
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / "search_heave_scatter.png"));
}
