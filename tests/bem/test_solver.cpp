// The panel solver's symmetry sub-problems, irregular-frequency lid, frequency limits, far-field
// energy check and generalised modes.
#include <gtest/gtest.h>

#include "mesh_fixtures.hpp"
#include "wave_solutions.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <sstream>

#include "seaload/bem/solver.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/operations.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

Mesh hemisphere(int panels) {
  MeshDensity d;
  d.target_panels = panels;
  return generate_sphere({}, d);
}

const Real hemisphere_scale = default_water_density * 2 * pi / 3;  // rho 2/3 pi a^3, a = 1

Real largest(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST(BemSymmetry, SubProblemsReproduceTheFullMeshSolve) {
  // A hemisphere is symmetric about x = 0 and y = 0: four sub-problems of a quarter of the size.
  // Headings off the axes make every sub-problem carry part of the diffraction problem.
  const Mesh full = hemisphere(400);
  BemOptions o;
  o.headings_rad = {0.0, 0.7, 2.0};
  o.use_symmetry = false;
  const FrequencyResult a = BemSolver(full, o).solve(2.5);
  o.use_symmetry = true;
  const BemSolver detected(full, o);
  EXPECT_EQ(detected.symmetry_subproblems(), 4);
  const FrequencyResult b = detected.solve(2.5);
  // The same from a half mesh stored with its GDF-style flag.
  const BemSolver half(keep_symmetric_part(full, {false, true}), o);
  EXPECT_EQ(half.symmetry_subproblems(), 2);
  const FrequencyResult c = half.solve(2.5);
  for (const FrequencyResult* r : {&b, &c}) {
    EXPECT_LT(largest(r->added_mass - a.added_mass), 1e-8 * largest(a.added_mass));
    EXPECT_LT(largest(r->radiation_damping - a.radiation_damping), 1e-8 * largest(a.radiation_damping));
    for (size_t h = 0; h < o.headings_rad.size(); ++h) {
      const Real scale = a.excitation[h].cwiseAbs().maxCoeff();
      EXPECT_LT((r->excitation[h] - a.excitation[h]).cwiseAbs().maxCoeff(), 1e-8 * scale) << h;
      EXPECT_LT((r->diffraction[h] - a.diffraction[h]).cwiseAbs().maxCoeff(), 1e-8 * scale) << h;
    }
  }
}

namespace {

// Largest second difference of the heave damping over an evenly spaced K grid, relative to the
// largest value, and the K where it occurs.
struct Roughness {
  Real value = 0, where = 0;
};
Roughness heave_damping_roughness(const BemSolver& solver, const std::vector<Real>& K) {
  std::vector<Real> b;
  for (Real k : K) b.push_back(solver.solve(std::sqrt(k * default_gravity)).radiation_damping(2, 2));
  Roughness r;
  Real top = 0;
  for (Real v : b) top = std::max(top, std::abs(v));
  for (size_t i = 1; i + 1 < b.size(); ++i) {
    const Real d = std::abs(b[i + 1] - 2 * b[i] + b[i - 1]) / top;
    if (d > r.value) r = {d, K[i]};
  }
  return r;
}

}  // namespace

TEST(BemLid, RemovesTheIrregularFrequencyOfATruncatedCylinder) {
  // Radius 1 m, draft 1 m: the first irregular frequency is where the interior Dirichlet problem
  // J0(j01 r) sinh(j01 (z + T)) meets the free-surface condition, K = j01 coth(j01 T) = 2.445 m^-1.
  CylinderParameters p;
  MeshDensity d;
  d.target_panels = 600;
  const Mesh m = generate_cylinder(p, d);
  std::vector<Real> K;
  for (Real k = 2.30; k < 2.605; k += 0.02) K.push_back(k);
  BemOptions o;
  o.remove_irregular_frequencies = false;
  const Roughness without = heave_damping_roughness(BemSolver(m, o), K);
  o.remove_irregular_frequencies = true;
  const BemSolver with_lid(m, o);
  EXPECT_GT(with_lid.lid_panel_count(), 0);
  const Roughness with = heave_damping_roughness(with_lid, K);
  RecordProperty("roughness_without_lid", std::to_string(without.value));
  RecordProperty("roughness_with_lid", std::to_string(with.value));
  // Without the lid B33 jumps (even negative) near K = 2.44; with it the curve is smooth there.
  EXPECT_GT(without.value, 0.5);
  EXPECT_NEAR(without.where, 2.445, 0.05);
  EXPECT_LT(with.value, 0.01);
}

TEST(BemLid, SourceFormulationRefusesTheLid) {
  BemOptions o;
  o.formulation = BemFormulation::source;
  EXPECT_THROW(BemSolver(hemisphere(100), o), InputError);
  o.remove_irregular_frequencies = false;
  EXPECT_NO_THROW(BemSolver(hemisphere(100), o));
}

TEST(BemLimits, HemisphereAddedMassAtZeroAndInfiniteFrequency) {
  // omega -> 0: rigid free surface, the hemisphere and its image a sphere: surge 0.5 (a sphere's
  // added mass, half of it per half), heave 0.8310 (Hulme 1982, ka = 0).
  // omega -> inf: phi = 0 on the free surface: heave 0.5 (the sphere again), surge 0.2732 (Hulme).
  const BemSolver solver(hemisphere(1600), BemOptions{});
  const Eigen::MatrixXd a0 = solver.zero_frequency_added_mass() / hemisphere_scale;
  const Eigen::MatrixXd ainf = solver.infinite_frequency_added_mass() / hemisphere_scale;
  EXPECT_NEAR(a0(0, 0) / 0.5, 1.0, 0.01);
  EXPECT_NEAR(a0(2, 2) / 0.8310, 1.0, 0.01);
  EXPECT_NEAR(ainf(2, 2) / 0.5, 1.0, 0.01);
  EXPECT_NEAR(ainf(0, 0) / 0.2732, 1.0, 0.01);
}

TEST(BemEnergy, FarFieldDampingEqualsPressureDamping) {
  // The power radiated to infinity (Kochin functions) equals the work of the damping force. Pitch
  // about a point below the centre: about the centre a sphere radiates nothing (both are noise,
  // 1e-7 of the surge damping).
  BemOptions o;
  o.reference_point = Vec3(0, 0, -0.5);
  const BemSolver solver(hemisphere(800), o);
  for (Real ka : {0.1, 0.4, 1.0, 2.0}) {
    const FrequencyResult r = solver.solve(std::sqrt(ka * default_gravity));
    const Eigen::MatrixXd far = solver.far_field_damping(r);
    for (int k : {0, 1, 2, 4}) EXPECT_NEAR(far(k, k) / r.radiation_damping(k, k), 1.0, 0.01) << "ka " << ka << " dof " << k;
    EXPECT_NEAR(far(0, 4), r.radiation_damping(0, 4), 0.01 * std::abs(r.radiation_damping(0, 0))) << "ka " << ka;
  }
}

TEST(BemModes, GeneralisedModesGivenAsRigidMotionsReproduceTheRigidModes) {
  // A displacement field equal to heave (0, 0, 1) and one equal to a pitch rotation about the
  // reference point, theta e_y x (x - r), must give the heave and pitch rows and columns.
  const Mesh m = keep_symmetric_part(hemisphere(400), {false, true});
  BemOptions o;
  o.headings_rad = {0.3};
  o.reference_point = Vec3(0.2, 0, -0.1);
  const BemSolver rigid(m, o);
  std::vector<GeneralizedMode> modes(2);
  modes[0].name = "heave_copy";
  modes[1].name = "pitch_copy";
  for (const Vec3& c : rigid.panel_centroids()) {
    modes[0].displacement.push_back(Vec3(0, 0, 1));
    modes[1].displacement.push_back(Vec3(0, 1, 0).cross(c - o.reference_point));
  }
  const BemSolver flexible(m, o, modes);
  ASSERT_EQ(flexible.dof_names().size(), 8u);
  EXPECT_EQ(flexible.dof_names()[7], "pitch_copy");
  const FrequencyResult r = flexible.solve(2.0);
  const Real amax = largest(r.added_mass), bmax = largest(r.radiation_damping);
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(r.added_mass(k, 6), r.added_mass(k, 2), 1e-9 * amax) << k;
    EXPECT_NEAR(r.added_mass(7, k), r.added_mass(4, k), 1e-9 * amax) << k;
    EXPECT_NEAR(r.radiation_damping(6, k), r.radiation_damping(2, k), 1e-9 * bmax) << k;
  }
  EXPECT_LT(std::abs(r.diffraction[0][7] - r.diffraction[0][4]), 1e-9 * std::abs(r.diffraction[0][4]));
  EXPECT_LT(std::abs(r.froude_krylov[0][6] - r.froude_krylov[0][2]), 1e-9 * std::abs(r.froude_krylov[0][2]));
  // The rigid pitch's Froude-Krylov moment integrates its moment arm over each panel; a generalised
  // mode is known at the centroids only, so the two differ by the one-point rule's error there.
  EXPECT_LT(std::abs(r.froude_krylov[0][7] - r.froude_krylov[0][4]), 0.01 * std::abs(r.froude_krylov[0][4]));
  // A displacement list of the wrong length is refused.
  modes[1].displacement.pop_back();
  EXPECT_THROW(BemSolver(m, o, modes), InputError);
}

