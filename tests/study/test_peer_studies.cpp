// Studies on databases as other programs write them (tests/data/peerfiles): the same sphere from
// WAMIT and from Capytaine gives the same RAOs, and what a file states is checked against the study.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <algorithm>
#include <cstdio>

#include "seaload/core/files.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/stats/transfer_function.hpp"
#include "seaload/study/runner.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

const std::string peer = std::string(SEALOAD_TEST_DATA) + "/peerfiles/";

// The WEC-Sim sphere (radius 5 m, floating at its centre), its coefficients about (0, 0, -2).
std::string sphere_study(const std::string& database, const std::string& hydrodynamics_extra, const std::string& rho = "1000.0") {
  return "seaload_study = 1\nname = \"sphere\"\n[vessel]\n[vessel.generator]\nshape = \"sphere\"\nradius = 5.0\npanels = 800\n"
         "[vessel.mass]\ncog = [0.0, 0.0, -2.0]\nradii_of_gyration = [3.0, 3.0, 3.0]\n[hydrostatics]\nrho = " + rho +
         "\nreference_point = [0.0, 0.0, -2.0]\n[hydrodynamics]\ndatabase = \"" + database + "\"\n" + hydrodynamics_extra + "[responses]\n";
}

TransferFunction run(const test::TempDir& dir, const std::string& name, const std::string& study, const std::string& response) {
  test::write_text(dir / (name + ".toml"), study);
  run_study(load_study(dir / (name + ".toml")), {dir / name, {}});
  return read_transfer_function(dir / name / "raos" / (response + ".csv"));
}

}  // namespace

TEST(PeerStudies, WamitAndCapytaineSphereGiveTheSameRaos) {
  test::TempDir dir;
  const std::string wamit = sphere_study(peer + "wamit_wecsim_sphere/sphere.1", "depth = 50.0\n");
  const std::string capytaine = sphere_study(peer + "capytaine_wecsim_sphere/sphere.nc", "depth = 50.0\nrotation_center = [0.0, 0.0, -2.0]\n");
  // Within 2 % of each response's peak; for pitch away from its lightly damped resonance (1.37 rad/s
  // with the assumed radius of gyration), where the two codes' pitch and surge coefficients, 2-2.5 %
  // apart (test_peer_files: the Capytaine file's are 2.6 % off Hulme's, the WAMIT file's within
  // 0.33 %), move the peak: 2.2 % there, printed.
  for (const char* response : {"heave", "surge", "pitch"}) {  // the same names whatever the file called them
    const TransferFunction w = run(dir, std::string("w_") + response, wamit, response), c = run(dir, std::string("c_") + response, capytaine, response);
    const std::vector<Real>& a = w.amplitude_grid()[0][0];
    const size_t resonance = static_cast<size_t>(std::max_element(a.begin(), a.end()) - a.begin());
    Real peak = 0, worst = 0, worst_near_resonance = 0;
    int compared = 0;
    for (size_t f = 0; f < w.omega().size(); ++f) {
      const Real omega = w.omega()[f];
      if (omega < c.omega().front() || omega > std::min(3.0, c.omega().back())) continue;
      peak = std::max(peak, a[f]);
      const Real difference = std::abs(c.amplitude(omega, w.heading_deg()[0], 0) - a[f]);
      const bool near_resonance = std::string(response) == "pitch" && std::abs(omega / w.omega()[resonance] - 1) < 0.05;
      (near_resonance ? worst_near_resonance : worst) = std::max(near_resonance ? worst_near_resonance : worst, difference);
      ++compared;
    }
    std::printf("%s RAO, WAMIT vs Capytaine over %d frequencies: %.2f %% of the peak %.4g (%.2f %% within 5 %% of its resonance)\n", response,
                compared, 100 * worst / peak, peak, 100 * worst_near_resonance / peak);
    EXPECT_GT(compared, 50);
    EXPECT_LT(worst, 0.02 * peak) << response;
  }
}

TEST(PeerStudies, WhatAFileStatesIsCheckedAgainstTheStudy) {
  test::TempDir dir;
  const std::string nc = peer + "capytaine_wecsim_sphere/sphere.nc", wamit = peer + "wamit_wecsim_sphere/sphere.1";
  const std::string centre = "rotation_center = [0.0, 0.0, -2.0]\n";
  auto refused = [&](const std::string& name, const std::string& study, std::initializer_list<std::string> parts) {
    SCOPED_TRACE(name);
    test::write_text(dir / (name + ".toml"), study);
    test::expect_input_error([&] { run_study(load_study(dir / (name + ".toml")), {dir / name, {}}); }, parts);
    EXPECT_FALSE(std::filesystem::exists(dir / name));
  };
  refused("rho", sphere_study(nc, "depth = 50.0\n" + centre, "1025.0"), {"rho = 1000", "1025", "[hydrostatics] rho"});
  refused("depth", sphere_study(nc, "depth = 30.0\n" + centre), {"water depth = 50", "30", "[hydrodynamics] depth"});
  refused("centre", sphere_study(nc, "depth = 50.0\n"), {"sphere.nc", "rotation_center"});
  refused("wamit_depth", sphere_study(wamit, ""), {"sphere.1", "water depth = 50", "inf"});
  refused("wamit_centre", sphere_study(wamit, "depth = 50.0\nrotation_center = [0.0, 0.0, 0.0]\n"), {"[0.0,0.0,-2.0]", "rotation_center"});
  refused("ulen", sphere_study(wamit, "depth = 50.0\nwamit_length = 2.0\n"), {"ULEN = 1", "wamit_length"});
}

TEST(PeerStudies, ADatabaseFromAFileKeepsItsProvenance) {
  test::TempDir dir;
  test::write_text(dir / "c.toml", sphere_study(peer + "capytaine_wecsim_sphere/sphere.nc", "depth = 50.0\nrotation_center = [0.0, 0.0, -2.0]\n"));
  run_study(load_study(dir / "c.toml"), {dir / "c", {}});
  const HydroDatabase copy = read_hydrodb_netcdf(dir / "c" / "hydrodb.nc");
  EXPECT_NE(copy.source.find("Capytaine 2.3.1"), std::string::npos) << copy.source;
  EXPECT_EQ(copy.source.find("panel solver"), std::string::npos);
  EXPECT_TRUE(copy.rotation_center_stated);  // now recorded: the study gave it
  EXPECT_EQ(copy.rotation_center, Vec3(0, 0, -2));
}
