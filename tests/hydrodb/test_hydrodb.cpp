// The NetCDF hydrodynamic database: our files round-trip, Capytaine's layout and time convention
// are read, bad files give clear errors.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <fstream>

#include "seaload/core/errors.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

HydroDatabase sample() {
  HydroDatabase db;
  db.water.density = 1000;
  db.water.gravity = 9.8;
  db.rotation_center = Vec3(1, 0, -0.5);
  db.omega = {0.5, 1.0, 1.5};
  db.wave_direction = {0.0, pi / 2};
  db.dofs = {"surge", "sway", "heave", "roll", "pitch", "yaw", "bending"};
  const int D = 7;
  for (size_t f = 0; f < db.omega.size(); ++f) {
    Eigen::MatrixXd a(D, D), b(D, D);
    Eigen::MatrixXcd fk(2, D), fd(2, D);
    for (int k = 0; k < D; ++k) {
      for (int j = 0; j < D; ++j) {
        a(k, j) = 100 * f + 10 * k + j;  // deliberately not symmetric: the index order is checked
        b(k, j) = -(100 * f + 10 * k + j) / 7.0;
      }
      for (int h = 0; h < 2; ++h) {
        fk(h, k) = Complex(f + k + h, 0.5 * k - h);
        fd(h, k) = Complex(-1.0 * k, f + 0.25 * h);
      }
    }
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(b);
    db.froude_krylov.push_back(fk);
    db.diffraction.push_back(fd);
  }
  db.hydrostatic_stiffness = Eigen::MatrixXd::Identity(D, D) * 3;
  db.hydrostatic_stiffness(2, 4) = 5;
  return db;
}

void expect_same(const HydroDatabase& a, const HydroDatabase& b) {
  EXPECT_EQ(a.dofs, b.dofs);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.wave_direction, b.wave_direction);
  for (size_t f = 0; f < a.omega.size(); ++f) {
    EXPECT_EQ(a.added_mass[f], b.added_mass[f]);
    EXPECT_EQ(a.radiation_damping[f], b.radiation_damping[f]);
    EXPECT_EQ(a.froude_krylov[f], b.froude_krylov[f]);
    EXPECT_EQ(a.diffraction[f], b.diffraction[f]);
  }
}

// Panel data with distinct values everywhere, so an index mix-up shows.
void add_panels(HydroDatabase& db, int panels) {
  PanelPotentials& p = db.panels;
  const long D = static_cast<long>(db.dofs.size()), H = static_cast<long>(db.wave_direction.size());
  for (int i = 0; i < panels; ++i) {
    p.centroid.emplace_back(i, 2 * i, -3 * i);
    p.normal.emplace_back(0, std::sin(i), std::cos(i));
    p.area.push_back(0.5 + i);
    Mat3 m;
    m << i, 1, 2, 1, 3 * i, 4, 2, 4, 5 * i;
    p.second_moment.push_back(m);
  }
  for (size_t f = 0; f < db.omega.size(); ++f) {
    auto table = [&](long cols, Real tag) {
      Eigen::MatrixXcd t(panels, cols);
      for (int i = 0; i < panels; ++i)
        for (long j = 0; j < cols; ++j) t(i, j) = Complex(tag + 1000 * f + 10 * i + j, -(tag + f + i + 0.1 * j));
      return t;
    };
    p.radiation.push_back(table(D, 0));
    p.incident.push_back(table(H, 0.25));
    p.diffraction.push_back(table(H, 0.5));
    p.incident_moment.push_back(table(3 * H, 0.75));
  }
}

void check(int status) { ASSERT_EQ(status, NC_NOERR) << nc_strerror(status); }

}  // namespace

