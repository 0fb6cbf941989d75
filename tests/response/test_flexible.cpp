// Generalised modes: a free-free uniform barge with its two-node bending mode (the analytic
// free-free beam shape): Newman's generalised restoring against rho g B Int w^2 dx and the
// orthogonality to heave and pitch; a stiff mode leaves the rigid motions as without it; the wet
// resonance where the structural and hydrodynamic coefficients put it, the same from the source
// and the potential formulations; and a breathing sphere's
// added mass, restoring and wet natural frequency against the image solution.
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/bem/solver.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/flexible.hpp"
#include "seaload/response/motions.hpp"
#include "seaload/response/sectional_loads.hpp"

using namespace seaload;

namespace {

const Real L = 20, B = 2, T = 1;

// Free-free beam, first bending mode: beta L = 4.730041, w(s) = cosh + cos - sigma (sinh + sin) of
// beta s, s = x + L/2 from the stern; mean square 1 over the length (Blevins, Formulas for
// Natural Frequency and Mode Shape, table 8-1).
Real bending(Real x) {
  const Real bl = 4.730040745, sigma = (std::cosh(bl) - std::cos(bl)) / (std::sinh(bl) - std::sin(bl));
  const Real s = bl * (x + L / 2) / L;
  return std::cosh(s) + std::cos(s) - sigma * (std::sinh(s) + std::sin(s));
}

struct Barge {
  Mesh mesh;
  HydroDatabase db;
  ModeShapesAtPanels modes;
  MassProperties mass;
};

Barge barge(const std::vector<Real>& omega, bool with_mode, BemFormulation formulation = BemFormulation::potential) {
  BoxParameters p;
  p.length = L;
  p.beam = B;
  p.draft = T;
  MeshDensity d;
  d.panel_size = 0.5;
  Barge b;
  b.mesh = generate_box(p, d);
  BemOptions o;
  o.headings_rad = {pi, 0.75 * pi};
  o.formulation = formulation;
  o.remove_irregular_frequencies = formulation == BemFormulation::potential;  // the source formulation has no lid
  std::vector<GeneralizedMode> modes;
  if (with_mode) {
    const BemSolver probe(b.mesh, o);
    GeneralizedMode m{"bending", {}, {}};
    for (const Vec3& c : probe.panel_centroids()) m.displacement.push_back(Vec3(0, 0, bending(c.x())));
    modes.push_back(m);
    b.modes.displacement.push_back(m.displacement);
  }
  const BemSolver solver(b.mesh, o, modes);
  std::vector<FrequencyResult> results;
  for (Real w : omega) results.push_back(solver.solve(w));
  b.db = make_hydro_database(solver, o, results);
  const Hydrostatics h = compute_hydrostatics(b.mesh);
  b.mass.mass = h.water.density * h.volume;
  b.mass.centre_of_gravity = Vec3(0, 0, -0.3);
  b.mass.inertia_about_cog = inertia_from_radii_of_gyration(b.mass.mass, {0.7, 0.29 * L, 0.29 * L});
  return b;
}

MotionModel model_of(const Barge& b, Real modal_mass, Real modal_stiffness) {
  const long D = static_cast<long>(b.db.dofs.size());
  MotionModel m;
  m.mass = Eigen::MatrixXd::Zero(D, D);
  m.stiffness = Eigen::MatrixXd::Zero(D, D);
  m.mass.topLeftCorner<6, 6>() = rigid_body_mass_matrix(b.mass, b.db.rotation_center);
  m.stiffness.topLeftCorner<6, 6>() = panel_restoring_matrix(b.db, b.mass).topLeftCorner<6, 6>();
  if (D > 6) {
    m.stiffness += generalized_restoring(b.db.panels, b.modes, b.db.rotation_center, b.db.water.density, b.db.water.gravity);
    m.mass(6, 6) = modal_mass;
    m.stiffness(6, 6) += modal_stiffness;
  }
  return m;
}

}  // namespace

