// The [responses] study section: RAO tables in the statistics' layout that the statistics read
// back, the cut loads balanced across the cut in the written tables, and clear errors.
#include <gtest/gtest.h>

#include <netcdf.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>

#include "seaload/core/files.hpp"
#include "seaload/environment/contour.hpp"
#include "seaload/environment/scatter.hpp"
#include "seaload/environment/spectrum.hpp"
#include "seaload/stats/long_term.hpp"
#include "seaload/bem/solver.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/stats/transfer_function.hpp"
#include "seaload/study/runner.hpp"
#include "study/box_study.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

// The box (box_study.hpp) with a point and two opposite cuts at x = 0.
const std::string box_study = std::string(test::box_vessel) + R"([hydrodynamics]
omega = [0.5, 1.5, 2.5, 3.5]
headings_deg = [180, 135]
[responses]
roll_damping_fraction = 0.1
[[responses.points]]
name = "bow"
position = [3.0, 0.0, 1.0]
quantities = ["acceleration", "relative_motion"]
[[responses.cuts]]
name = "midship_fore"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
[[responses.cuts]]
name = "midship_aft"
point = [0.0, 0.0, 0.0]
normal = [-1.0, 0.0, 0.0]
)";

}  // namespace

TEST(ResponseStudy, WritesRaoTablesTheStatisticsRead) {
  test::TempDir dir;
  test::write_text(dir / "b.toml", box_study);
  run_study(load_study(dir / "b.toml"), {dir / "out", {}});
  const TransferFunction heave = read_transfer_function(dir / "out" / "raos" / "heave.csv");
  EXPECT_EQ(heave.omega().size(), 4u);
  EXPECT_EQ(heave.heading_deg(), (std::vector<Real>{135, 180}));  // the reader sorts them
  EXPECT_NEAR(heave.amplitude(0.5, 180, 0), 1.0, 0.05);  // long waves: the box rides the wave
  for (const char* f : {"raos/bow_acceleration_z.csv", "raos/bow_relative_motion.csv", "raos/pitch.png",
                        "raos/midship_fore_Mz.csv"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / f)) << f;
  // The two sides of the midship cut, as written: equal amplitudes, opposite phases.
  for (const char* c : {"Fz", "My", "Fy"}) {
    const TransferFunction fore = read_transfer_function(dir / "out" / "raos" / (std::string("midship_fore_") + c + ".csv"));
    const TransferFunction aft = read_transfer_function(dir / "out" / "raos" / (std::string("midship_aft_") + c + ".csv"));
    for (size_t h = 0; h < 2; ++h)
      for (size_t w = 0; w < 4; ++w) {
        const Real a = fore.amplitude_grid()[0][h][w], b = aft.amplitude_grid()[0][h][w];
        EXPECT_NEAR(a, b, 1e-6 * (a + 1));
        if (a > 1) {
          EXPECT_NEAR(std::cos((fore.phase_deg_grid()[0][h][w] - aft.phase_deg_grid()[0][h][w]) * pi / 180), -1.0, 1e-6) << c;
        }
      }
  }
  // The complex RAOs in raos.nc: the heave's amplitude as in its table.
  int nc, var;
  ASSERT_EQ(nc_open((dir / "out" / "raos" / "raos.nc").c_str(), NC_NOWRITE, &nc), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(nc, "heave", &var), NC_NOERR);
  std::vector<double> v(2 * 1 * 2 * 4);  // complex x speed x heading x omega
  ASSERT_EQ(nc_get_var_double(nc, var, v.data()), NC_NOERR);
  nc_close(nc);
  // File headings are as the study gave them (180, 135); the table's are sorted (135, 180).
  for (size_t w = 0; w < 4; ++w) EXPECT_NEAR(std::hypot(v[w], v[8 + w]), heave.amplitude_grid()[0][1][w], 1e-9);
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_GT(summary["results"]["responses"]["added_roll_damping"].get<Real>(), 0);
  EXPECT_TRUE(summary["results"]["responses"]["raos"].contains("midship_aft_Mx"));
}

TEST(ResponseStudy, SpeedsDragAndFins) {
  test::TempDir dir;
  const std::string study = std::string(box_study) + R"([speeds]
knots = [3.0, 0.0]
[viscous]
linearization = "sea_state"
strip_length = 1.0
[viscous.sea_state]
type = "issc"
hs = 2.0
tz = 6.0
[[fins]]
name = "aft"
position = [-2.5, 0.0, -0.8]
area = 0.5
span = 0.6
)";
  test::write_text(dir / "s.toml", study);
  const Study s = load_study(dir / "s.toml");
  EXPECT_EQ(s.speeds_kn, (std::vector<Real>{0.0, 3.0}));
  EXPECT_EQ(s.encounter_grid.method, EncounterGridMethod::interpolated);
  EXPECT_EQ(s.settings["speeds"]["encounter_grid"], "interpolated");
  ASSERT_TRUE(s.viscous);
  EXPECT_EQ(s.viscous->components.size(), 1u);  // the default: the whole hull, Cd 1
  run_study(s, {dir / "out", {}});
  const TransferFunction pitch = read_transfer_function(dir / "out" / "raos" / "pitch.csv");
  EXPECT_EQ(pitch.speed_kn(), (std::vector<Real>{0.0, 3.0}));
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_GT(summary["results"]["responses"]["drag_strips"].get<int>(), 0);
  EXPECT_GT(summary["results"]["responses"]["drag_iterations"]["3 kn"].get<int>(), 1);
  // 4 frequencies x 2 headings: fewer encounter frequencies than a grid would solve, so each one exactly.
  const nlohmann::json& grid = summary["results"]["responses"]["encounter_grid"];
  EXPECT_EQ(grid["panel_solves"], grid["encounter_frequencies"]);
  // The cut loads at 3 kn too, still balanced across the cut.
  const TransferFunction fore = read_transfer_function(dir / "out" / "raos" / "midship_fore_My.csv");
  const TransferFunction aft = read_transfer_function(dir / "out" / "raos" / "midship_aft_My.csv");
  EXPECT_EQ(fore.speed_kn(), (std::vector<Real>{0.0, 3.0}));
  for (size_t h = 0; h < 2; ++h)
    for (size_t w = 0; w < 4; ++w) EXPECT_NEAR(fore.amplitude_grid()[1][h][w], aft.amplitude_grid()[1][h][w], 1e-6 * (fore.amplitude_grid()[1][h][w] + 1));
}