TEST(HydroDb, OurFileRoundTrips) {
  test::TempDir dir;
  const HydroDatabase db = sample();
  write_hydrodb_netcdf(dir / "hydrodb.nc", db);
  EXPECT_FALSE(std::filesystem::exists(dir / ("hydrodb.nc.tmp-" + std::to_string(::getpid()))));
  const HydroDatabase back = read_hydrodb_netcdf(dir / "hydrodb.nc");
  expect_same(db, back);
  EXPECT_EQ(back.water.density, 1000);
  EXPECT_EQ(back.water.gravity, 9.8);
  EXPECT_TRUE(std::isinf(back.water.depth));
  EXPECT_EQ(back.rotation_center, db.rotation_center);
  EXPECT_EQ(back.hydrostatic_stiffness, db.hydrostatic_stiffness);
  EXPECT_EQ(back.inertia_matrix.size(), 0);
}

TEST(HydroDb, PanelPotentialsRoundTrip) {
  test::TempDir dir;
  HydroDatabase db = sample();
  add_panels(db, 5);
  write_hydrodb_netcdf(dir / "hydrodb.nc", db);
  const HydroDatabase back = read_hydrodb_netcdf(dir / "hydrodb.nc");
  expect_same(db, back);
  const PanelPotentials &a = db.panels, &b = back.panels;
  EXPECT_EQ(a.centroid, b.centroid);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.area, b.area);
  EXPECT_EQ(a.second_moment, b.second_moment);
  for (size_t f = 0; f < db.omega.size(); ++f) {
    EXPECT_EQ(a.radiation[f], b.radiation[f]);
    EXPECT_EQ(a.incident[f], b.incident[f]);
    EXPECT_EQ(a.diffraction[f], b.diffraction[f]);
    EXPECT_EQ(a.incident_moment[f], b.incident_moment[f]);
  }
  // A restoring matrix of the wrong size is refused, as are inconsistent panel tables, before
  // anything is written.
  HydroDatabase small = db;
  small.hydrostatic_stiffness = Eigen::MatrixXd::Identity(6, 6);
  EXPECT_THROW(write_hydrodb_netcdf(dir / "bad.nc", small), InputError);
  db.panels.incident_moment.pop_back();
  EXPECT_THROW(write_hydrodb_netcdf(dir / "bad.nc", db), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.nc"));
}