TEST(FlexibleModes, NewmansRestoringOfTheBargesBendingMode) {
  const Barge b = barge({1.0}, true);
  const Eigen::MatrixXd c = generalized_restoring(b.db.panels, b.modes, b.db.rotation_center, b.db.water.density, b.db.water.gravity);
  const Real rg = b.db.water.density * b.db.water.gravity;
  // Vertical displacement on the bottom only (the walls' normals are horizontal): rho g B Int w^2 = rho g B L.
  EXPECT_NEAR(c(6, 6) / (rg * B * L), 1.0, 0.005);
  // The symmetric bending mode does not couple with heave or pitch hydrostatically (Int w = Int x w = 0).
  for (int k : {2, 4}) {
    EXPECT_LT(std::abs(c(6, k)), 2e-3 * c(6, 6) * (k == 4 ? L : 1)) << k;
    EXPECT_LT(std::abs(c(k, 6)), 2e-3 * c(6, 6) * (k == 4 ? L : 1)) << k;
  }
  EXPECT_EQ((c.topLeftCorner<6, 6>().norm()), 0);
}

TEST(FlexibleModes, AStiffModeLeavesTheRigidMotionsAndAFlexibleOneResonatesWet) {
  const std::vector<Real> omega = {1.6, 1.8, 2.0, 2.2, 2.4};
  const Barge rigid = barge(omega, false), flexible = barge(omega, true);
  const Real modal_mass = flexible.mass.mass;  // uniform beam, mean-square-1 mode: a = M
  // Nearly rigid: the modal amplitude vanishes and the rigid motions are those without the mode.
  const MotionRaos r0 = solve_motions(rigid.db, model_of(rigid, 0, 0));
  const MotionRaos r1 = solve_motions(flexible.db, model_of(flexible, modal_mass, 1e6 * modal_mass));
  for (size_t f = 0; f < omega.size(); ++f) {
    EXPECT_LT((r1.motion[f].leftCols(6) - r0.motion[f]).norm(), 1e-4 * r0.motion[f].norm()) << f;
    EXPECT_LT(r1.motion[f].col(6).norm(), 1e-4 * r0.motion[f].col(2).norm());
  }
  // A flexible mode tuned wet to 2 rad/s: omega^2 (a + A77) = c + C77 there, and the modal
  // response lags its exciting force by 90 degrees (the mode barely couples with the rigid ones).
  const MotionModel probe = model_of(flexible, modal_mass, 0);
  const Real a77 = flexible.db.added_mass[2](6, 6), c77 = probe.stiffness(6, 6), w = 2.0;
  const MotionModel tuned = model_of(flexible, modal_mass, w * w * (modal_mass + a77) - c77);
  EXPECT_NEAR(natural_frequency(flexible.db, tuned, 6), w, 1e-6);
  const MotionRaos r = solve_motions(flexible.db, tuned);
  const Complex lag = r.motion[2](0, 6) / flexible.db.excitation(2)(0, 6);
  EXPECT_NEAR(std::arg(lag), -pi / 2, 0.05);
  EXPECT_GT(std::abs(r.motion[2](0, 6)), std::abs(r.motion[0](0, 6)));
  EXPECT_GT(std::abs(r.motion[2](0, 6)), std::abs(r.motion[4](0, 6)));
}

TEST(FlexibleModes, TheBargesWetNaturalFrequencyAgreesAcrossFormulations) {
  // The bending mode's generalised added mass and wet natural frequency from two independent
  // discretisations of its radiation problem: Green's identity for the potential (with the lid)
  // and a source distribution (no lid; the section's first irregular frequency, K ~ 1.7 m^-1, is
  // far above these omega^2/g ~ 0.4).
  const std::vector<Real> omega = {1.6, 1.8, 2.0, 2.2, 2.4};
  const Barge potential = barge(omega, true), source = barge(omega, true, BemFormulation::source);
  const Real modal_mass = potential.mass.mass;
  const MotionModel probe = model_of(potential, modal_mass, 0);
  const Real w = 2.0, c = w * w * (modal_mass + potential.db.added_mass[2](6, 6)) - probe.stiffness(6, 6);
  // At the wet frequency the two added masses differ by 0.7 % (0.5 % at half the panel size); the
  // damping converges more slowly (B77 at 2.4 rad/s: 12 % apart at 0.5 m panels, 5 % at 0.25 m,
  // from either side), and does not enter the undamped natural frequency.
  EXPECT_NEAR(source.db.added_mass[2](6, 6) / potential.db.added_mass[2](6, 6), 1.0, 0.01);
  EXPECT_NEAR(natural_frequency(source.db, model_of(source, modal_mass, c), 6) / natural_frequency(potential.db, model_of(potential, modal_mass, c), 6),
              1.0, 0.005);
}