TEST(ResponseStudy, ForwardSpeedByTheTranslatingPulsatingSourceComparedWithTheEncounterMethod) {
  // The box at 5 kn in head seas by the translating-pulsating source (two panel solves), the
  // encounter-frequency method beside it: the RAOs at speed are the source's, the cut still
  // balanced across it, and the report compares the two (figure, CSV, summary).
  test::TempDir dir;
  std::string study = box_study;
  study.replace(study.find("panels = 300"), 12, "panels = 150");
  study.replace(study.find("roll_damping_fraction = 0.1\n"), 28, "");
  const std::string waves = "omega = [0.5, 1.5, 2.5, 3.5]\nheadings_deg = [180, 135]";
  study.replace(study.find(waves), waves.size(),
                "omega = [1.5, 2.0]\nheadings_deg = [180]\nforward_speed = \"translating-pulsating\"\ncompare_forward_speed = true");
  test::write_text(dir / "s.toml", study + "[speeds]\nknots = [0.0, 5.0]\n");
  const Study s = load_study(dir / "s.toml");
  EXPECT_EQ(s.hydrodynamics->forward_speed, ForwardSpeedMethod::translating_pulsating);
  EXPECT_EQ(s.settings["hydrodynamics"]["forward_speed"], "translating-pulsating");
  run_study(s, {dir / "out", {}});
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  const nlohmann::json& r = summary["results"]["responses"];
  EXPECT_EQ(r["translating_pulsating"]["panel_solves"], 2);
  EXPECT_EQ(r["encounter_grid"]["panel_solves"], 2);
  // heave, pitch and the cuts' non-zero components in head seas, each by both methods
  std::set<std::string> compared;
  for (const nlohmann::json& row : r["forward_speed_comparison"]) {
    compared.insert(row["response"].get<std::string>());
    EXPECT_GT(row["peak_translating-pulsating"].get<Real>(), 0);
    EXPECT_GT(row["peak_encounter"].get<Real>(), 0);
  }
  for (const char* name : {"heave", "pitch", "midship_fore_Fx", "midship_fore_Fz", "midship_fore_My"}) EXPECT_EQ(compared.count(name), 1u) << name;
  EXPECT_EQ(compared.count("midship_fore_Fy"), 0u);  // zero by symmetry in head seas
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "forward_speed" / "methods_5kn.png"));
  const std::string csv = read_file(dir / "out" / "forward_speed" / "methods_5kn.csv");
  EXPECT_EQ(csv.rfind("response,unit,speed_kn,heading_deg,omega,amplitude_translating-pulsating,phase_deg_translating-pulsating,"
                      "amplitude_encounter,phase_deg_encounter\n", 0), 0u);
  // The RAO table at 5 kn holds the translating-pulsating heave of the comparison.
  const TransferFunction heave = read_transfer_function(dir / "out" / "raos" / "heave.csv");
  for (const nlohmann::json& row : r["forward_speed_comparison"]) {
    if (row["response"] == "heave") {
      EXPECT_NEAR(std::max(heave.amplitude_grid()[1][0][0], heave.amplitude_grid()[1][0][1]), row["peak_translating-pulsating"].get<Real>(), 1e-6);
    }
  }
  const TransferFunction fore = read_transfer_function(dir / "out" / "raos" / "midship_fore_My.csv");
  const TransferFunction aft = read_transfer_function(dir / "out" / "raos" / "midship_aft_My.csv");
  for (size_t w = 0; w < 2; ++w) EXPECT_NEAR(fore.amplitude_grid()[1][0][w], aft.amplitude_grid()[1][0][w], 1e-6 * fore.amplitude_grid()[1][0][w]);
}

