// Databases as other programs write them (tests/data/peerfiles, from WEC-Sim's BEMIO examples and
// HAMS's certification tests, unmodified; provenance in its README.md), and our files as
// Capytaine's and WAMIT's readers expect them.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

const std::string peer = std::string(SEALOAD_TEST_DATA) + "/peerfiles/";

const std::vector<std::string> rigid = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// A small single-body database with distinct values in every entry.
HydroDatabase sample(const std::vector<std::string>& dofs) {
  HydroDatabase db;
  db.water = {1000, 9.81, 40};
  db.rotation_center = Vec3(0, 0, -1);
  db.omega = {0.5, 1.0};
  db.wave_direction = {pi, pi / 2, 0};  // decreasing, as a study may list them
  db.dofs = dofs;
  const auto D = static_cast<Eigen::Index>(dofs.size());
  for (size_t f = 0; f < db.omega.size(); ++f) {
    Eigen::MatrixXd a(D, D), b(D, D);
    Eigen::MatrixXcd fk(3, D), fd(3, D);
    for (Eigen::Index k = 0; k < D; ++k) {
      for (Eigen::Index j = 0; j < D; ++j) a(k, j) = 100.0 * f + 10 * k + j, b(k, j) = 1 + a(k, j) / 7;
      for (Eigen::Index h = 0; h < 3; ++h) fk(h, k) = Complex(f + k, h + 1), fd(h, k) = Complex(h - k, 2.0 * f + 0.5);
    }
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(b);
    db.froude_krylov.push_back(fk);
    db.diffraction.push_back(fd);
  }
  db.hydrostatic_stiffness = Eigen::MatrixXd::Identity(D, D) * 3e4;
  return db;
}

}  // namespace

TEST(PeerFiles, CapytaineNetcdf3AsPublished) {
  const HydroDatabase db = read_hydrodb_netcdf(peer + "capytaine_wecsim_sphere/sphere.nc");
  EXPECT_EQ(db.dofs, rigid);  // Surge ... Yaw by name, as seaload names them
  EXPECT_EQ(db.water.density, 1000.0);
  EXPECT_EQ(db.water.gravity, 9.81);
  EXPECT_EQ(db.water.depth, 50.0);           // a scalar variable in the file
  EXPECT_FALSE(db.rotation_center_stated);  // Capytaine does not record it
  EXPECT_NE(db.source.find("Capytaine 2.3.1"), std::string::npos);
  // The failed solves (NaN at 0.02, 0.04, 0.06 rad/s) are left out, nothing else.
  EXPECT_GT(db.omega.front(), 0.06);
  EXPECT_EQ(db.omega.size(), 420u - 3);
  for (size_t f = 0; f < db.omega.size(); ++f) EXPECT_TRUE(db.added_mass[f].allFinite());
}

// The same sphere (radius 5 m, 50 m of water) from two codes: their heave added mass and damping
// agree where both solved (Capytaine's omega interpolated linearly at WAMIT's) to about 1 % of
// their largest values (measured: 1.2 % and 0.8 %; surge 2.5 % and 2.1 %, printed).
TEST(PeerFiles, WamitAndCapytaineAgreeOnTheSameSphere) {
  const HydroDatabase c = read_hydrodb_netcdf(peer + "capytaine_wecsim_sphere/sphere.nc");
  const HydroDatabase w = read_wamit(peer + "wamit_wecsim_sphere/sphere.1", {1.0, {1000, 9.81, 50}});
  auto at = [&](const std::vector<Eigen::MatrixXd>& m, Real omega, int k) {
    const size_t i = static_cast<size_t>(std::upper_bound(c.omega.begin(), c.omega.end(), omega) - c.omega.begin());
    const Real t = (omega - c.omega[i - 1]) / (c.omega[i] - c.omega[i - 1]);
    return (1 - t) * m[i - 1](k, k) + t * m[i](k, k);
  };
  Real worst_a = 0, worst_b = 0;
  int compared = 0;
  for (int k : {2, 0}) {
    worst_a = worst_b = 0;
    compared = 0;
    for (size_t f = 0; f < w.omega.size(); ++f) {
      if (w.omega[f] <= c.omega.front() || w.omega[f] >= c.omega.back() || w.omega[f] > 3) continue;
      ++compared;
      const Real a_peak = w.added_mass.front()(k, k);
      worst_a = std::max(worst_a, std::abs(at(c.added_mass, w.omega[f], k) - w.added_mass[f](k, k)) / a_peak);
      Real b_peak = 0;
      for (const auto& b : w.radiation_damping) b_peak = std::max(b_peak, b(k, k));
      worst_b = std::max(worst_b, std::abs(at(c.radiation_damping, w.omega[f], k) - w.radiation_damping[f](k, k)) / b_peak);
    }
    std::printf("Capytaine vs WAMIT sphere, %s, %d frequencies to 3 rad/s: added mass %.2f %%, damping %.2f %% of their largest\n",
                w.dofs[static_cast<size_t>(k)].c_str(), compared, 100 * worst_a, 100 * worst_b);
    if (k != 2) continue;
    EXPECT_GT(compared, 50);
    EXPECT_LT(worst_a, 0.015);
    EXPECT_LT(worst_b, 0.015);
  }
}