TEST(FlexibleModes, BreathingSphereMatchesTheImageSolution) {
  // An independent, analytic check of a generalised mode's added mass, restoring and wet natural
  // frequency: a sphere of radius a at depth d pulsating radially, u = (x - c) / a (divergence 3 / a).
  // In unbounded fluid phi = -a^2 U / r and the generalised added mass is -rho Int phi dS =
  // 4 pi rho a^3 (three displaced masses). The free surface adds the image source, -+ a^2 U / r' (a
  // sink above for omega -> infinity, phi = 0 on z = 0; a source for omega -> 0, dphi/dz = 0), whose
  // mean over the sphere is its value at the centre (it is harmonic inside): A = 4 pi rho a^3
  // (1 -+ a / 2d), the next terms O((a/d)^4). Newman's restoring of the mode is
  // -rho g Int (n_z + 3 z / a) dS = 12 pi rho g a d. The panels enclose a slightly smaller sphere:
  // a is the radius of the polyhedron's volume (the flux of u through it is then 4 pi a^2 exactly):
  // the solve is on the polyhedron itself (BemOptions::mean_surface off).
  // Measured at 1200 panels: A(inf) +0.06 %, A(0) +0.05 %, the wet frequency +0.04 %.
  const Real d = 5;
  SphereParameters p;
  p.centre_z = -d;
  MeshDensity density;
  density.target_panels = 1200;
  const Mesh sphere = generate_sphere(p, density);
  const Real a = std::cbrt(3 * compute_hydrostatics(sphere).volume / (4 * pi));
  BemOptions o;
  o.headings_rad = {pi};
  o.reference_point = Vec3(0, 0, -d);
  o.mean_surface = false;
  const BemSolver probe(sphere, o);
  GeneralizedMode breathing{"breathing", {}, {}};
  ModeShapesAtPanels shapes;
  for (const Vec3& c : probe.panel_centroids()) breathing.displacement.push_back((c - o.reference_point) / a);
  shapes.displacement.push_back(breathing.displacement);
  shapes.divergence.push_back(std::vector<Real>(breathing.displacement.size(), 3 / a));
  const BemSolver solver(sphere, o, {breathing});
  const Real rho = o.water.density, unbounded = 4 * pi * rho * a * a * a;
  EXPECT_NEAR(solver.infinite_frequency_added_mass()(6, 6) / (unbounded * (1 - a / (2 * d))), 1.0, 0.002);
  EXPECT_NEAR(solver.zero_frequency_added_mass()(6, 6) / (unbounded * (1 + a / (2 * d))), 1.0, 0.002);
  // Wet natural frequency near 10 rad/s (K d = 51: the free surface acts as phi = 0).
  const std::vector<Real> omega{8, 9, 10, 11, 12};
  std::vector<FrequencyResult> results;
  for (Real w : omega) results.push_back(solver.solve(w));
  const HydroDatabase db = make_hydro_database(solver, o, results);
  const Eigen::MatrixXd c = generalized_restoring(db.panels, shapes, db.rotation_center, rho, db.water.gravity);
  const Real c77 = 12 * pi * rho * db.water.gravity * a * d;
  EXPECT_NEAR(c(6, 6) / c77, 1.0, 1e-6);  // exact on the polyhedron: u . n and the integrand are linear over each flat panel
  const Real modal_mass = unbounded, modal_stiffness = 40 * unbounded;  // wet ~9.9 rad/s
  MotionModel model;
  model.mass = Eigen::MatrixXd::Identity(7, 7) * modal_mass;
  model.stiffness = Eigen::MatrixXd::Zero(7, 7);
  model.stiffness(6, 6) = modal_stiffness + c(6, 6);
  const Real expected = std::sqrt((modal_stiffness + c77) / (modal_mass + unbounded * (1 - a / (2 * d))));
  EXPECT_NEAR(natural_frequency(db, model, 6) / expected, 1.0, 0.002);
}
