// CalculiX's modes on the wetted panels: ccx's rigid-body modes, mapped, are rigid motions whose
// hydrodynamic rows are the same combinations of the rigid-body rows; and a free-free barge as a
// ccx beam has the wet two-node frequency of the analytic beam mode (tests/response/test_flexible).
#include <gtest/gtest.h>

#include <cmath>

#include "beam_decks.hpp"
#include "seaload/bem/solver.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/flexible.hpp"
#include "seaload/response/motions.hpp"
#include "seaload/response/sectional_loads.hpp"
#include "seaload/structure/calculix.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

const Real L = 20, B = 2, T = 1, rho = 1025;

Mesh barge_mesh() {
  BoxParameters p;
  p.length = L;
  p.beam = B;
  p.draft = T;
  MeshDensity d;
  d.panel_size = 0.5;
  return generate_box(p, d);
}

// The barge as a uniform beam on its centreline at half draft, carrying the displaced mass
// rho L B T; a 1 m x 0.5 m section whose modulus puts the dry two-node mode near 3 rad/s.
test::BeamDeck barge_beam() {
  test::BeamDeck d;
  d.length = L, d.x0 = -L / 2, d.z = -T / 2, d.elements = 20;
  d.width = 1.0, d.height = 0.5;
  d.density = rho * L * B * T / (L * d.area());
  d.youngs_modulus = 5.66e8;
  return d;
}

// The rigid motion (translation at r, rotation) that best fits displacements u at points x.
Vec6 rigid_fit(const std::vector<Vec3>& x, const std::vector<Vec3>& u, const Vec3& r, Real* residual) {
  Eigen::MatrixXd a(3 * x.size(), 6);
  Eigen::VectorXd b(3 * x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const Vec3 d = x[i] - r;
    Mat3 cross;
    cross << 0, d.z(), -d.y(), -d.z(), 0, d.x(), d.y(), -d.x(), 0;  // theta x d = cross * theta
    a.block(3 * static_cast<long>(i), 0, 3, 3) = Mat3::Identity();
    a.block(3 * static_cast<long>(i), 3, 3, 3) = cross;
    b.segment<3>(3 * static_cast<long>(i)) = u[i];
  }
  const Vec6 fit = a.colPivHouseholderQr().solve(b);
  *residual = (a * fit - b).norm() / b.norm();
  return fit;
}

}  // namespace

TEST(Hydroelastic, RigidBodyModesOfCcxReproduceTheRigidRows) {
  test::TempDir dir;
  test::write_beam_deck(dir / "barge.inp", barge_beam());
  ModeRequest request;
  request.distortion_modes = 1;
  const DryModes s = run_calculix_modes(dir / "barge.inp", request, dir / "run");
  const Mesh mesh = barge_mesh();
  BemOptions o;
  o.headings_rad = {pi, 0.75 * pi};
  const BemSolver probe(mesh, o);
  std::vector<GeneralizedMode> modes;
  std::vector<Vec6> rigid;
  for (size_t m = 0; m < 6; ++m) {
    ASSERT_TRUE(s.modes[m].rigid);
    // As a field (the study's way): the solver takes it at its centroids, and its variation over
    // each panel for the Froude-Krylov force.
    GeneralizedMode g{"rigid" + std::to_string(m + 1), {}, {}, [&s, m](const std::vector<Vec3>& p) { return mode_displacement_at(s, m, p, 2.0); }};
    Real residual = 0;
    rigid.push_back(rigid_fit(probe.panel_centroids(), g.field(probe.panel_centroids()), o.reference_point, &residual));
    // A rigid motion on every panel, to the half unit of the sixth digit ccx prints (5e-6).
    EXPECT_LT(residual, 5e-6) << m;
    modes.push_back(std::move(g));
  }
  const BemSolver solver(mesh, o, modes);
  const FrequencyResult r = solver.solve(1.2);
  for (size_t m = 0; m < 6; ++m) {
    const long k = 6 + static_cast<long>(m);
    const Eigen::VectorXd c = rigid[m];
    // Rows and columns of the generalised mode = the same combination of the rigid ones.
    const Eigen::VectorXd a_row = r.added_mass.row(k).head(6), b_row = r.radiation_damping.row(k).head(6);
    const Eigen::VectorXd a_expected = c.transpose() * r.added_mass.topLeftCorner(6, 6), b_expected = c.transpose() * r.radiation_damping.topLeftCorner(6, 6);
    const Real scale = (r.added_mass.topLeftCorner(6, 6) * c).norm(), damping_scale = (r.radiation_damping.topLeftCorner(6, 6) * c).norm();
    EXPECT_LT((a_row - a_expected).norm(), 1e-6 * scale) << m;
    EXPECT_LT((b_row - b_expected).norm(), 1e-6 * damping_scale) << m;
    // The exciting forces likewise: diffraction, and Froude-Krylov with the rotations' moment arms
    // over each panel, as the field's gradient gives them (with one displacement per panel the two
    // part at O(h^2): 2e-4 of the force here).
    for (size_t h = 0; h < 2; ++h) {
      const Eigen::VectorXcd x = r.diffraction[h].head(6), fk = r.froude_krylov[h].head(6);
      EXPECT_LT(std::abs(r.diffraction[h](k) - (x.transpose() * c.cast<Complex>())(0)), 1e-6 * x.norm() * c.norm()) << m << " heading " << h;
      EXPECT_LT(std::abs(r.froude_krylov[h](k) - (fk.transpose() * c.cast<Complex>())(0)), 1e-6 * fk.norm() * c.norm()) << m << " heading " << h;
    }
  }
}

