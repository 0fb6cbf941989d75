// Studies with [environment] and [statistics]: the report holds spectra, the scatter diagram and
// contours, the fitted or given joint model and the long-term design values of RAO tables.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "seaload/core/files.hpp"
#include "seaload/environment/contour.hpp"
#include "seaload/study/runner.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {
// A heave-like RAO: 1 at low frequency, falling to 0, for heading 180 deg at 0 kn.
void write_rao(const std::filesystem::path& file) {
  std::ofstream out(file);
  out << "omega,heading_deg,speed_kn,amplitude,phase_deg\n";
  for (int i = 0; i < 120; ++i) {
    const double w = 0.05 + 0.025 * i;
    for (double h : {0.0, 90.0, 180.0, 270.0}) out << w << "," << h << ",0," << 1 / (1 + std::pow(w / 0.8, 4)) << ",0\n";
  }
}
}  // namespace

TEST(EnvironmentStudy, ReportHoldsSpectraScatterContoursAndLongTermValues) {
  test::TempDir dir;
  write_rao(dir / "heave.csv");
  test::write_text(dir / "headings.csv", "heading_deg,probability\n0,0.25\n90,0.25\n180,0.25\n270,0.25\n");
  test::write_text(dir / "s.toml", "seaload_study = 1\nname = \"climate\"\n[environment]\nscatter = \"" +
                                       std::string(SEALOAD_TEST_DATA) + "/iacs_rec34_north_atlantic.csv\"\n"
                                       "joint_model = \"vbg2012\"\ncontour_method = \"iform\"\ncontour_return_periods_years = [25]\n"
                                       "[[environment.spectra]]\ntype = \"jonswap\"\nhs = 4.0\ntp = 9.0\n"
                                       "[statistics]\nraos = [\"heave.csv\"]\nheadings = \"headings.csv\"\nreturn_period_years = 20\n");
  const Study s = load_study(dir / "s.toml");
  EXPECT_FALSE(s.vessel.has_value());
  run_study(s, {dir / "out", {}});
  for (const char* f : {"summary.json", "index.html", "spectra.png", "spectra.csv", "scatter.png", "contours.csv", "joint_model.toml", "longterm.csv"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / f)) << f;
  const auto j = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  // The 25-year contour is the published one (Haselsteiner et al. 2017: IFORM max Hs 15.23 m).
  EXPECT_NEAR(j["results"]["contours"][0]["max_hs"].get<double>(), 15.23, 0.08);
  EXPECT_NEAR(j["results"]["spectra"][0]["hs"].get<double>(), 4.0, 1e-6);
  const double x = j["results"]["long_term"][0]["design_value"];
  // A heave RAO at or below 1 cannot exceed the wave amplitude's own 20-year value; most of it stays.
  EXPECT_GT(x, 3.0);
  EXPECT_LT(x, 17.0);
  // The study, the scatter diagram and both CSV inputs are hashed.
  EXPECT_EQ(j["inputs"].size(), 4u);
  // The joint model written into the report reads back as the same model.
  const JointModel back = read_joint_model(dir / "out" / "joint_model.toml");
  EXPECT_DOUBLE_EQ(back.alpha, predefined_joint_model("vbg2012").alpha);
}

TEST(EnvironmentStudy, BadSettingsAreLocated) {
  test::TempDir dir;
  auto expect = [&](const std::string& body, std::initializer_list<std::string> parts) {
    test::write_text(dir / "s.toml", "seaload_study = 1\nname = \"x\"\n" + body);
    test::expect_input_error([&] { load_study(dir / "s.toml"); }, parts);
  };
  expect("[environment]\nscatter = \"none.csv\"\n", {"s.toml:4:11", "'scatter' in [environment]", "does not exist"});
  expect("[environment]\njoint_model = \"fit\"\n", {"s.toml:4:15", "needs a 'scatter'"});
  expect("[environment]\ncontour_return_periods_years = [25]\n", {"s.toml:4", "needs a 'joint_model'"});
  expect("[environment]\nspectrum = \"bretschneider\"\n", {"s.toml:4:12", "issc, jonswap"});
  expect("[environment]\n[[environment.spectra]]\ntype = \"issc\"\nhs = -2.0\ntz = 8.0\n", {"s.toml:6:6", "'hs'", "> 0"});
  expect("[environment]\n[[environment.spectra]]\ntype = \"issc\"\nhs = 2.0\n", {"needs exactly one of 'tp', 'tz', 't1'"});
  expect("[environment]\njoint_model = \"vbg2012\"\ncontour_return_periods_years = [0]\n", {"s.toml:5", "must be > 0, found 0"});
  expect("[environment]\n[statistics]\nraos = []\n", {"[statistics] needs 'raos"});
  expect("[statistics]\nraos = [\"r.csv\"]\n", {"s.toml:4:8", "'raos'", "does not exist"});
}