TEST(ResponseStudy, TheTranslatingPulsatingForwardSpeedIsRefusedWhereItCannotApply) {
  test::TempDir dir;
  auto refused = [&](const std::string& hydrodynamics, const std::string& more, std::vector<std::string> words) {
    std::string study = box_study;
    study.replace(study.find("headings_deg = [180, 135]"), 25, "headings_deg = [180, 135]\n" + hydrodynamics);
    test::write_text(dir / "x.toml", study + more);
    test::expect_input_error([&] { load_study(dir / "x.toml"); }, words);
  };
  const std::string moving = "[speeds]\nknots = [0.0, 5.0]\n";
  refused("forward_speed = \"strip\"", moving, {"forward_speed", "strip", "encounter", "translating-pulsating"});
  refused("forward_speed = \"translating-pulsating\"\ndepth = 50.0", moving, {"forward_speed", "deep water"});
  refused("forward_speed = \"translating-pulsating\"", "", {"translating-pulsating", "[speeds]", "above 0"});
  refused("compare_forward_speed = true", "", {"compare_forward_speed", "[speeds]"});
  std::string disturbed = box_study;
  disturbed.replace(disturbed.find("\"relative_motion\""), 17, "\"disturbed_relative_motion\"");
  disturbed.replace(disturbed.find("headings_deg = [180, 135]"), 25, "headings_deg = [180, 135]\nforward_speed = \"translating-pulsating\"");
  test::write_text(dir / "x.toml", disturbed + moving);
  test::expect_input_error([&] { load_study(dir / "x.toml"); }, {"bow", "disturbed_relative_motion", "encounter-frequency grid"});
}

TEST(ResponseStudy, TheEncounterGridAndItsResultsDoNotDependOnTheCache) {
  // 16 frequencies x 3 headings at 4 kn meet more encounter frequencies than the initial grid:
  // the grid is seeded with the database's solves, from the hydrodynamics stage when it solves,
  // from the response stage when the database comes from the cache.
  test::TempDir dir;
  std::string study = box_study;
  study.replace(study.find("omega = [0.5, 1.5, 2.5, 3.5]"), 28, "omega_range = [0.5, 2.0, 16]");
  study.replace(study.find("headings_deg = [180, 135]"), 25, "headings_deg = [180, 135, 45]");
  test::write_text(dir / "s.toml", study + "[speeds]\nknots = [0.0, 4.0]\n");
  const Study s = load_study(dir / "s.toml");
  run_study(s, {dir / "solved", dir / "cache"});
  run_study(s, {dir / "cached", dir / "cache"});
  const auto solved = nlohmann::json::parse(read_file(dir / "solved" / "summary.json"))["results"];
  const auto cached = nlohmann::json::parse(read_file(dir / "cached" / "summary.json"))["results"];
  EXPECT_FALSE(solved["hydrodynamics"]["from_cache"].get<bool>());
  EXPECT_TRUE(cached["hydrodynamics"]["from_cache"].get<bool>());
  EXPECT_EQ(solved["responses"]["encounter_grid"]["database_nodes"], 16);
  EXPECT_EQ(cached["responses"]["encounter_grid"]["nodes_rad_s"], solved["responses"]["encounter_grid"]["nodes_rad_s"]);
  for (const char* table : {"heave.csv", "pitch.csv", "midship_fore_My.csv", "bow_relative_motion.csv"}) {
    const TransferFunction a = read_transfer_function(dir / "solved" / "raos" / table), b = read_transfer_function(dir / "cached" / "raos" / table);
    for (size_t h = 0; h < 3; ++h)
      for (size_t w = 0; w < 16; ++w)
        EXPECT_NEAR(a.amplitude_grid()[1][h][w], b.amplitude_grid()[1][h][w], 1e-9 * (1 + a.amplitude_grid()[1][h][w])) << table;
  }
}

TEST(ResponseStudy, RunsFromADatabaseFileOursOrWamits) {
  // The box solved once; then the same responses from its NetCDF file and from WAMIT files made
  // from it (WAMIT User Manual ch. 4 non-dimensionalisation, ULEN 2 m, about the CoG).
  test::TempDir dir;
  std::string solved(box_study);
  solved = solved.substr(0, solved.find("[[responses.cuts]]"));
  test::write_text(dir / "a.toml", solved);
  run_study(load_study(dir / "a.toml"), {dir / "a", {}});
  const HydroDatabase db = read_hydrodb_netcdf(dir / "a" / "hydrodb.nc");
  const Real L = 2, rho = db.water.density, g = db.water.gravity;
  std::ofstream one(dir / "w.1"), three(dir / "w.3");
  one << std::setprecision(17);
  three << std::setprecision(17);
  auto power = [](int i) { return i >= 3 ? 1 : 0; };
  for (size_t f = 0; f < db.omega.size(); ++f) {
    const Real T = 2 * pi / db.omega[f];
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        const Real scale = rho * std::pow(L, 3 + power(i) + power(j));
        one << T << " " << i + 1 << " " << j + 1 << " " << db.added_mass[f](i, j) / scale << " "
            << db.radiation_damping[f](i, j) / (scale * db.omega[f]) << "\n";
      }
      for (size_t h = 0; h < db.wave_direction.size(); ++h) {
        const Complex x = db.excitation(f)(h, i) / (rho * g * std::pow(L, 2 + power(i)));
        three << T << " " << db.wave_direction[h] * 180 / pi << " " << i + 1 << " " << std::abs(x) << " " << std::arg(x) * 180 / pi
              << " " << x.real() << " " << x.imag() << "\n";
      }
    }
  }
  one.close();
  three.close();
  const std::string header = solved.substr(0, solved.find("[hydrodynamics]"));
  const std::string rest = solved.substr(solved.find("[responses]"));
  const std::string cog = "rotation_center = [0.0, 0.0, -0.3]\nwamit_length = 2.0\n";
  test::write_text(dir / "b.toml", header + "[hydrodynamics]\ndatabase = \"a/hydrodb.nc\"\n" + rest);
  test::write_text(dir / "c.toml", header + "[hydrodynamics]\ndatabase = \"w.1\"\n" + cog + rest);
  run_study(load_study(dir / "b.toml"), {dir / "b", {}});
  run_study(load_study(dir / "c.toml"), {dir / "c", {}});
  for (const char* r : {"heave", "pitch", "bow_acceleration_z"}) {
    const auto a = read_transfer_function(dir / "a" / "raos" / (std::string(r) + ".csv")).amplitude_grid();
    const auto b = read_transfer_function(dir / "b" / "raos" / (std::string(r) + ".csv")).amplitude_grid();
    const auto c = read_transfer_function(dir / "c" / "raos" / (std::string(r) + ".csv")).amplitude_grid();
    for (size_t h = 0; h < a[0].size(); ++h)
      for (size_t w = 0; w < a[0][h].size(); ++w) {
        // The file-based runs take the restoring from the mesh's hydrostatics, the solved one from
        // its panels: the same flat panels here (a box), so the same to rounding.
        EXPECT_NEAR(b[0][h][w], a[0][h][w], 1e-8 * (1 + a[0][h][w])) << r;
        EXPECT_NEAR(c[0][h][w], a[0][h][w], 1e-8 * (1 + a[0][h][w])) << r;
      }
  }
  // What a file-based database cannot give is refused clearly.
  test::write_text(dir / "d.toml", header + "[hydrodynamics]\ndatabase = \"a/hydrodb.nc\"\n" + rest + "[speeds]\nknots = [0.0, 5.0]\n");
  test::expect_input_error([&] { run_study(load_study(dir / "d.toml"), {dir / "d", {}}); }, {"[speeds]", "panel solver"});
  test::write_text(dir / "e.toml", header + "[hydrodynamics]\ndatabase = \"nothing.nc\"\n" + rest);
  test::expect_input_error([&] { load_study(dir / "e.toml"); }, {"database", "does not exist"});
}