TEST(PeerFiles, WamitWithHeaderLinesAndItsLog) {
  const std::string file = peer + "wamit_wecsim_sphere/sphere.1";
  const WamitRunSettings run = read_wamit_run_settings(file);
  EXPECT_EQ(*run.gravity, 9.81);
  EXPECT_EQ(*run.length, 1.0);
  EXPECT_EQ(*run.depth, 50.0);
  EXPECT_EQ(run.bodies, 1);
  EXPECT_EQ(*run.origin, Vec3(0, 0, -2));
  const HydroDatabase db = read_wamit(file, {1.0, {1000, 9.81, 50}});
  EXPECT_EQ(db.dofs, rigid);
  EXPECT_FALSE(db.froude_krylov_known);  // .3 is the total exciting force
  for (size_t f = 1; f < db.omega.size(); ++f) EXPECT_GT(db.omega[f], db.omega[f - 1]);
  EXPECT_FALSE(db.hydrostatic_stiffness.size() == 0);
  // C33 = rho g pi r^2 (r = 5 m), from the .hst's non-dimensional 78.488.
  EXPECT_NEAR(db.hydrostatic_stiffness(2, 2) / (1000 * 9.81 * pi * 25), 1.0, 1e-3);
  // The limit rows (PER = -1: omega -> 0, PER = 0: omega -> infinity) against Hulme (1982) for the
  // floating hemisphere, in units of its displaced mass rho 2/3 pi r^3: surge 0.5 at omega -> 0
  // (the double body: a sphere in unbounded fluid), heave 0.5 and surge 0.2732 at infinity. (Heave
  // at omega -> 0 grows without bound in finite depth: WAMIT's 50 m value is not Hulme's deep 0.831.)
  const Real mass = 1000 * 2.0 / 3.0 * pi * 125;
  ASSERT_EQ(db.zero_frequency_added_mass.rows(), 6);
  ASSERT_EQ(db.infinite_frequency_added_mass.rows(), 6);
  EXPECT_NEAR(db.zero_frequency_added_mass(0, 0) / mass, 0.5, 5e-4);
  EXPECT_NEAR(db.infinite_frequency_added_mass(2, 2) / mass, 0.5, 5e-4);
  EXPECT_NEAR(db.infinite_frequency_added_mass(0, 0) / mass, 0.2732, 2e-3);
  // The log's mass properties: the displaced volume 261.363 (VOLZ), centre of gravity at the body's
  // origin, radii of gyration zero (as the run was given them).
  ASSERT_EQ(db.inertia_matrix.rows(), 6);
  EXPECT_NEAR(db.inertia_matrix(2, 2), 1000 * 261.363, 1e-9);
  EXPECT_EQ(db.inertia_matrix(0, 4), 0.0);
  EXPECT_EQ(db.inertia_matrix(4, 4), 0.0);
}