TEST(BemMemory, AnEstimateAboveTheLimitIsAClearError) {
  BemOptions o;
  o.max_memory_bytes = 1e5;
  try {
    BemSolver(hemisphere(400), o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--max-memory"), std::string::npos) << e.what();
  }
}

TEST(BemModes, ModeShapesFromACsvFileAreMatchedToThePanels) {
  // Rows in reverse panel order (the file need not follow the solver's order).
  const Mesh m = hemisphere(200);
  BemOptions o;
  o.use_symmetry = false;
  const BemSolver rigid(m, o);
  test::TempDir dir;
  std::ostringstream csv;
  csv << "# heave written as a generalised mode\nx,y,z,lift_ux,lift_uy,lift_uz\n" << std::setprecision(17);
  const auto& c = rigid.panel_centroids();
  for (size_t i = c.size(); i-- > 0;) csv << c[i].x() << "," << c[i].y() << "," << c[i].z() << ",0,0,1\n";
  test::write_text(dir / "modes.csv", csv.str());
  const std::vector<GeneralizedMode> modes = read_mode_shapes_csv(dir / "modes.csv");
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_EQ(modes[0].name, "lift");
  const FrequencyResult r = BemSolver(m, o, modes).solve(2.0);
  EXPECT_NEAR(r.added_mass(6, 6), r.added_mass(2, 2), 1e-9 * r.added_mass(2, 2));
  // Bad files name the line.
  test::write_text(dir / "bad.csv", "x,y,z,a_ux,a_uy,a_uz\n0,0,-1,0,0\n");
  try {
    read_mode_shapes_csv(dir / "bad.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2"), std::string::npos) << e.what();
  }
  // A panel without a displacement is refused.
  test::write_text(dir / "few.csv", "x,y,z,a_ux,a_uy,a_uz\n0,0,-1,0,0,1\n");
  EXPECT_THROW(BemSolver(m, o, read_mode_shapes_csv(dir / "few.csv")), InputError);
}