TEST(ResponseStudy, GeneralisedModesFromAShapeFile) {
  // A 20 m barge with a vertical bending-like mode w = cos(2 pi x / L) at its panel centroids.
  test::TempDir dir;
  BoxParameters p;
  p.length = 20;
  p.beam = 2;
  p.draft = 1;
  MeshDensity d;
  d.panel_size = 1.0;
  const BemSolver probe(generate_box(p, d), BemOptions{});
  std::ofstream shapes(dir / "modes.csv");
  shapes << std::setprecision(17) << "x,y,z,bend_ux,bend_uy,bend_uz\n";
  for (const Vec3& c : probe.panel_centroids()) shapes << c.x() << "," << c.y() << "," << c.z() << ",0,0," << std::cos(2 * pi * c.x() / 20) << "\n";
  shapes.close();
  const std::string study = R"(seaload_study = 1
name = "barge"
[vessel]
[vessel.generator]
shape = "box"
length = 20.0
beam = 2.0
draft = 1.0
panel_size = 1.0
[vessel.mass]
cog = [0.0, 0.0, -0.3]
radii_of_gyration = [0.7, 5.8, 5.8]
[hydrodynamics]
omega = [0.6, 0.8, 1.0, 1.2, 1.5, 2.0]
headings_deg = [180]
[modes]
shapes = "modes.csv"
generalized_mass = [20500.0]
generalized_stiffness = [4.0e5]
generalized_damping = [1.0e3]
[responses]
[[responses.points]]
name = "bow"
position = [10.0, 0.0, 1.0]
quantities = ["motion"]
[responses.points.modal_displacement]
bend = [0.0, 0.0, 1.0]
[[responses.cuts]]
name = "midship"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
components = ["My"]
[responses.cuts.modal_loads]
bend = [0.0, 0.0, 0.0, 0.0, 2.0e5, 0.0]
[[responses.stresses]]
name = "deck"
[responses.stresses.modal_stress]
bend = [3.0e6, 1.0e6, 0.0, 0.5e6, 0.0, 0.0]
[responses.stresses.sea_state]
type = "issc"
hs = 2.0
tz = 6.0
)";
  test::write_text(dir / "m.toml", study);
  run_study(load_study(dir / "m.toml"), {dir / "out", {}});
  const TransferFunction bend = read_transfer_function(dir / "out" / "raos" / "bend.csv");
  EXPECT_GT(bend.amplitude_grid()[0][0][1], 0);
  // Modal summation with one mode: the cut's My and the stress components are the mode's
  // amplitude times the given values.
  const TransferFunction my = read_transfer_function(dir / "out" / "raos" / "midship_My.csv");
  const TransferFunction sxx = read_transfer_function(dir / "out" / "raos" / "deck_sxx.csv");
  const Real variance_p = [&] {
    // Trapezoidal over the table's frequencies, ISSC Hs 2 m, Tz 6 s.
    const SpectrumPtr sea = issc_spectrum(2.0, 6.0, PeriodKind::zero_crossing);
    const auto& w = bend.omega();
    Real v = 0;
    for (size_t k = 0; k + 1 < w.size(); ++k)
      v += 0.5 * (w[k + 1] - w[k]) *
           (std::pow(bend.amplitude_grid()[0][0][k], 2) * sea->density(w[k]) + std::pow(bend.amplitude_grid()[0][0][k + 1], 2) * sea->density(w[k + 1]));
    return v;
  }();
  for (size_t k = 0; k < bend.omega().size(); ++k) {
    EXPECT_NEAR(my.amplitude_grid()[0][0][k], 2.0e5 * bend.amplitude_grid()[0][0][k], 1e-6 * my.amplitude_grid()[0][0][k]);
    EXPECT_NEAR(sxx.amplitude_grid()[0][0][k], 3.0e6 * bend.amplitude_grid()[0][0][k], 1e-6 * sxx.amplitude_grid()[0][0][k]);
  }
  // The bow moves with the mode too: u_z = xi3 - (x - x_ref) theta5 + p u_z,bend (reference at the
  // centre of gravity, x_ref = 0).
  auto complex_rao = [&](const char* name, size_t k) {
    const TransferFunction t = read_transfer_function(dir / "out" / "raos" / (std::string(name) + ".csv"));
    return std::polar(t.amplitude_grid()[0][0][k], t.phase_deg_grid()[0][0][k] * pi / 180);
  };
  for (size_t k = 0; k < bend.omega().size(); ++k) {
    const Complex expected = complex_rao("heave", k) - 10.0 * complex_rao("pitch", k) + complex_rao("bend", k);
    EXPECT_LT(std::abs(complex_rao("bow_motion_z", k) - expected), 1e-6 * std::abs(expected)) << k;
  }
  // One mode: sigma(t) = p(t) s, so the von Mises stress is |p(t)| sqrt(s^T Q s) and its RMS that
  // times the RMS of p: sqrt(sxx^2 + syy^2 - sxx syy + 3 txy^2) = sqrt(7.75) MPa per unit p.
  const auto summary_m = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  const Real rms = summary_m["results"]["responses"]["von_mises_rms"]["deck"][0]["rms_pa"].get<Real>();
  EXPECT_NEAR(rms, std::sqrt(7.75e12 * variance_p), 1e-6 * rms);
  // A mode without values, or values for a mode that is not there, is refused.
  std::string missing = study;
  missing.replace(missing.find("bend = [3.0e6"), 4, "bent");
  test::write_text(dir / "o.toml", missing);
  test::expect_input_error([&] { run_study(load_study(dir / "o.toml"), {dir / "o", {}}); }, {"deck", "no values", "bend"});
  const HydroDatabase db = read_hydrodb_netcdf(dir / "out" / "hydrodb.nc");
  EXPECT_EQ(db.dofs.back(), "bend");
  // The mode count must match.
  std::string two = study;
  two.replace(two.find("generalized_mass = [20500.0]"), 28, "generalized_mass = [1.0, 2.0]");
  test::write_text(dir / "n.toml", two);
  test::expect_input_error([&] { load_study(dir / "n.toml"); }, {"generalized_mass", "one value per mode"});
}