TEST(HydroDb, ReadsCapytainesLayoutAndConjugatesItsTimeConvention) {
  // Written as capytaine.io.xarray lays a dataset out: forces (complex, omega, wave_direction,
  // influenced_dof), rho / g / water_depth as scalar variables, no time_convention attribute
  // (Capytaine uses exp(-i omega t)). Dimensions declared in another order than ours.
  test::TempDir dir;
  const std::string file = (dir / "capytaine.nc").string();
  int nc, d_c, d_w, d_h, d_r, d_i;
  check(nc_create(file.c_str(), NC_NETCDF4, &nc));
  check(nc_def_dim(nc, "complex", 2, &d_c));
  check(nc_def_dim(nc, "influenced_dof", 1, &d_i));
  check(nc_def_dim(nc, "radiating_dof", 1, &d_r));
  check(nc_def_dim(nc, "wave_direction", 2, &d_h));
  check(nc_def_dim(nc, "omega", 2, &d_w));
  int v_w, v_h, v_r, v_i, v_a, v_b, v_fk, v_fd, v_rho, v_g, v_depth;
  check(nc_def_var(nc, "omega", NC_DOUBLE, 1, &d_w, &v_w));
  check(nc_def_var(nc, "wave_direction", NC_DOUBLE, 1, &d_h, &v_h));
  check(nc_def_var(nc, "radiating_dof", NC_STRING, 1, &d_r, &v_r));
  check(nc_def_var(nc, "influenced_dof", NC_STRING, 1, &d_i, &v_i));
  const int rad[3] = {d_w, d_r, d_i}, force[4] = {d_c, d_w, d_h, d_i};
  check(nc_def_var(nc, "added_mass", NC_DOUBLE, 3, rad, &v_a));
  check(nc_def_var(nc, "radiation_damping", NC_DOUBLE, 3, rad, &v_b));
  check(nc_def_var(nc, "Froude_Krylov_force", NC_DOUBLE, 4, force, &v_fk));
  check(nc_def_var(nc, "diffraction_force", NC_DOUBLE, 4, force, &v_fd));
  check(nc_def_var(nc, "rho", NC_DOUBLE, 0, nullptr, &v_rho));
  check(nc_def_var(nc, "g", NC_DOUBLE, 0, nullptr, &v_g));
  check(nc_def_var(nc, "water_depth", NC_DOUBLE, 0, nullptr, &v_depth));
  check(nc_enddef(nc));
  const double w[2] = {1, 2}, h[2] = {0, pi}, a[2] = {10, 20}, b[2] = {1, 2};
  // (complex, omega, direction): re then im.
  const double fk[8] = {1, 2, 3, 4, 0.1, 0.2, 0.3, 0.4}, fd[8] = {5, 6, 7, 8, -1, -2, -3, -4};
  const double rho = 1023, g = 9.81, depth = 30;
  const char* heave[1] = {"Heave"};
  check(nc_put_var_double(nc, v_w, w));
  check(nc_put_var_double(nc, v_h, h));
  check(nc_put_var_string(nc, v_r, heave));
  check(nc_put_var_string(nc, v_i, heave));
  check(nc_put_var_double(nc, v_a, a));
  check(nc_put_var_double(nc, v_b, b));
  check(nc_put_var_double(nc, v_fk, fk));
  check(nc_put_var_double(nc, v_fd, fd));
  check(nc_put_var_double(nc, v_rho, &rho));
  check(nc_put_var_double(nc, v_g, &g));
  check(nc_put_var_double(nc, v_depth, &depth));
  check(nc_close(nc));
  const HydroDatabase db = read_hydrodb_netcdf(file);
  EXPECT_EQ(db.water.density, 1023);
  EXPECT_EQ(db.water.gravity, 9.81);
  EXPECT_EQ(db.water.depth, 30);
  ASSERT_EQ(db.dofs, std::vector<std::string>{"heave"});  // by name, as seaload names it
  EXPECT_EQ(db.added_mass[1](0, 0), 20);
  EXPECT_EQ(db.radiation_damping[0](0, 0), 1);
  // omega index 1, direction index 0: re = 3, im = 0.3 in exp(-i omega t) -> 3 - 0.3 i.
  EXPECT_EQ(db.froude_krylov[1](0, 0), Complex(3, -0.3));
  EXPECT_EQ(db.diffraction[0](1, 0), Complex(6, 2));
}

TEST(HydroDb, BadFilesGiveClearErrors) {
  test::TempDir dir;
  std::ofstream(dir / "not.nc") << "hello";
  try {
    read_hydrodb_netcdf(dir / "not.nc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not.nc"), std::string::npos) << e.what();
  }
  // A NetCDF file without the database's variables names the first one missing.
  int nc;
  check(nc_create((dir / "empty.nc").c_str(), NC_NETCDF4, &nc));
  check(nc_close(nc));
  try {
    read_hydrodb_netcdf(dir / "empty.nc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'omega'"), std::string::npos) << e.what();
  }
  // Inconsistent sizes are refused before anything is written.
  HydroDatabase db = sample();
  db.added_mass.pop_back();
  EXPECT_THROW(write_hydrodb_netcdf(dir / "bad.nc", db), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.nc"));
}