TEST(BemFiniteDepth, DeepWaterAtTenRadiiAndShallowWaterDiffers) {
  // At h = 10 a the hemisphere matches infinite depth (kh = 10, 20); at h = 2 a it does not, and
  // the Haskind relation still holds there (diffraction and radiation agree).
  const Mesh m = hemisphere(600);
  BemOptions deep;
  deep.headings_rad = {0.0};
  BemOptions ten = deep, two = deep;
  ten.water.depth = 10.0;
  two.water.depth = 2.0;
  const BemSolver a(m, deep), b(m, ten), c(m, two);
  for (Real ka : {1.0, 2.0}) {
    const Real w = std::sqrt(ka * default_gravity);
    const FrequencyResult r = a.solve(w), s = b.solve(w);
    for (int k : {0, 2}) {
      EXPECT_NEAR(s.added_mass(k, k) / r.added_mass(k, k), 1.0, 0.005) << ka << " " << k;
      EXPECT_NEAR(s.radiation_damping(k, k) / r.radiation_damping(k, k), 1.0, 0.005) << ka << " " << k;
    }
  }
  const Real w = std::sqrt(0.3 * default_gravity);
  const FrequencyResult r = a.solve(w), s = c.solve(w);
  EXPECT_GT(std::abs(s.radiation_damping(2, 2) / r.radiation_damping(2, 2) - 1), 0.2);
  EXPECT_NEAR(std::abs(s.excitation[0][2]) / std::abs(s.haskind[0][2]), 1.0, 0.01);
  EXPECT_NEAR(std::abs(s.excitation[0][0]) / std::abs(s.haskind[0][0]), 1.0, 0.01);
  // Energy: the damping of the radiation problem equals the power the diffraction problem's
  // exciting force implies, B_jj = k0 / (8 pi rho g c_g) Int |X_j(beta)|^2 d beta (Newman 1962) with
  // the finite-depth group velocity c_g = omega / (2 k0) (1 + 2 k0 h / sinh 2 k0 h); for the
  // hemisphere X3 does not depend on beta and X1 goes as cos beta.
  const Real k0 = wavenumber(w, default_gravity, two.water.depth), kh2 = 2 * k0 * two.water.depth;
  const Real group_velocity = w / (2 * k0) * (1 + kh2 / std::sinh(kh2));
  const Real energy = k0 / (8 * pi * two.water.density * default_gravity * group_velocity);
  EXPECT_NEAR(energy * 2 * pi * std::norm(s.excitation[0][2]) / s.radiation_damping(2, 2), 1.0, 0.01);
  EXPECT_NEAR(energy * pi * std::norm(s.excitation[0][0]) / s.radiation_damping(0, 0), 1.0, 0.01);
  EXPECT_THROW(c.far_field_damping(s), InputError);
}

