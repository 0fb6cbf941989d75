// [structure]: a study whose generalised modes are a CalculiX model's (ccx in the loop): a 20 m
// barge as a free-free beam. Its modes reach the panels, the principal coordinates, the stress at a
// node of the model (modal summation of ccx's stresses) and the dry and wet frequencies reach the
// report; decks in the wrong units, models that do not cover the hull, and keys that need the
// structure are refused.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "seaload/core/files.hpp"
#include "seaload/stats/transfer_function.hpp"
#include "seaload/structure/calculix.hpp"
#include "seaload/study/runner.hpp"
#include "structure/beam_decks.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

// The barge's beam (tests/structure/test_hydroelastic.cpp): on the centreline at half draft,
// carrying the displaced mass 1025 x 40 kg; two-node mode near 3 rad/s dry.
test::BeamDeck barge_beam() {
  test::BeamDeck d;
  d.length = 20, d.x0 = -10, d.z = -0.5, d.elements = 20;
  d.width = 1.0, d.height = 0.5;
  d.density = 1025.0 * 40 / (20 * d.area());
  d.youngs_modulus = 5.66e8;
  return d;
}

std::string barge_study(const std::string& structure_extra = "", const std::string& responses_extra = "") {
  return R"(seaload_study = 1
name = "barge"
[vessel]
[vessel.generator]
shape = "box"
length = 20.0
beam = 2.0
draft = 1.0
panel_size = 1.0
[vessel.mass]
cog = [0.0, 0.0, -0.5]
radii_of_gyration = [0.5, 5.8, 5.8]
[hydrodynamics]
omega = [1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
headings_deg = [180, 90]
[structure]
deck = "barge.inp"
modes = 2
)" + structure_extra +
         R"([responses]
[[responses.points]]
name = "bow"
position = [10.0, 0.0, 0.0]
quantities = ["motion"]
[[responses.stresses]]
name = "keel"
position = [0.0, 0.5, -0.75]
)" + responses_extra;
}

}  // namespace