TEST(ResponseStudy, BadSettingsAreRefusedUpFront) {
  test::TempDir dir;
  auto refused = [&](const std::string& text, std::vector<std::string> words) {
    test::write_text(dir / "x.toml", text);
    test::expect_input_error([&] { load_study(dir / "x.toml"); }, words);
  };
  const std::string base(box_study);
  refused(base + "speed = 3\n", {"speed", "responses"});  // unknown key in [responses] (the last table)
  refused(base + "[[responses.stresses]]\nname = \"s\"\n[responses.stresses.modal_stress]\nm = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n",
          {"stresses", "'s'", "[modes]"});
  refused(base + "[[responses.stresses]]\nname = \"s\"\n[responses.stresses.modal_stress]\nm = [1.0, 0.0]\n", {"m", "six", "found 2"});
  const std::string totals_only = R"(seaload_study = 1
name = "t"
[vessel]
[vessel.generator]
shape = "box"
[vessel.mass]
cog = [0.0, 0.0, -0.3]
[hydrodynamics]
omega = [1.0]
[responses]
[[responses.cuts]]
name = "c"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
)";
  refused(totals_only, {"mass.items"});
  std::string twice = base;
  twice.replace(twice.find("midship_aft"), 11, "midship_fore");
  refused(twice, {"midship_fore", "twice"});
  std::string bad_quantity = base;
  bad_quantity.replace(bad_quantity.find("\"relative_motion\""), 17, "\"jerk\"");
  refused(bad_quantity, {"jerk", "quantities"});
  refused(base + "components = [\"Fx\", \"x \"]\n", {"components", "'x '"});
  refused(base + "[viscous]\nlinearization = \"sea_state\"\n", {"[viscous.sea_state]"});
  refused(base + "[viscous]\ncd = 1.0\n", {"cd", "viscous"});
  refused(base + "[speeds]\nknots = [0.0, 5.0]\nencounter_grid = \"coarse\"\n", {"encounter_grid", "coarse", "interpolated", "exact"});
  refused(base + "[speeds]\nknots = [0.0, 5.0]\nencounter_grid_tolerance = 0.0\n", {"encounter_grid_tolerance"});
  refused(base + "[[fins]]\nname = \"f\"\nposition = [0.0, 0.0, -0.5]\nspan = 1.0\n", {"area", "fins"});
  std::string no_hydro = base.substr(0, base.find("[hydrodynamics]")) + base.substr(base.find("[responses]"));
  refused(no_hydro, {"[hydrodynamics]"});
}