TEST(BemFiniteDepth, InfiniteFrequencyAddedMassWithTheSeaBedsImages) {
  // omega -> infinity in a layer: phi = 0 on the free surface, dphi/dz = 0 on the sea bed, an
  // infinite row of images. Checked against the frequency-domain finite-depth Green function at
  // high frequencies, where the free surface acts as phi = 0 on a submerged body and A(omega)
  // approaches A(inf) like 1/K: a sphere of radius 1 between a free surface and a sea bed each
  // 0.5 m away (h = 3). The Richardson extrapolation 2 A(K = 48) - A(K = 24) is within 0.03 % of
  // A(inf) in surge and heave; without the images beyond the sea bed's first it would be 1.2 and
  // 2.4 % off.
  SphereParameters p;
  p.centre_z = -1.5;
  MeshDensity d;
  d.target_panels = 800;
  const Mesh sphere = generate_sphere(p, d);
  BemOptions o;
  o.headings_rad = {0.0};
  o.water.depth = 3.0;
  o.reference_point = Vec3(0, 0, -1.5);
  const BemSolver solver(sphere, o);
  const Eigen::MatrixXd limit = solver.infinite_frequency_added_mass();
  const FrequencyResult k24 = solver.solve(std::sqrt(24.0 * default_gravity)), k48 = solver.solve(std::sqrt(48.0 * default_gravity));
  for (int k : {0, 2}) {
    const Real extrapolated = 2 * k48.added_mass(k, k) - k24.added_mass(k, k);
    EXPECT_NEAR(extrapolated / limit(k, k), 1.0, 0.002) << k;
    // ... approached like 1/K: the gap halves from K = 24 to 48.
    EXPECT_NEAR((limit(k, k) - k24.added_mass(k, k)) / (limit(k, k) - k48.added_mass(k, k)), 2.0, 0.3) << k;
  }
  // At h = 10 a the hemisphere's A(inf) is the deep-water one.
  const Mesh hemi = hemisphere(600);
  BemOptions deep;
  deep.headings_rad = {0.0};
  BemOptions ten = deep;
  ten.water.depth = 10.0;
  const Eigen::MatrixXd a = BemSolver(hemi, deep).infinite_frequency_added_mass(), b = BemSolver(hemi, ten).infinite_frequency_added_mass();
  for (int k : {0, 2}) EXPECT_NEAR(b(k, k) / a(k, k), 1.0, 0.005) << k;
  // The zero-frequency limit is not finite in a layer.
  test::expect_input_error([&] { solver.zero_frequency_added_mass(); }, {"zero-frequency", "finite depth"});
}

TEST(BemFiniteDepth, BottomMountedCylinderMatchesMcCamyFuchs) {
  // Surge exciting force on a vertical cylinder standing on the sea bed, radius R, depth h:
  // |F| / (rho g A R^2) = 4 tanh(kh) / ((kR)^2 sqrt(J1'(kR)^2 + Y1'(kR)^2)) (McCamy & Fuchs 1954;
  // values in ../shared/reference/bem/more_checks.md). The mesh is the wall alone: the sea bed
  // closes it. 1 % up to kR = 2 at this resolution (kR = 3 needs finer panels: 2.5-5 % low).
  const std::map<Real, std::vector<Real>> reference = {{1.0, {1.58381, 2.91174, 3.28175, 1.69853}},
                                                       {3.0, {4.10730, 5.70323, 4.28775, 1.76189}}};
  const Real kR[4] = {0.25, 0.5, 1.0, 2.0};
  for (const auto& [h, values] : reference) {
    const Mesh m = test::bottom_mounted_cylinder_wall(h, 900);
    BemOptions o;
    o.headings_rad = {0.0};
    o.water.depth = h;
    const BemSolver solver(m, o);
    for (int i = 0; i < 4; ++i) {
      const Real w = std::sqrt(default_gravity * kR[i] * std::tanh(kR[i] * h));
      const FrequencyResult r = solver.solve(w);
      EXPECT_NEAR(std::abs(r.excitation[0][0]) / (default_water_density * default_gravity) / values[i], 1.0, 0.01)
          << "h/R " << h << " kR " << kR[i];
    }
  }
}