TEST(PeerFiles, WamitLogsMassPropertiesMakeTheInertiaMatrixAboutTheBodysOrigin) {
  // ULEN 2: volume 3 -> 24 m^3, centre of gravity (0, 0, -0.5) -> -1 m, radii (1, 1.5, 2) -> 2, 3, 4 m.
  HydroDatabase db = sample(rigid);
  test::TempDir dir;
  write_wamit(dir / "b", db, 2.0);
  test::write_text(dir / "b.out", " Gravity:     9.81000                Length scale:        2.00000\n"
                                  " XBODY =    0.0000 YBODY =    0.0000 ZBODY =   0.0000 PHIBODY =   0.0\n"
                                  " Volumes (VOLX,VOLY,VOLZ):           3.0000      3.0000      3.0000\n"
                                  " Center of Gravity  (Xg,Yg,Zg):     0.000000     0.000000    -0.500000\n"
                                  " Radii of gyration:     1.000000     0.000000     0.000000\n"
                                  "                        0.000000     1.500000     0.000000\n"
                                  "                        0.000000     0.000000     2.000000\n");
  const HydroDatabase back = read_wamit(dir / "b.1", {2.0, db.water});
  const Real m = 1000 * 24.0;
  EXPECT_NEAR(back.inertia_matrix(0, 0), m, 1e-9 * m);
  // Pitch acceleration about the origin drags the centre of gravity below it backwards:
  // F_x = m (theta'' e_y x c)_x = m theta'' z_g.
  EXPECT_NEAR(back.inertia_matrix(0, 4), m * -1.0, 1e-9 * m);
  EXPECT_NEAR(back.inertia_matrix(4, 0), m * -1.0, 1e-9 * m);
  EXPECT_NEAR(back.inertia_matrix(1, 3), m * 1.0, 1e-9 * m);
  EXPECT_NEAR(back.inertia_matrix(3, 3), m * 4.0, 1e-9 * m);
  EXPECT_NEAR(back.inertia_matrix(4, 4), m * 9.0, 1e-9 * m);
  EXPECT_NEAR(back.inertia_matrix(5, 5), m * 16.0, 1e-9 * m);
  // A log whose radii matrix is cut short is refused, naming it.
  test::write_text(dir / "b.out", " Radii of gyration:     1.0 0.0 0.0\n  0.0 1.5\n");
  test::expect_input_error([&] { read_wamit(dir / "b.1", {2.0, db.water}); }, {"b.out", "radii of gyration"});
}

TEST(PeerFiles, TheTwoSpheresAgainstHulme) {
  // Why the two files' pitch RAOs part by 2.2 % at the pitch resonance: against Hulme (1982) for
  // the floating hemisphere (radius 5 m; 50 m is deep water for these waves), the WAMIT run's surge
  // coefficients are within half a percent (0.33 % measured, Hulme's four digits and the linear
  // interpolation between the files' frequencies included) while the Capytaine run's are 2.6 % off
  // (its mesh); about
  // (0, 0, -2) the sphere's pitch coefficients are its surge ones times 2^2, so the pitch damping
  // that sets the resonance's height carries that difference.
  const HydroDatabase c = read_hydrodb_netcdf(peer + "capytaine_wecsim_sphere/sphere.nc");
  const HydroDatabase w = read_wamit(peer + "wamit_wecsim_sphere/sphere.1", {1.0, {1000, 9.81, 50}});
  const Real scale = 1000 * 2.0 / 3.0 * pi * 125;
  // Hulme's surge table at ka = 0.6, 1.0, 1.4 (tests/data/hulme1982_hemisphere_surge.csv).
  const std::vector<std::array<Real, 3>> hulme = {{0.6, 0.6586, 0.1516}, {1.0, 0.5740, 0.3535}, {1.4, 0.4038, 0.4060}};
  auto at = [](const HydroDatabase& db, Real omega, bool damping) {
    const size_t i = static_cast<size_t>(std::upper_bound(db.omega.begin(), db.omega.end(), omega) - db.omega.begin());
    const Real t = (omega - db.omega[i - 1]) / (db.omega[i] - db.omega[i - 1]);
    const auto& m = damping ? db.radiation_damping : db.added_mass;
    return ((1 - t) * m[i - 1](0, 0) + t * m[i](0, 0)) / (damping ? omega : 1.0);
  };
  Real worst_wamit = 0, worst_capytaine = 0;
  for (const auto& [ka, a11, b11] : hulme) {
    const Real omega = std::sqrt(ka / 5 * 9.81);
    for (const bool damping : {false, true}) {
      const Real reference = damping ? b11 : a11;
      worst_wamit = std::max(worst_wamit, std::abs(at(w, omega, damping) / scale / reference - 1));
      worst_capytaine = std::max(worst_capytaine, std::abs(at(c, omega, damping) / scale / reference - 1));
    }
  }
  std::printf("surge against Hulme: WAMIT's file %.2f %%, Capytaine's %.2f %%\n", 100 * worst_wamit, 100 * worst_capytaine);
  EXPECT_LT(worst_wamit, 0.005);
  EXPECT_GT(worst_capytaine, 0.02);
}