TEST(HydroDb, ReadsWamitOutputWithItsNonDimensionalisation) {
  // Hand-made WAMIT files, ULEN = 2 m, rho = 1000, g = 9.81 (WAMIT User Manual, chapter 4):
  // A = Abar rho L^k, B = Bbar rho L^k omega (k = 3, 4, 5), X = Xbar rho g L^m (m = 2, 3),
  // C = Cbar rho g L^k (k = 2, 3, 4). Period 2 pi s (omega = 1) and pi s (omega = 2).
  test::TempDir dir;
  test::write_text(dir / "b.1", "  0.000000E+00   3   3  9.9E-01\n -1.000000E+00   3   3  4.0E-01\n"
                                "  6.283185E+00   3   3  5.0E-01  1.0E-01\n  6.283185E+00   3   5  2.0E-02  3.0E-03\n"
                                "  6.283185E+00   5   5  4.0E-01  5.0E-02\n  3.141593E+00   3   3  4.5E-01  2.0E-01\n"
                                "  3.141593E+00   5   5  3.0E-01  6.0E-02\n");
  test::write_text(dir / "b.3", "  6.283185E+00  180.0   3  1.118  26.57  1.0  0.5\n  6.283185E+00  180.0   5  0.1  0.0  0.1  0.0\n"
                                "  3.141593E+00  180.0   3  0.5  0.0  0.5  0.0\n  3.141593E+00  180.0   5  0.2  90.0  0.0  0.2\n");
  test::write_text(dir / "b.hst", "   3   3  7.85E-01\n   5   5  1.2E-01\n");
  WamitOptions o;
  o.length = 2;
  o.water.density = 1000;
  o.water.gravity = 9.81;
  const HydroDatabase db = read_wamit(dir / "b.1", o);
  ASSERT_EQ(db.omega.size(), 2u);
  EXPECT_NEAR(db.omega[0], 1.0, 1e-6);  // increasing frequency
  EXPECT_NEAR(db.omega[1], 2.0, 1e-6);
  EXPECT_EQ(db.dofs.size(), 5u);
  EXPECT_NEAR(db.added_mass[0](2, 2), 0.5 * 1000 * 8, 1e-3);
  EXPECT_NEAR(db.radiation_damping[0](2, 2), 0.1 * 1000 * 8 * db.omega[0], 1e-3);
  EXPECT_NEAR(db.added_mass[0](2, 4), 0.02 * 1000 * 16, 1e-3);
  EXPECT_NEAR(db.added_mass[0](4, 4), 0.4 * 1000 * 32, 1e-3);
  EXPECT_NEAR(db.radiation_damping[1](4, 4), 0.06 * 1000 * 32 * db.omega[1], 1e-2);
  EXPECT_NEAR(db.wave_direction[0], pi, 1e-12);
  const Complex x3 = db.excitation(0)(0, 2), x5 = db.excitation(1)(0, 4);
  EXPECT_NEAR(x3.real(), 1.0 * 1000 * 9.81 * 4, 1e-6);
  EXPECT_NEAR(x3.imag(), 0.5 * 1000 * 9.81 * 4, 1e-6);
  EXPECT_NEAR(x5.imag(), 0.2 * 1000 * 9.81 * 8, 1e-6);
  EXPECT_NEAR(db.hydrostatic_stiffness(2, 2), 0.785 * 1000 * 9.81 * 4, 1e-6);
  EXPECT_NEAR(db.hydrostatic_stiffness(4, 4), 0.12 * 1000 * 9.81 * 16, 1e-6);
  // Bad files name the file and line.
  test::write_text(dir / "c.1", "  6.283185E+00   3   3  5.0E-01  1.0E-01\n  6.283185E+00   3   x  5.0E-01  1.0E-01\n");
  test::write_text(dir / "c.3", "  6.283185E+00  180.0   3  1.118  26.57  1.0  0.5\n");
  test::expect_input_error([&] { read_wamit(dir / "c.1"); }, {"c.1:2", "'x'"});
  test::write_text(dir / "d.1", "  6.283185E+00   3   3  5.0E-01  1.0E-01\n  3.0E+00   3   3  5.0E-01  1.0E-01\n");
  test::write_text(dir / "d.3", "  6.283185E+00  180.0   3  1.118  26.57  1.0  0.5\n");
  test::expect_input_error([&] { read_wamit(dir / "d.1"); }, {"period 3", "d.3"});
  test::expect_input_error([&] { read_wamit(dir / "missing.1"); }, {"missing.1", "cannot open"});
}