TEST(BemAdjoint, FunctionalsOfAnyWavesScatteredPotentialEqualTheDirectSolve) {
  // l phi_D = psi^T dphi0/dn: the transposed solve of a functional gives its value for any
  // incident wave, here the diffraction force (area-weighted normals) and a functional of one
  // panel in three, against the direct solve of waves from off-axis directions with omega0 other
  // than the solve frequency (forward speed's waves). Each formulation, with the lid and without,
  // on the full mesh and in four symmetry sub-problems.
  const Mesh full = hemisphere(300);
  const std::vector<IncidentWave> waves = {{0.8, 0.3, 2.0}, {2.1, 2.5, -1.4}, {1.2, pi / 2, 3.1}};
  for (BemFormulation formulation : {BemFormulation::potential, BemFormulation::source})
    for (bool symmetry : {false, true}) {
      BemOptions o;
      o.formulation = formulation;
      o.remove_irregular_frequencies = formulation == BemFormulation::potential;
      o.use_symmetry = symmetry;
      const BemSolver solver(full, o);
      const long F = static_cast<long>(solver.panel_areas().size());
      Eigen::MatrixXd l(solver.dof_normals().cols() + 1, F);
      l.topRows(solver.dof_normals().cols()) =
          solver.dof_normals().transpose() * Eigen::Map<const Eigen::VectorXd>(solver.panel_areas().data(), F).asDiagonal();
      for (long i = 0; i < F; ++i) l(l.rows() - 1, i) = i % 3 == 0 ? 1.0 + 0.01 * i : 0.0;
      const Real omega = 1.7;
      const FrequencyResult r = solver.solve(omega, waves, -1, l);
      ASSERT_EQ(r.diffraction_adjoint.rows(), F);
      ASSERT_EQ(r.diffraction_adjoint.cols(), l.rows());
      const Eigen::MatrixXcd by_adjoint = r.diffraction_adjoint.transpose() * solver.incident_normal_velocity(waves);
      const Eigen::MatrixXcd direct = l.cast<Complex>() * r.diffraction_potential;
      EXPECT_LT((by_adjoint - direct).cwiseAbs().maxCoeff(), 1e-10 * direct.cwiseAbs().maxCoeff())
          << enum_name(formulation) << (symmetry ? " with symmetry" : "");
      // The first rows are the diffraction force over i omega rho.
      for (size_t h = 0; h < waves.size(); ++h)
        EXPECT_LT((Complex(0, omega * o.water.density) * by_adjoint.col(h).head(6) - r.diffraction[h]).cwiseAbs().maxCoeff(),
                  1e-10 * r.diffraction[h].cwiseAbs().maxCoeff());
    }
}

TEST(BemField, TheRadiatedWaveCarriesAwayTheDampingsEnergy) {
  // A heaving hemisphere (radius 1, deep water) radiates a ring wave whose energy flux through a
  // circle of radius R is the power the damping absorbs: pi R rho g^2 |eta|^2 / (2 omega) =
  // B33 omega^2 / 2 per unit heave, eta = (omega^2 / g) phi_3 on the free surface. At KR = 30 the
  // Hankel function's asymptotic form holds to 1e-4 and the local (evanescent) part has decayed.
  // Measured 1e-4, 9e-4 and 3.5e-3 at ka 0.5, 1 and 1.5 (the 1200 panels' discretisation).
  const Mesh mesh = hemisphere(1200);
  BemOptions o;
  o.headings_rad = {0.0};
  const BemSolver solver(mesh, o);
  for (Real ka : {0.5, 1.0, 1.5}) {
    const Real w = std::sqrt(ka * default_gravity), K = ka, R = 30 / K;
    const FrequencyResult r = solver.solve(w);
    std::vector<Vec3> points;
    for (int k = 0; k < 4; ++k) points.push_back(Vec3(R * std::cos(0.4 * k), R * std::sin(0.4 * k), 0.0));
    const Eigen::MatrixXcd phi = solver.field_potential(w, points, r.radiation_potential.col(2), solver.dof_normals().col(2).cast<Complex>());
    const Real expected = r.radiation_damping(2, 2) * w * w * w / (pi * R * default_water_density * default_gravity * default_gravity);
    for (int k = 0; k < 4; ++k) {
      const Real eta2 = std::norm(w * w / default_gravity * phi(k, 0));
      EXPECT_NEAR(eta2 / expected, 1.0, 0.005) << "ka " << ka << ", point " << k;
    }
  }
}