TEST(ResponseStudy, LongTermStatisticsWithRaosPerSeaState) {
  // Without drag the RAOs per sea state are the study's RAOs: the design values equal those of the
  // written tables read back by [statistics] raos. With drag linearized per sea state they differ
  // from the regular-wave linearization's, and each distinct sea state is solved once.
  test::TempDir dir;
  const std::string climate = std::string("[environment]\nscatter = \"") + SEALOAD_TEST_DATA + "/iacs_rec34_north_atlantic.csv\"\n";
  test::write_text(dir / "a.toml", std::string(box_study) + climate);
  run_study(load_study(dir / "a.toml"), {dir / "a", {}});
  test::write_text(dir / "b.toml", std::string(box_study) + climate +
                                       "[statistics]\nraos = [\"a/raos/heave.csv\", \"a/raos/midship_fore_My.csv\"]\n"
                                       "responses = [\"heave\", \"midship_fore_My\"]\n");
  run_study(load_study(dir / "b.toml"), {dir / "b", {}});
  const auto b = nlohmann::json::parse(read_file(dir / "b" / "summary.json"))["results"];
  for (size_t k = 0; k < 2; ++k) {
    const Real from_tables = b["long_term"][k]["design_value"].get<Real>();
    const Real per_sea_state = b["responses"]["long_term_per_sea_state"][k]["design_value"].get<Real>();
    EXPECT_GT(from_tables, 0);
    EXPECT_NEAR(per_sea_state, from_tables, 1e-6 * from_tables) << k;
  }
  // With drag: a scatter diagram of one sea state (ISSC Hs 1 m, Tz 2.5 s, at the box's heave
  // resonance) and the drag linearized in regular waves of 5 cm. Per sea state the stage solves
  // the motions with the drag linearized in that sea state: its design value is that of the table
  // a run linearized in the same sea state writes, and that table differs from the regular one.
  test::write_text(dir / "one.csv", "Hs_m\\Tz_s,2.5\n1.0,1\n");
  const std::string one = "[environment]\nscatter = \"one.csv\"\n";
  const std::string drag = "[viscous]\nstrip_length = 1.0\n";
  test::write_text(dir / "g.toml", std::string(box_study) + one + drag +
                                       "linearization = \"sea_state\"\n[viscous.sea_state]\ntype = \"issc\"\nhs = 1.0\ntz = 2.5\n");
  run_study(load_study(dir / "g.toml"), {dir / "g", {}});
  test::write_text(dir / "h.toml", std::string(box_study) + one + drag + "linearization = \"regular\"\nwave_amplitude = 0.05\n" +
                                       "[statistics]\nraos = [\"g/raos/heave.csv\"]\nresponses = [\"heave\"]\n");
  run_study(load_study(dir / "h.toml"), {dir / "h", {}});
  const auto h = nlohmann::json::parse(read_file(dir / "h" / "summary.json"))["results"];
  const Real sea_table = h["long_term"][0]["design_value"].get<Real>();
  EXPECT_NEAR(h["responses"]["long_term_per_sea_state"][0]["design_value"].get<Real>(), sea_table, 1e-6 * sea_table);
  const TransferFunction in_sea = read_transfer_function(dir / "g" / "raos" / "heave.csv");
  const TransferFunction regular = read_transfer_function(dir / "h" / "raos" / "heave.csv");
  EXPECT_LT(in_sea.amplitude(2.5, 180, 0), 0.9 * regular.amplitude(2.5, 180, 0));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "h" / "longterm_per_sea_state.csv"));
  // A name the study does not compute is refused.
  test::write_text(dir / "f.toml", std::string(box_study) + climate + "[statistics]\nresponses = [\"nothing\"]\n");
  test::expect_input_error([&] { run_study(load_study(dir / "f.toml"), {dir / "f", {}}); }, {"no response", "'nothing'"});
}

TEST(ResponseStudy, CutMomentsAboutAReferenceAndNonDimensional) {
  // The same plane x = 0 twice: once with its point at the origin and the moments taken about r,
  // once with its point at r. Both integrate over the same part, the second about r directly.
  test::TempDir dir;
  std::string study = box_study;
  study = study.substr(0, study.find("[[responses.cuts]]")) + R"([[responses.cuts]]
name = "moved"
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]
moment_reference = [0.0, 0.4, -0.6]
non_dimensional = true
[[responses.cuts]]
name = "at_r"
point = [0.0, 0.4, -0.6]
normal = [1.0, 0.0, 0.0]
)";
  test::write_text(dir / "m.toml", study);
  run_study(load_study(dir / "m.toml"), {dir / "out", {}});
  auto rao = [&](const std::string& name) { return read_transfer_function(dir / "out" / "raos" / (name + ".csv")); };
  for (const char* c : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) {
    const TransferFunction moved = rao(std::string("moved_") + c), at_r = rao(std::string("at_r_") + c);
    Real largest = 0;
    for (const auto& row : at_r.amplitude_grid()[0])
      for (Real a : row) largest = std::max(largest, a);
    for (size_t h = 0; h < 2; ++h)
      for (size_t w = 0; w < 4; ++w) EXPECT_NEAR(moved.amplitude_grid()[0][h][w], at_r.amplitude_grid()[0][h][w], 1e-9 * largest) << c;
    // Keane et al.'s scaling: forces over rho g V / L, moments over rho g V (box: V = 12 m^3, L = 6 m).
    const TransferFunction nd = rao(std::string("moved_") + c + "_nd");
    const Real rho_g_volume = 1025 * 9.81 * 12, scale = c[0] == 'M' ? rho_g_volume : rho_g_volume / 6;
    for (size_t h = 0; h < 2; ++h)
      for (size_t w = 0; w < 4; ++w) EXPECT_NEAR(nd.amplitude_grid()[0][h][w] * scale, moved.amplitude_grid()[0][h][w], 1e-9 * largest + 1e-9) << c;
  }
}