TEST(PeerFiles, HamsFrequencyColumnFromItsControlFile) {
  const std::string file = peer + "hams_hywindspar/Buoy.1";
  const WamitRunSettings run = read_wamit_run_settings(file);
  ASSERT_TRUE(run.frequency_column);
  EXPECT_EQ(*run.frequency_column, FrequencyColumn::wavenumber);  // Output_frequency_type 2
  EXPECT_TRUE(std::isinf(*run.depth));                            // Waterdepth -1
  const HydroDatabase db = read_wamit(file, {1.0, {1025, 9.81, *run.depth}, *run.frequency_column});
  // k = 0.75 and 1.5 rad/m in deep water: omega = sqrt(g k), not 2 pi / 0.75.
  ASSERT_EQ(db.omega.size(), 2u);
  EXPECT_NEAR(db.omega[0], std::sqrt(9.81 * 0.75), 1e-12);
  EXPECT_NEAR(db.omega[1], std::sqrt(9.81 * 1.5), 1e-12);
  EXPECT_EQ(db.wave_direction.size(), 2u);
  // HAMS writes its limits first, omega -> 0 as 0 and infinity as -1 in a wavenumber column: the
  // rigid lid of omega -> 0 holds more water to the spar than the phi = 0 surface of infinity.
  ASSERT_EQ(db.zero_frequency_added_mass.rows(), 6);
  EXPECT_NEAR(db.zero_frequency_added_mass(2, 2), 0.1892553 * 1025, 1e-9 * 1025);
  EXPECT_NEAR(db.infinite_frequency_added_mass(2, 2), 0.1818400 * 1025, 1e-9 * 1025);
  for (int k : {0, 2}) EXPECT_GT(db.zero_frequency_added_mass(k, k), db.infinite_frequency_added_mass(k, k)) << k;
}