TEST(BemField, TheScatteredWaveAroundABottomMountedCylinderMatchesMcCamyFuchs) {
  // Diffraction by a vertical cylinder on the sea bed (radius a = 1, depth h = 3): the scattered
  // elevation at (r, theta) on the free surface, for the incident e^{-ikx} of unit amplitude
  // (e^{+i omega t}), eta_D = -sum eps_m (-i)^m J_m'(ka) / H_m'(ka) H_m(kr) cos(m theta) with
  // H = H^(2) = J - i Y (McCamy & Fuchs 1954). At r = 2a within 1 %, as the surge force on this
  // mesh (BottomMountedCylinderMatchesMcCamyFuchs; measured 0.5-0.9 %).
  BemOptions o;
  o.headings_rad = {0.0};
  o.water.depth = 3.0;
  const BemSolver solver(test::bottom_mounted_cylinder_wall(3.0, 900), o);
  const Real ka = 1.0, w = std::sqrt(default_gravity * ka * std::tanh(ka * 3.0));
  const FrequencyResult r = solver.solve(w);
  const IncidentWave wave{ka, 0.0, w};
  std::vector<Vec3> points;
  const std::vector<Real> theta = {0.0, pi / 2, pi, 0.75 * pi};
  for (Real t : theta) points.push_back(Vec3(2.0 * std::cos(t), 2.0 * std::sin(t), 0.0));
  const Eigen::MatrixXcd phi = solver.field_potential(w, points, r.diffraction_potential.col(0), -solver.incident_normal_velocity({wave}));
  for (size_t k = 0; k < points.size(); ++k) {
    const Complex expected = test::mccamy_fuchs_elevation(ka, 2.0 * ka, theta[k], true);
    const Complex eta = Complex(0, -w / default_gravity) * phi(static_cast<long>(k), 0);
    EXPECT_NEAR(std::abs(eta - expected), 0.0, 0.01 * std::abs(expected)) << "theta " << theta[k] << ": " << eta << " against " << expected;
  }
}

TEST(GeneralizedModes, AFieldsGradientAndDivergenceAtThePanels) {
  // Linear fields are differentiated exactly: a breathing u = (x - c) / a has G = I / a (divergence
  // 3 / a, Newman's z D term), a rigid rotation u = theta x (x - r) has G = [theta]x (divergence 0).
  const Vec3 c(0.5, -0.2, -3), theta(0.1, -0.3, 0.2);
  const std::vector<Vec3> centroids = {Vec3(1, 2, -3), Vec3(-4, 0.5, -1), Vec3(0, 0, -8)};
  const GeneralizedMode breathing{"breathing", {}, {}, [&](const std::vector<Vec3>& p) {
                                    std::vector<Vec3> u;
                                    for (const Vec3& x : p) u.push_back((x - c) / 2.0);
                                    return u;
                                  }};
  const GeneralizedMode rotation{"rotation", {}, {}, [&](const std::vector<Vec3>& p) {
                                   std::vector<Vec3> u;
                                   for (const Vec3& x : p) u.push_back(theta.cross(x - c));
                                   return u;
                                 }};
  Mat3 cross;
  cross << 0, -theta.z(), theta.y(), theta.z(), 0, -theta.x(), -theta.y(), theta.x(), 0;
  const std::vector<Mat3> gb = displacement_gradient_at_panels(breathing, centroids), gr = displacement_gradient_at_panels(rotation, centroids);
  ASSERT_EQ(gb.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_LT((gb[i] - Mat3::Identity() / 2.0).norm(), 1e-8);
    EXPECT_NEAR(gb[i].trace(), 1.5, 1e-8);
    EXPECT_LT((gr[i] - cross).norm(), 1e-8);
  }
  EXPECT_TRUE(displacement_gradient_at_panels(GeneralizedMode{"given", {}, {Vec3::Zero()}}, centroids).empty());
}