TEST(StructureStudy, CcxModesReachTheResponsesAndTheReport) {
  test::TempDir dir;
  const test::BeamDeck d = barge_beam();
  test::write_beam_deck(dir / "barge.inp", d);
  const std::string sea = "type = \"issc\"\nhs = 2.0\ntz = 5.0\n";
  test::write_text(dir / "s.toml", barge_study("damping_ratios = [0.01, 0.03]\n", "[responses.stresses.sea_state]\n" + sea + "[[responses.von_mises_sea_states]]\n" + sea +
                                                   "[[responses.cuts]]\nname = \"midship\"\npoint = [0.0, 0.0, 0.0]\nnormal = [1.0, 0.0, 0.0]\n"
                                                   "components = [\"Fz\", \"My\"]\n"));
  run_study(load_study(dir / "s.toml"), {dir / "out", {}});
  for (const char* file : {"structure/ccx/deck.frd", "structure/ccx/ccx.log", "structure/modes.csv", "structure/modes.vtk", "structure/mode7.vtk",
                           "structure/mode7.png", "raos/mode7.csv", "raos/keel_sxx.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  const nlohmann::json& results = summary["results"];
  ASSERT_EQ(results["structure"]["dry_modes"].size(), 2u);
  // Mode 7 is the beam's vertical two-node mode, mode 8 the horizontal one (the 1 m width is the
  // 0.5 m height's double: omega twice the vertical's dry; wet, with no restoring of its own, and
  // above the waves' frequencies, by the added mass at infinite frequency).
  const nlohmann::json& modes = results["responses"]["generalized_modes"];
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_EQ(modes[0]["added_mass_from"], "database");
  EXPECT_EQ(modes[1]["added_mass_from"], "infinite_frequency");
  EXPECT_NEAR(modes[1]["dry_natural_frequency_rad_s"].get<Real>() / modes[0]["dry_natural_frequency_rad_s"].get<Real>(), 2.0, 0.02);
  EXPECT_LT(modes[1]["wet_natural_frequency_rad_s"].get<Real>(), modes[1]["dry_natural_frequency_rad_s"].get<Real>());
  for (const nlohmann::json& m : modes) {
    const Real dry = m["dry_natural_frequency_rad_s"], wet = m["wet_natural_frequency_rad_s"];
    EXPECT_GT(dry, 0);
    EXPECT_GT(wet, 0);
    std::printf("%s: dry %.3f rad/s, wet %.3f rad/s (%s)\n", m["mode"].get<std::string>().c_str(), dry, wet, m["added_mass_from"].get<std::string>().c_str());
  }
  // Its generalised damping: 2 zeta omega with unit generalised mass.
  const nlohmann::json& first = results["structure"]["dry_modes"][0];
  const nlohmann::json& second = results["structure"]["dry_modes"][1];
  EXPECT_NEAR(first["generalized_damping"].get<Real>(), 2 * 0.01 * first["natural_frequency_rad_s"].get<Real>(), 1e-12);
  EXPECT_NEAR(second["generalized_damping"].get<Real>(), 2 * 0.03 * second["natural_frequency_rad_s"].get<Real>(), 1e-12);
  EXPECT_EQ(first["generalized_mass"].get<Real>(), 1.0);

  // The keel stress is the modal summation of ccx's stresses at the model's node nearest to it.
  ModeRequest request;
  request.distortion_modes = 2;
  const DryModes ccx = run_calculix_modes(dir / "barge.inp", request, dir / "again");
  size_t node = 0;
  const Vec3 keel(0.0, 0.5, -0.75);
  for (size_t q = 0; q < ccx.result_position.size(); ++q)
    if ((ccx.result_position[q] - keel).norm() < (ccx.result_position[node] - keel).norm()) node = q;
  EXPECT_LT((ccx.result_position[node] - keel).norm(), 1e-9);  // a corner of the section
  auto rao = [&](const std::string& name, size_t h, size_t f) {
    const TransferFunction t = read_transfer_function(dir / "out" / "raos" / (name + ".csv"));
    return std::polar(t.amplitude_grid()[0][h][f], t.phase_deg_grid()[0][h][f] * pi / 180);
  };
  for (size_t f = 0; f < 6; ++f)
    for (size_t h = 0; h < 2; ++h) {
      const Complex expected = rao("mode7", h, f) * ccx.modes[6].stress[node][0] + rao("mode8", h, f) * ccx.modes[7].stress[node][0];
      EXPECT_LT(std::abs(rao("keel_sxx", h, f) - expected), 1e-6 * std::abs(expected) + 1e-9) << f << " " << h;
    }
  // The midship cut through the beam: the modal summation of ccx's section loads there.
  const std::vector<Vec6> section = modal_section_loads(ccx, {Vec3::Zero(), Vec3::UnitX()}, {}, Vec3::Zero());
  for (size_t f = 0; f < 6; ++f)
    for (size_t h = 0; h < 2; ++h)
      for (const auto& [component, c] : {std::pair{"Fz", 2}, std::pair{"My", 4}}) {
        const Complex expected = rao("mode7", h, f) * section[6][c] + rao("mode8", h, f) * section[7][c];
        EXPECT_LT(std::abs(rao(std::string("midship_") + component, h, f) - expected), 1e-6 * std::abs(expected) + 1e-6) << component << f << h;
      }
  // With one stress point, the spatial mean RMS von Mises stress is that point's, in the same sea.
  ASSERT_EQ(results["responses"]["von_mises_spatial_mean"].size(), 2u);
  for (const nlohmann::json& mean : results["responses"]["von_mises_spatial_mean"]) {
    bool found = false;
    for (const nlohmann::json& point : results["responses"]["von_mises_rms"]["keel"])
      if (point["heading_deg"] == mean["heading_deg"]) {
        EXPECT_NEAR(mean["mean_rms_pa"].get<Real>(), point["rms_pa"].get<Real>(), 1e-9 * point["rms_pa"].get<Real>());
        found = true;
      }
    EXPECT_TRUE(found);
    EXPECT_GT(mean["mean_rms_pa"].get<Real>(), 0);
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "von_mises_polar.png"));
  // The page has the dry and wet frequencies and the mode pictures.
  const std::string page = read_file(dir / "out" / "index.html");
  EXPECT_NE(page.find("dry and wet natural frequencies"), std::string::npos);
  EXPECT_NE(page.find("structure/mode7.png"), std::string::npos);
}

TEST(StructureStudy, DecksInOtherUnitsOrNotCoveringTheHullAreRefused) {
  test::TempDir dir;
  test::BeamDeck d = barge_beam();
  auto refused = [&](const std::string& name, const std::string& study, std::initializer_list<std::string> parts) {
    SCOPED_TRACE(name);
    test::write_text(dir / (name + ".toml"), study);
    test::expect_input_error([&] { run_study(load_study(dir / (name + ".toml")), {dir / name, {}}); }, parts);
    EXPECT_FALSE(std::filesystem::exists(dir / name));
  };
  // In millimetres: 1000 times the hull.
  test::BeamDeck mm = d;
  mm.length *= 1000, mm.x0 *= 1000, mm.z *= 1000, mm.width *= 1000, mm.height *= 1000, mm.density *= 1e-9;
  test::write_beam_deck(dir / "barge.inp", mm);
  refused("millimetres", barge_study(), {"barge.inp", "spans 2e+04 m", "metres"});
  // Densities in tonnes per cubic metre: a thousandth of the mass.
  test::BeamDeck tonnes = d;
  tonnes.density *= 1e-3;
  test::write_beam_deck(dir / "barge.inp", tonnes);
  refused("tonnes", barge_study(), {"barge.inp", "mass is 41", "[vessel.mass]", "kg"});
  // A model that does not reach the panels: the beam on the deck, 3 m above the keel.
  test::BeamDeck high = d;
  high.z = 2.0;
  test::write_beam_deck(dir / "barge.inp", high);
  refused("far", barge_study("mapping_distance = 1.5\n"), {"farther than 1.5 m", "does not cover"});
  // A stress point far from the model.
  test::write_beam_deck(dir / "barge.inp", d);
  refused("stress", barge_study("", "[[responses.stresses]]\nname = \"mast\"\nposition = [0.0, 0.0, 8.0]\n"), {"'mast'", "nearest node"});
  // A damping ratio per mode needs one for each.
  refused("ratios", barge_study("damping_ratios = [0.01]\n"), {"damping_ratios", "one ratio per distortion mode (2), found 1"});
  // A cut that misses the model.
  refused("cut", barge_study("", "[[responses.cuts]]\nname = \"beyond\"\npoint = [15.0, 0.0, 0.0]\nnormal = [1.0, 0.0, 0.0]\n"),
          {"'beyond'", "crosses none"});
  // Keys that need the structure, and two sources of modes.
  const std::string no_structure = barge_study();
  std::string without = no_structure;
  without.erase(without.find("[structure]"), std::string("[structure]\ndeck = \"barge.inp\"\nmodes = 2\n").size());
  refused("position", without, {"'keel'", "position", "[structure]"});
  refused("both", barge_study("", "") + "[modes]\nshapes = \"barge.inp\"\n", {"[modes]"});
}

TEST(StructureStudy, TheShippedHydroelasticStudyRunsOnACoarserMesh) {
  // studies/swath_b_hydroelastic.toml with its frame, coarsened (400 panels, 4 modes, 5 frequencies,
  // two headings, at rest) so that it runs here: every part of it reaches the report.
  const std::string studies = std::string(SEALOAD_TEST_SOURCE) + "/../studies/";
  test::TempDir dir;
  std::string study = read_file(studies + "swath_b_hydroelastic.toml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = study.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    study.replace(at, from.size(), to);
  };
  replace("panels = 1600", "panels = 400");
  replace("modes = 10", "modes = 4");
  replace("omega_range = [0.2, 1.6, 29]", "omega_range = [0.4, 1.2, 5]");
  replace("headings_deg = [0, 15, 30, 45, 60, 75, 90, 105, 120, 135, 150, 165, 180]", "headings_deg = [90, 180]");
  replace("knots = [0.0, 11.6]", "knots = [0.0]");
  test::write_text(dir / "swath_b_hydroelastic.toml", study);
  std::filesystem::copy_file(studies + "swath_b_structure.inp", dir / "swath_b_structure.inp");
  run_study(load_study(dir / "swath_b_hydroelastic.toml"), {dir / "out", {}});
  const nlohmann::json results = nlohmann::json::parse(read_file(dir / "out" / "summary.json"))["results"];
  EXPECT_EQ(results["structure"]["dry_modes"].size(), 4u);
  EXPECT_NEAR(results["structure"]["structural_mass_kg"].get<Real>() / results["structure"]["vessel_mass_kg"].get<Real>(), 1.0, 1e-4);
  EXPECT_EQ(results["responses"]["generalized_modes"].size(), 4u);
  EXPECT_EQ(results["responses"]["stress_points"].size(), 12u);
  EXPECT_FALSE(results["responses"]["von_mises_spatial_mean"].empty());
  for (const char* file : {"von_mises_polar.png", "structure/mode7.png", "raos/centreplane_Mx.csv", "raos/mode7.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  EXPECT_NE(read_file(dir / "out" / "index.html").find("Keane, Price, Temarel, Wu &amp; Wu"), std::string::npos);
}