TEST(PeerFiles, DofsAreMatchedByNameNotPosition) {
  const std::vector<std::string> shuffled = {"Heave", "Surge", "Sway", "Roll", "Pitch", "Yaw"};
  HydroDatabase db = sample(shuffled);
  test::TempDir dir;
  write_hydrodb_netcdf(dir / "h.nc", db);
  const HydroDatabase back = read_hydrodb_netcdf(dir / "h.nc");
  EXPECT_EQ(back.dofs, rigid);
  // The file's first dof (Heave, index 0) is our heave (index 2); surge (file 1) is our 0.
  for (size_t f = 0; f < db.omega.size(); ++f) {
    EXPECT_EQ(back.added_mass[f](2, 2), db.added_mass[f](0, 0));
    EXPECT_EQ(back.added_mass[f](2, 0), db.added_mass[f](0, 1));
    EXPECT_EQ(back.radiation_damping[f](0, 2), db.radiation_damping[f](1, 0));
  }
  // Wave directions come back increasing, each force with its direction and in our convention.
  EXPECT_EQ(back.wave_direction, (std::vector<Real>{0, pi / 2, pi}));
  EXPECT_NEAR(std::abs(back.excitation(1)(0, 2) - db.excitation(1)(2, 0)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(with_wave_directions(back, db.wave_direction).excitation(0)(1, 0) - db.excitation(0)(1, 1)), 0.0, 1e-12);
}

TEST(PeerFiles, SeveralBodiesAreRefusedNotReadAsGeneralisedModes) {
  std::vector<std::string> two;
  for (const char* body : {"float", "spar"})
    for (const char* d : {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"}) two.push_back(std::string(body) + "__" + d);
  test::TempDir dir;
  write_hydrodb_netcdf(dir / "rm3.nc", sample(two));
  test::expect_input_error([&] { read_hydrodb_netcdf(dir / "rm3.nc"); }, {"2 bodies", "float, spar", "one body"});
  // One body's prefix is dropped.
  std::vector<std::string> one;
  for (const char* d : {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"}) one.push_back(std::string("sphere__") + d);
  write_hydrodb_netcdf(dir / "one.nc", sample(one));
  EXPECT_EQ(read_hydrodb_netcdf(dir / "one.nc").dofs, rigid);
  // WAMIT: twelve modes with a log naming two bodies, or without a log to tell, refused.
  write_wamit(dir / "two", sample(std::vector<std::string>(12, "m")), 1.0);
  test::expect_input_error([&] { read_wamit(dir / "two.1"); }, {"12 modes", ".out"});
  test::write_text(dir / "two.out", " XBODY =    0.0000 YBODY =    0.0000 ZBODY =   0.0000\n XBODY =   10.0000 YBODY =    0.0000 ZBODY =   0.0000\n");
  test::expect_input_error([&] { read_wamit(dir / "two.1"); }, {"2 bodies", "one body"});
}

TEST(PeerFiles, WamitExportReadsBackIdentically) {
  HydroDatabase db = sample(rigid);
  db.froude_krylov_known = true;
  db.zero_frequency_added_mass = 2 * db.added_mass[0];
  db.infinite_frequency_added_mass = 0.5 * db.added_mass[1];
  test::TempDir dir;
  for (Real ulen : {1.0, 2.5}) {
    write_wamit(dir / "x", db, ulen);
    EXPECT_NE(test::read_first_line(dir / "x.1").find("WAMIT Numeric Output"), std::string::npos);
    const HydroDatabase back = read_wamit(dir / "x.1", {ulen, db.water});
    ASSERT_EQ(back.omega.size(), db.omega.size());
    for (size_t f = 0; f < db.omega.size(); ++f) {
      EXPECT_NEAR(back.omega[f], db.omega[f], 1e-14);
      EXPECT_LT((back.added_mass[f] - db.added_mass[f]).norm(), 1e-12 * db.added_mass[f].norm());
      EXPECT_LT((back.radiation_damping[f] - db.radiation_damping[f]).norm(), 1e-12 * db.radiation_damping[f].norm());
      // WAMIT's headings increase: 0, 90, 180.
      const Eigen::MatrixXcd x = with_wave_directions(back, db.wave_direction).excitation(f);
      EXPECT_LT((x - db.excitation(f)).norm(), 1e-12 * db.excitation(f).norm());
    }
    EXPECT_LT((back.hydrostatic_stiffness - db.hydrostatic_stiffness).norm(), 1e-12 * db.hydrostatic_stiffness.norm());
    EXPECT_LT((back.zero_frequency_added_mass - db.zero_frequency_added_mass).norm(), 1e-12 * db.zero_frequency_added_mass.norm());
    EXPECT_LT((back.infinite_frequency_added_mass - db.infinite_frequency_added_mass).norm(), 1e-12 * db.infinite_frequency_added_mass.norm());
  }
  // And through our NetCDF.
  write_hydrodb_netcdf(dir / "x.nc", db);
  const HydroDatabase nc = read_hydrodb_netcdf(dir / "x.nc");
  EXPECT_EQ(nc.zero_frequency_added_mass, db.zero_frequency_added_mass);
  EXPECT_EQ(nc.infinite_frequency_added_mass, db.infinite_frequency_added_mass);
}

TEST(PeerFiles, ATotalExcitingForceStaysATotal) {
  test::TempDir dir;
  write_wamit(dir / "x", sample(rigid), 1.0);
  HydroDatabase db = read_wamit(dir / "x.1", {1.0, {1000, 9.81, 40}});
  db.rotation_center = Vec3(0, 0, -1);
  write_hydrodb_netcdf(dir / "x.nc", db);
  int nc, var;
  ASSERT_EQ(nc_open((dir / "x.nc").c_str(), NC_NOWRITE, &nc), NC_NOERR);
  EXPECT_NE(nc_inq_varid(nc, "Froude_Krylov_force", &var), NC_NOERR);  // not written as zero
  EXPECT_EQ(nc_inq_varid(nc, "excitation_force", &var), NC_NOERR);
  size_t len = 0;
  ASSERT_EQ(nc_inq_attlen(nc, NC_GLOBAL, "source", &len), NC_NOERR);
  std::string source(len, ' ');
  nc_get_att_text(nc, NC_GLOBAL, "source", source.data());
  nc_close(nc);
  EXPECT_NE(source.find("WAMIT-format"), std::string::npos) << source;
  const HydroDatabase back = read_hydrodb_netcdf(dir / "x.nc");
  EXPECT_FALSE(back.froude_krylov_known);
  for (size_t f = 0; f < db.omega.size(); ++f) EXPECT_LT((back.excitation(f) - with_wave_directions(db, back.wave_direction).excitation(f)).norm(), 1e-9);
}

TEST(PeerFiles, NonZeroForwardSpeedIsRefused) {
  test::TempDir dir;
  write_hydrodb_netcdf(dir / "u.nc", sample(rigid));
  int nc, var;
  ASSERT_EQ(nc_open((dir / "u.nc").c_str(), NC_WRITE, &nc), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(nc, "forward_speed", &var), NC_NOERR);
  const double u = 2.0;
  ASSERT_EQ(nc_put_var_double(nc, var, &u), NC_NOERR);
  nc_close(nc);
  test::expect_input_error([&] { read_hydrodb_netcdf(dir / "u.nc"); }, {"forward_speed", "zero-speed"});
}

// Our hydrodb.nc read by a reader written to Capytaine's documented conventions (Python, xarray):
// the same A, B and complex excitation, phases included. Skipped where Debian's python3-xarray and
// python3-netcdf4 are missing.
TEST(PeerFiles, CapytainesConventionsReadOurFile) {
  if (std::system("/usr/bin/python3 -c 'import xarray, netCDF4' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-xarray / python3-netcdf4 missing (scripts/setup.sh installs them)";
  const HydroDatabase db = sample(rigid);
  test::TempDir dir;
  write_hydrodb_netcdf(dir / "ours.nc", db);
  const std::string command = "/usr/bin/python3 " + std::string(SEALOAD_TEST_SOURCE) + "/hydrodb/capytaine_layout_reader.py " +
                              (dir / "ours.nc").string() + " > " + (dir / "read.json").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "read.json"));
  EXPECT_EQ(j["dofs"], (std::vector<std::string>{"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"}));
  EXPECT_EQ(j["rho"], db.water.density);
  EXPECT_EQ(j["water_depth"], db.water.depth);
  const HydroDatabase sorted = with_wave_directions(db, {0, pi / 2, pi});
  EXPECT_EQ(j["wave_direction"].get<std::vector<Real>>(), sorted.wave_direction);
  for (size_t f = 0; f < db.omega.size(); ++f) {
    EXPECT_EQ(j["omega"][f].get<Real>(), db.omega[f]);
    EXPECT_NEAR(j["freq"][f].get<Real>(), db.omega[f] / (2 * pi), 1e-15);
    EXPECT_EQ(j["heave_added_mass"][f].get<Real>(), db.added_mass[f](2, 2));
    for (size_t r = 0; r < 6; ++r)
      for (size_t i = 0; i < 6; ++i) {
        // radiating r, influenced i = our (i, r)
        EXPECT_EQ(j["added_mass"][f][r][i].get<Real>(), db.added_mass[f](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(r)));
        EXPECT_EQ(j["radiation_damping"][f][r][i].get<Real>(), db.radiation_damping[f](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(r)));
      }
    for (size_t h = 0; h < 3; ++h)
      for (size_t i = 0; i < 6; ++i) {
        const Complex x(j["excitation_re"][f][h][i].get<Real>(), j["excitation_im"][f][h][i].get<Real>());
        EXPECT_NEAR(std::abs(x - sorted.excitation(f)(static_cast<Eigen::Index>(h), static_cast<Eigen::Index>(i))), 0.0, 1e-12);
      }
  }
}