TEST(Hydroelastic, BargesWetTwoNodeFrequencyFromACcxBeam) {
  // ccx's two-node mode (mass-normalised: a = 1, c = omega_dry^2), mapped rigidly with the sections,
  // against the analytic free-free beam shape of the same E I and m (mean square 1: a = M,
  // c = omega_EB^2 M), both wet with their own added mass and Newman's restoring.
  test::TempDir dir;
  const test::BeamDeck d = barge_beam();
  test::write_beam_deck(dir / "barge.inp", d);
  ModeRequest request;
  request.distortion_modes = 3;
  const DryModes s = run_calculix_modes(dir / "barge.inp", request, dir / "run");
  size_t two_node = 0;
  for (size_t m = 6; m < s.modes.size() && !two_node; ++m) {
    Real uy = 0, uz = 0;
    for (const Vec3& u : s.modes[m].translation) uy = std::max(uy, std::abs(u.y())), uz = std::max(uz, std::abs(u.z()));
    if (uz > 10 * uy) two_node = m;
  }
  ASSERT_GT(two_node, 0u);
  const Real M = rho * L * B * T, bl = 4.730040745, sigma = (std::cosh(bl) - std::cos(bl)) / (std::sinh(bl) - std::sin(bl));
  const Real omega_eb = bl * bl * std::sqrt(d.youngs_modulus * d.second_moment_z() / (d.mass_per_length() * std::pow(L, 4)));
  const Real omega_dry = s.modes[two_node].natural_frequency;
  std::printf("barge beam two-node mode dry: ccx %.4f rad/s, Euler-Bernoulli %.4f\n", omega_dry, omega_eb);

  const Mesh mesh = barge_mesh();
  BemOptions o;
  o.headings_rad = {pi};
  const BemSolver probe(mesh, o);
  GeneralizedMode mapped{"ccx", {}, mode_displacement_at(s, two_node, probe.panel_centroids(), 2.0)};
  GeneralizedMode analytic{"beam", {}, {}};
  for (const Vec3& c : probe.panel_centroids()) {
    const Real x = bl * (c.x() + L / 2) / L;
    analytic.displacement.push_back(Vec3(0, 0, std::cosh(x) + std::cos(x) - sigma * (std::sinh(x) + std::sin(x))));
  }
  MassProperties mass;
  mass.mass = M;
  mass.centre_of_gravity = Vec3(0, 0, -T / 2);
  mass.inertia_about_cog = inertia_from_radii_of_gyration(M, {0.7, 0.29 * L, 0.29 * L});
  const std::vector<Real> omega = {2.0, 2.4, 2.8, 3.2, 3.6};
  auto wet_frequency = [&](const GeneralizedMode& mode, Real modal_mass, Real modal_stiffness) {
    const BemSolver solver(mesh, o, {mode});
    std::vector<FrequencyResult> results;
    for (Real w : omega) results.push_back(solver.solve(w));
    const HydroDatabase db = make_hydro_database(solver, o, results);
    MotionModel m;
    m.mass = Eigen::MatrixXd::Zero(7, 7);
    m.mass.topLeftCorner<6, 6>() = rigid_body_mass_matrix(mass, db.rotation_center);
    m.mass(6, 6) = modal_mass;
    ModeShapesAtPanels shapes;
    shapes.displacement.push_back(mode.displacement);
    m.stiffness = generalized_restoring(db.panels, shapes, db.rotation_center, rho, db.water.gravity);
    m.stiffness.topLeftCorner<6, 6>() = panel_restoring_matrix(db, mass).topLeftCorner<6, 6>();
    m.stiffness(6, 6) += modal_stiffness;
    return natural_frequency(db, m, 6);
  };
  const Real wet_ccx = wet_frequency(mapped, 1.0, omega_dry * omega_dry), wet_eb = wet_frequency(analytic, M, omega_eb * omega_eb * M);
  std::printf("barge two-node mode wet: ccx beam %.4f rad/s, analytic beam %.4f (%+.2f %%; dry %+.2f %%)\n", wet_ccx, wet_eb, 100 * (wet_ccx / wet_eb - 1),
              100 * (omega_dry / omega_eb - 1));
  EXPECT_GT(wet_ccx, omega.front());
  EXPECT_LT(wet_ccx, omega.back());
  EXPECT_NEAR(wet_ccx / wet_eb, 1.0, 0.01);
}