TEST(ResponseStudy, ShortTermDesignTable) {
  test::TempDir dir;
  const std::string design = std::string(box_study) + R"([design]
responses = ["heave", "midship_fore_My"]
duration_hours = 3.0
[[design.sea_states]]
type = "issc"
hs = 2.0
tz = 5.0
)";
  test::write_text(dir / "d.toml", design);
  run_study(load_study(dir / "d.toml"), {dir / "out", {}});
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  const auto& rows = summary["results"]["design"]["short_term"];
  ASSERT_EQ(rows.size(), 4u);  // 2 responses x 2 headings x 1 speed
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / "design_short_term.csv"));
  // Without drag the RAOs do not depend on the sea state: the table's heave equals the moments of
  // the written heave RAO in the same spectrum.
  const TransferFunction heave = read_transfer_function(dir / "out" / "raos" / "heave.csv");
  const SpectrumPtr sea = issc_spectrum(2.0, 5.0, PeriodKind::zero_crossing);
  for (const auto& r : rows) {
    if (r["response"] != "heave") continue;
    const ResponseMoments m = response_moments(heave, *sea, r["heading_deg"].get<Real>(), 0);
    EXPECT_NEAR(r["significant_amplitude"].get<Real>(), 2 * std::sqrt(m.m0), 1e-9);
    EXPECT_EQ(r["unit"], "m");
  }
  // Bad [design] sections are refused up front.
  for (const auto& [extra, message] : std::vector<std::pair<std::string, std::string>>{
           {"[design]\nresponses = [\"heave\"]\n", "design.sea_states"},
           {"[design]\nresponses = [\"heave\"]\nfractile = 1.5\n[[design.sea_states]]\ntype = \"issc\"\nhs = 2.0\ntz = 5.0\n", "fractile"},
           {"[design]\n[[design.sea_states]]\ntype = \"issc\"\nhs = 2.0\ntz = 5.0\n", "responses"}}) {
    test::write_text(dir / "bad.toml", std::string(box_study) + extra);
    test::expect_input_error([&] { load_study(dir / "bad.toml"); }, {message});
  }
  test::write_text(dir / "nores.toml", std::string(box_study) + "[design]\nresponses = [\"nothing\"]\n[[design.sea_states]]\ntype = \"issc\"\nhs = 2.0\ntz = 5.0\n");
  test::expect_input_error([&] { run_study(load_study(dir / "nores.toml"), {dir / "nores", {}}); }, {"'nothing'"});
}

TEST(ResponseStudy, LongTermAndContourLineDesignTables) {
  // Without drag the RAOs do not depend on the sea state: the design table's long-term values
  // equal those of the written heave table over the same scatter diagram (the statistics' own
  // path, long_term_cases), and its contour-line value the largest 0.9-fractile extreme of that
  // table over the contour's points computed here from the spectral moments.
  test::TempDir dir;
  const std::string study = std::string(box_study) + "[environment]\nscatter = \"" + SEALOAD_TEST_DATA +
                            "/iacs_rec34_north_atlantic.csv\"\njoint_model = \"dnv-north-atlantic\"\n"
                            "[design]\nresponses = [\"heave\"]\nreturn_periods_years = [25]\n"
                            "[[design.sea_states]]\ntype = \"issc\"\nhs = 2.0\ntz = 5.0\n";
  test::write_text(dir / "d.toml", study);
  run_study(load_study(dir / "d.toml"), {dir / "out", {}});
  const auto design = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"]["design"];
  const TransferFunction heave = read_transfer_function(dir / "out" / "raos" / "heave.csv");
  const ScatterDiagram scatter = read_scatter_diagram(std::string(SEALOAD_TEST_DATA) + "/iacs_rec34_north_atlantic.csv");
  LongTermSetup setup;
  setup.headings = uniform_headings(heave);
  setup.speeds = equally_likely(heave.speed_kn());
  const LongTermStatistics st(long_term_cases(heave, scatter, setup), scatter.duration_hours);
  ASSERT_EQ(design["long_term"].size(), 2u);  // 1e-8 per cycle and 25 years
  EXPECT_NEAR(design["long_term"][0]["design_value"].get<Real>() / st.value_at_probability(1e-8), 1.0, 1e-6);
  const Real x25 = st.value_for_return_period(25);
  EXPECT_NEAR(design["long_term"][1]["design_value"].get<Real>() / x25, 1.0, 1e-6);
  EXPECT_FALSE(design["long_term"][1]["dominant_sea_states"].empty());
  const EnvironmentalContour contour =
      environmental_contour(predefined_joint_model("dnv-north-atlantic"), 25, scatter.duration_hours, ContourMethod::iform, 180);
  Real largest = 0;
  for (const auto& [hs, tz] : contour.points) {
    const SpectrumPtr sea = issc_spectrum(hs, tz, PeriodKind::zero_crossing);
    for (Real heading : heave.heading_deg()) {
      const ResponseMoments m = response_moments(heave, *sea, heading, 0);
      const Real cycles = scatter.duration_hours * 3600 / (2 * pi * std::sqrt(m.m0 / m.m2));
      largest = std::max(largest, std::sqrt(2 * m.m0 * std::log(cycles / -std::log(0.9))));
    }
  }
  ASSERT_EQ(design["contour_line"].size(), 1u);
  EXPECT_NEAR(design["contour_line"][0]["value"].get<Real>() / largest, 1.0, 1e-6);
  EXPECT_NEAR(design["contour_line"][0]["ratio_to_long_term"].get<Real>(), largest / x25, 1e-5);
  // Return periods need a climate.
  test::write_text(dir / "bad.toml", std::string(box_study) + "[design]\nresponses = [\"heave\"]\nreturn_periods_years = [25]\n"
                                                               "[[design.sea_states]]\ntype = \"issc\"\nhs = 2.0\ntz = 5.0\n");
  test::expect_input_error([&] { load_study(dir / "bad.toml"); }, {"return_periods_years"});
}

