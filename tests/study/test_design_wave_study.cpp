// Equivalent design waves in a study: the design response's amplitude in its wave is the design
// value, and the load case's panel pressures (design_wave_K_NAME_pressure.csv) with the part's
// inertia give the cut's vertical shear in that wave at the instant of the maximum:
// F_z = -omega^2 m_P (xi_3 + theta_1 y_P - theta_2 (x_P - r_x)) + Int_P p n_z dA (the weight's
// change has no vertical part).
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

TEST(DesignWaveStudy, TheWavesResponseIsTheDesignValueAndItsPressuresGiveTheCutLoad) {
  test::TempDir dir;
  test::write_text(dir / "climate.csv", "Hs_m\\Tz_s,4.0,6.0\n0.5,30,10\n1.5,20,25\n2.5,5,10\n");
  test::write_text(dir / "s.toml", std::string(test::box_vessel) + R"([hydrodynamics]
omega_range = [0.5, 4.0, 36]
headings_deg = [180, 135, 90]
[responses]
roll_damping_fraction = 0.1
[[responses.cuts]]
name = "fore"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
components = ["Fz", "My"]
[environment]
scatter = "climate.csv"
[design]
responses = ["fore_Fz", "heave", "roll", "pitch"]
return_periods_years = [1]
[[design.sea_states]]
type = "issc"
hs = 1.0
tz = 5.0
)");
  run_study(load_study(dir / "s.toml"), {dir / "out", {}});
  const auto results = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"];
  const auto& waves = results["design"]["design_waves"];
  ASSERT_EQ(waves.size(), 8u);  // 4 responses x (the probability level, 1 year)
  int load_cases = 0;
  for (const auto& w : waves) {
    std::map<std::string, nlohmann::json> in_wave;
    for (const auto& r : w["responses"]) in_wave[r["response"]] = r;
    // The design response at its maximum: amplitude the design value, phase 0.
    EXPECT_NEAR(in_wave[w["response"]]["amplitude"].get<Real>(), w["value"].get<Real>(), 1e-9 * w["value"].get<Real>());
    EXPECT_NEAR(in_wave[w["response"]]["value_at_maximum"].get<Real>(), w["value"].get<Real>(), 1e-9 * w["value"].get<Real>());
    EXPECT_NEAR(w["steepness"].get<Real>(), 2 * w["amplitude_m"].get<Real>() / w["wavelength_m"].get<Real>(), 1e-12);
    if (!w.contains("pressure_csv")) continue;
    ++load_cases;
    // The fore part: x > 0, its items the box's "fore" (6150 kg at (1.5, 0, -0.3)); r is the CoG (0, 0, -0.3).
    const Real omega = w["omega_rad_s"], m = 6150.0, xg = 1.5, yg = 0.0;
    const Real heave = in_wave["heave"]["value_at_maximum"], roll = in_wave["roll"]["value_at_maximum"], pitch = in_wave["pitch"]["value_at_maximum"];
    std::ifstream csv(dir / "out" / w["pressure_csv"].get<std::string>());
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "panel,x_m,y_m,z_m,nx,ny,nz,area_m2,pressure_amplitude_pa,pressure_phase_deg,pressure_at_maximum_pa");
    Real pressure_z = 0;
    int panels = 0;
    while (std::getline(csv, line)) {
      std::vector<Real> v;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
      ++panels;
      if (v[1] > 0) pressure_z -= v[10] * v[6] * v[7];  // -Int p n_z dA over the part
    }
    EXPECT_GT(panels, 250);  // the box's 276
    const Real inertia = -omega * omega * m * (heave + roll * yg - pitch * xg);
    const Real expected = in_wave["fore_Fz"]["value_at_maximum"];
    // Each term is of the order of the part's inertia and pressure force; their balance is the
    // shear (near zero in the heave wave: the box is symmetric fore and aft).
    EXPECT_NEAR(inertia - pressure_z, expected, 1e-8 * (std::abs(inertia) + std::abs(pressure_z))) << w["response"];
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / w["pressure_vtk"].get<std::string>()));
  }
  EXPECT_EQ(load_cases, 4);  // the 1-year values, all at rest
  // At speed (the only speed here) the waves get their load case too.
  test::write_text(dir / "v.toml", read_file(dir / "s.toml") + "[speeds]\nknots = [6.0]\n");
  run_study(load_study(dir / "v.toml"), {dir / "v", {}});
  int at_speed = 0;
  const auto moving = nlohmann::json::parse(read_file(dir / "v" / "summary.json"))["results"]["design"]["design_waves"];
  for (const auto& w : moving)
    if (w["speed_kn"].get<Real>() > 0 && w.contains("pressure_csv")) {
      ++at_speed;
      EXPECT_TRUE(std::filesystem::is_regular_file(dir / "v" / w["pressure_vtk"].get<std::string>()));
    }
  EXPECT_GT(at_speed, 0);
}