TEST(ResponseStudy, HsTzMapOfAResponse) {
  // Without drag the map's largest significant heave over the populated cells is that of the
  // written heave table in each cell's ISSC spectrum, found here over the cells directly.
  test::TempDir dir;
  const std::string scatter = std::string(SEALOAD_TEST_DATA) + "/iacs_rec34_north_atlantic.csv";
  test::write_text(dir / "m.toml", std::string(box_study) + "[environment]\nscatter = \"" + scatter +
                                       "\"\n[design]\nresponses = [\"heave\"]\n[[design.sea_states]]\ntype = \"issc\"\nhs = 2.0\ntz = 5.0\n"
                                       "[[design.maps]]\nresponse = \"heave\"\nheading_deg = 135\n");
  run_study(load_study(dir / "m.toml"), {dir / "out", {}});
  const auto maps = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"]["design"]["maps"];
  ASSERT_EQ(maps.size(), 1u);
  const TransferFunction heave = read_transfer_function(dir / "out" / "raos" / "heave.csv");
  const ScatterDiagram sd = read_scatter_diagram(scatter);
  Real largest = 0;
  for (int i = 0; i < sd.counts.rows(); ++i)
    for (int j = 0; j < sd.counts.cols(); ++j)
      if (sd.counts(i, j) > 0)
        largest = std::max(largest, 2 * std::sqrt(response_moments(heave, *issc_spectrum(sd.hs[i], sd.period[j], sd.period_kind), 135, 0).m0));
  EXPECT_NEAR(maps[0]["largest_over_populated_cells"].get<Real>() / largest, 1.0, 1e-6);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out" / maps[0]["plot"].get<std::string>()));
  // A heading the study does not solve is refused.
  test::write_text(dir / "bad.toml", std::string(box_study) + "[environment]\nscatter = \"" + scatter +
                                         "\"\n[design]\nresponses = [\"heave\"]\n[[design.sea_states]]\ntype = \"issc\"\nhs = 2.0\ntz = 5.0\n"
                                         "[[design.maps]]\nresponse = \"heave\"\nheading_deg = 100\n");
  test::expect_input_error([&] { run_study(load_study(dir / "bad.toml"), {dir / "bad", {}}); }, {"heading_deg"});
}

TEST(ResponseStudy, DisturbedRelativeMotionAtRestAndAtSpeed) {
  // A point beside the box: against the disturbed surface (the box's scattered and radiated waves
  // there) its relative motion differs from the incident-only one; in long waves both vanish (the
  // box and the water move together). At speed it comes from the encounter-frequency grid, whose
  // waves at rest are the database's.
  test::TempDir dir;
  std::string study = box_study;
  auto replace_in = [&](const std::string& from, const std::string& to) { study.replace(study.find(from), from.size(), to); };
  replace_in("quantities = [\"acceleration\", \"relative_motion\"]", "quantities = [\"relative_motion\", \"disturbed_relative_motion\"]");
  replace_in("position = [3.0, 0.0, 1.0]", "position = [0.0, 2.0, 1.0]");
  test::write_text(dir / "d.toml", study);
  run_study(load_study(dir / "d.toml"), {dir / "d", {}});
  const TransferFunction incident = read_transfer_function(dir / "d" / "raos" / "bow_relative_motion.csv");
  const TransferFunction disturbed = read_transfer_function(dir / "d" / "raos" / "bow_disturbed_relative_motion.csv");
  EXPECT_GT(std::abs(disturbed.amplitude(2.5, 180, 0) - incident.amplitude(2.5, 180, 0)), 0.05 * incident.amplitude(2.5, 180, 0));
  EXPECT_LT(disturbed.amplitude(0.5, 180, 0), 0.1);
  test::write_text(dir / "s.toml", study + "[speeds]\nknots = [0.0, 5.0]\n");
  run_study(load_study(dir / "s.toml"), {dir / "s", {}});
  const TransferFunction moving = read_transfer_function(dir / "s" / "raos" / "bow_disturbed_relative_motion.csv");
  const TransferFunction moving_incident = read_transfer_function(dir / "s" / "raos" / "bow_relative_motion.csv");
  for (Real w : {0.5, 1.5, 2.5}) EXPECT_NEAR(moving.amplitude(w, 180, 0), disturbed.amplitude(w, 180, 0), 1e-6) << w;
  EXPECT_GT(std::abs(moving.amplitude(2.5, 180, 1) - moving_incident.amplitude(2.5, 180, 1)), 0.05 * moving_incident.amplitude(2.5, 180, 1));
  EXPECT_LT(moving.amplitude(0.5, 180, 1), 0.1);
}
