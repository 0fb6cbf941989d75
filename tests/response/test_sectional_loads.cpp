// Sectional loads: the two sides of a cut carry equal and opposite loads (the parts add up to the
// equations of motion), the panel restoring equals the hydrostatics module's, the still-water
// loads of a box match beam statics, and the twin-hull split loads behave as head and beam seas
// should.
#include <gtest/gtest.h>

#include "bem/surface_gradient.hpp"
#include "response/cases.hpp"
#include "response/response_fixtures.hpp"

#include <algorithm>
#include <cmath>

#include "seaload/bem/solver.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/forward_speed.hpp"
#include "seaload/response/sectional_loads.hpp"
#include "seaload/response/viscous.hpp"

using namespace seaload;
using test::rigid;
using test::solve_database;

namespace {

// Point masses on a grid over the box, total rho V, CoG at (0, 0, zg); each with a little inertia.
std::vector<MassItem> box_masses(const BoxParameters& p, Real total, Real zg) {
  std::vector<MassItem> items;
  const int nx = 6, ny = 2;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const Real m = total / (nx * ny);
      const Vec3 at(p.length * ((i + 0.5) / nx - 0.5), p.beam * ((j + 0.5) / ny - 0.5), zg);
      items.push_back({"m" + std::to_string(i) + std::to_string(j), m, at, inertia_from_radii_of_gyration(m, {0.1, 0.2, 0.2})});
    }
  return items;
}

Real largest(const std::vector<Eigen::MatrixXcd>& loads) {
  Real big = 0;
  for (const auto& l : loads) big = std::max(big, l.cwiseAbs().maxCoeff());
  return big;
}

}  // namespace

TEST(SectionalLoads, TheTwoSidesOfACutAreEqualAndOpposite) {
  const BoxParameters p = test::box_6x2x1();
  const Mesh box = test::box_mesh(p, 400);
  const HydroDatabase db = solve_database(box, {0.8, 1.6, 2.4}, {180, 135, 90});
  const Hydrostatics h = compute_hydrostatics(box);
  const std::vector<MassItem> items = box_masses(p, h.water.density * h.volume, -0.3);
  const MassProperties mass = combine_mass_items(items);
  const Stability s = compute_stability(h, mass);
  const MotionModel model = rigid(s.mass_matrix, s.restoring);
  const MotionRaos motions = solve_motions(db, model);
  // A transverse cut off the middle (x = 1.1, between mass items) and the centreplane, seen from both sides.
  for (const auto& [point, normal] : {std::pair{Vec3(1.1, 0, 0), Vec3(1, 0, 0)}, std::pair{Vec3(0, 0, 0), Vec3(0, 1, 0)}}) {
    const auto a = sectional_loads(db, motions, model, items, {"a", {point, normal}, {}});
    const auto b = sectional_loads(db, motions, model, items, {"b", {point, -normal}, {}});
    const Real scale = largest(a);
    ASSERT_GT(scale, 0);
    for (size_t f = 0; f < a.size(); ++f) EXPECT_LT((a[f] + b[f]).cwiseAbs().maxCoeff(), 1e-6 * scale) << "frequency " << f;
  }
  // With cross-flow drag in the equations of motion, the drag of each side's strips keeps the balance.
  MotionModel viscous = rigid(s.mass_matrix, s.restoring);
  viscous.drag = drag_strips(db.panels, {"box", {}, 1.0, 1.0}, 0.7);
  viscous.linearization.wave_amplitude = 2.0;
  const MotionRaos damped = solve_motions(db, viscous);
  for (const auto& [point, normal] : {std::pair{Vec3(1.1, 0, 0), Vec3(1, 0, 0)}, std::pair{Vec3(0, 0, 0), Vec3(0, 1, 0)}}) {
    const auto a = sectional_loads(db, damped, viscous, items, {"a", {point, normal}, {}});
    const auto b = sectional_loads(db, damped, viscous, items, {"b", {point, -normal}, {}});
    const Real scale = largest(a);
    for (size_t f = 0; f < a.size(); ++f) EXPECT_LT((a[f] + b[f]).cwiseAbs().maxCoeff(), 1e-6 * scale) << "with drag, frequency " << f;
  }
  // A cut with nothing on its far side carries no load.
  const auto none = sectional_loads(db, motions, model, items, {"beyond the bow", {Vec3(4, 0, 0), Vec3(1, 0, 0)}, {}});
  EXPECT_EQ(largest(none), 0);
}

TEST(SectionalLoads, PanelPressuresIntegrateToTheCutLoad) {
  // A load case for a structural model: the panel pressures over the part, -Int p n dA, with the
  // part's weight turned into body axes, m g (theta_2, -theta_1, 0), and its inertia give the cut's
  // load, F_cut = -omega^2 M_P xi - F_external. The pressures are panel means: for the moments the
  // first moments of the parts that vary over a panel (the incident potential's, Int phi_I (x - c)
  // dA, and the hydrostatic change's, -rho g I grad u_z) are added, as a load mapping onto a
  // structural mesh would integrate them.
  const BoxParameters p = test::box_6x2x1();
  const Mesh box = test::box_mesh(p, 400);
  const HydroDatabase db = solve_database(box, {0.8, 1.6, 2.4}, {180, 135, 90});
  const Hydrostatics hs = compute_hydrostatics(box);
  const std::vector<MassItem> items = box_masses(p, hs.water.density * hs.volume, -0.3);
  const Stability s = compute_stability(hs, combine_mass_items(items));
  const MotionModel model = rigid(s.mass_matrix, s.restoring);
  const MotionRaos motions = solve_motions(db, model);
  const Cut cut{"fore", {Vec3(1.1, 0, 0), Vec3(1, 0, 0)}, {}};
  const auto loads = sectional_loads(db, motions, model, items, cut);
  std::vector<MassItem> part_items;
  for (const MassItem& m : items)
    if (m.position.x() > 1.1) part_items.push_back(m);
  const MassProperties part = combine_mass_items(part_items);
  const Vec3 r = db.rotation_center, point = cut.plane.point;
  const Real rho = db.water.density, g = db.water.gravity;
  const Mat6 inertia = rigid_body_mass_matrix(part, r);
  const PanelPotentials& pp = db.panels;
  Real scale = 0;
  for (const auto& l : loads) scale = std::max(scale, l.cwiseAbs().maxCoeff());
  for (size_t f = 0; f < db.omega.size(); ++f)
    for (size_t h = 0; h < db.wave_direction.size(); ++h) {
      const Real w = db.omega[f];
      const Eigen::VectorXcd pressure = panel_pressures(db, motions, f, h);
      const Eigen::VectorXcd xi = motions.motion[f].row(static_cast<long>(h)).transpose();
      const Eigen::Vector3cd grad_uz(-xi[4], xi[3], 0);
      Eigen::Matrix<Complex, 6, 1> external = Eigen::Matrix<Complex, 6, 1>::Zero();
      for (size_t j = 0; j < pp.area.size(); ++j) {
        if (!(pp.centroid[j].x() > 1.1)) continue;
        const Eigen::Vector3cd n = pp.normal[j].cast<Complex>(), d = (pp.centroid[j] - r).cast<Complex>();
        const Eigen::Vector3cd first_moment = Complex(0, -w * rho) * pp.incident_moment[f].block<1, 3>(static_cast<long>(j), 3 * static_cast<long>(h)).transpose() -
                                              rho * g * (pp.second_moment[j].cast<Complex>() * grad_uz);
        external.head<3>() -= pressure[static_cast<long>(j)] * pp.area[j] * n;
        external.tail<3>() -= complex_cross(pressure[static_cast<long>(j)] * pp.area[j] * d + first_moment, n);
      }
      const Eigen::Vector3cd weight = part.mass * g * Eigen::Vector3cd(xi[4], -xi[3], 0);
      external.head<3>() += weight;
      external.tail<3>() += complex_cross((part.centre_of_gravity - r).cast<Complex>(), weight);
      Eigen::Matrix<Complex, 6, 1> load = -w * w * (inertia.cast<Complex>() * xi.head<6>()) - external;
      load.tail<3>() += complex_cross((r - point).cast<Complex>(), Eigen::Vector3cd(load.head<3>()));  // about the cut's point
      for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(std::abs(load[k] - loads[f](static_cast<long>(h), k)), 0.0, 1e-9 * scale) << "frequency " << f << ", direction " << h << ", " << k;
    }
  // Motions from the encounter-frequency grid (at rest here: the database's waves met at their own
  // frequencies) need the solver for the scattered wave, and then give the same pressures.
  BemOptions o;
  o.headings_rad = db.wave_direction;
  const BemSolver solver(box, o);
  EncounterGridOptions exact;
  exact.method = EncounterGridMethod::exact;
  const MotionRaos grid = solve_motions_at_speeds(solver, db.omega, db.wave_direction, {0.0}, model, exact).front();
  EXPECT_THROW(panel_pressures(db, grid, 1, 1), InputError);
  for (size_t f = 0; f < db.omega.size(); ++f)
    for (size_t h = 0; h < db.wave_direction.size(); ++h) {
      const Eigen::VectorXcd a = panel_pressures(db, motions, f, h), b = panel_pressures(db, grid, f, h, &solver);
      EXPECT_LT((a - b).norm(), 1e-9 * a.norm()) << f << " " << h;
    }
}

TEST(SectionalLoads, PanelDerivativeAlongXOfTheIncidentWaveOnASwath) {
  // d phi_I / dx at the panels of the SWATH-B hull (thin struts: each face's neighbours on its own
  // side) from the potential's panel values and its normal derivative, against the wave's own
  // derivative -i k cos(b) phi_I, to first order in the panel size or better.
  SwathParameters sp;
  Real previous = 1;
  for (int panels : {400, 1600}) {
    MeshDensity d;
    d.target_panels = panels;
    const Mesh swath = generate_swath(sp, d).mesh;
    BemOptions o;
    const BemSolver solver(swath, o);
    const std::vector<Vec3>& c = solver.panel_centroids();
    const std::vector<Vec3>& n = solver.panel_normals();
    const IncidentWave wave{0.15, 135 * pi / 180, std::sqrt(0.15 * default_gravity)};
    Eigen::VectorXcd phi(static_cast<long>(c.size())), dn(phi.size()), exact(phi.size());
    for (size_t i = 0; i < c.size(); ++i) {
      Real slope = 0;
      phi[static_cast<long>(i)] = incident_wave_potential(wave, c[i], default_gravity, INFINITY, &slope);
      const Eigen::Vector3cd gradient(Complex(0, -wave.wavenumber * std::cos(wave.direction_rad)), Complex(0, -wave.wavenumber * std::sin(wave.direction_rad)), slope);
      dn[static_cast<long>(i)] = n[i].cast<Complex>().dot(gradient * phi[static_cast<long>(i)]);
      exact[static_cast<long>(i)] = gradient[0] * phi[static_cast<long>(i)];
    }
    const Eigen::VectorXcd dx = bem_detail::SurfaceGradient(c, n, solver.panel_areas()).derivative(0, phi, dn);
    // The area-weighted RMS error over the hull, and the 90th percentile (the strut's elliptic
    // ends, where the normal turns within a panel or two, are the worst).
    Real squares = 0, total = 0;
    std::vector<Real> errors;
    for (long i = 0; i < dx.size(); ++i) {
      const Real e = std::abs(dx[i] - exact[i]) / exact.cwiseAbs().maxCoeff(), a = solver.panel_areas()[static_cast<size_t>(i)];
      squares += a * e * e;
      total += a;
      errors.push_back(e);
    }
    std::sort(errors.begin(), errors.end());
    const Real rms = std::sqrt(squares / total), ninetieth = errors[errors.size() * 9 / 10];
    std::printf("%zu panels: d phi/dx error (of its largest value) RMS %.3g, 90th percentile %.3g, largest %.3g\n", c.size(), rms, ninetieth,
                errors.back());
    EXPECT_LT(rms, 0.5 * previous) << panels;  // first order or better
    previous = rms;
    if (panels == 1600) {
      EXPECT_LT(ninetieth, 0.02);
    }
  }
}

TEST(SectionalLoads, VanishInTheLongWaveLimit) {
  // omega -> 0: the box rides the wave quasi-statically (heave = elevation, pitch = slope -> 0), the
  // incident pressure rho g eta is the hydrostatic change of the heave, and the weight and buoyancy
  // of every part stay in balance: the dynamic cut loads per metre of wave go to zero with k.
  const BoxParameters p = test::box_6x2x1();
  const Mesh box = test::box_mesh(p, 400);
  const HydroDatabase db = solve_database(box, {0.05, 1.6}, {180, 135});
  const Hydrostatics h = compute_hydrostatics(box);
  const std::vector<MassItem> items = box_masses(p, h.water.density * h.volume, -0.3);
  const Stability s = compute_stability(h, combine_mass_items(items));
  const MotionModel model = rigid(s.mass_matrix, s.restoring);
  const auto loads = sectional_loads(db, solve_motions(db, model), model, items, {"midship", {Vec3(0.1, 0, 0), Vec3(1, 0, 0)}, {}});
  // k L = 0.0015 at omega = 0.05: the loads fall by more than three orders from omega = 1.6.
  EXPECT_LT(loads[0].cwiseAbs().maxCoeff(), 1e-3 * loads[1].cwiseAbs().maxCoeff());  // measured 2.4e-4
}

TEST(SectionalLoads, PanelRestoringEqualsTheHydrostaticRestoring) {
  // Two independent integrations over the same flat panels: the hydrostatics module's (waterplane
  // and volume integrals with the m g terms) and the body-axes pressure change on the panels. A
  // hemisphere (its panels are flat, so both see the same surface) about an off-centre point.
  SphereParameters p;
  MeshDensity d;
  d.target_panels = 400;
  const Mesh hemisphere = generate_sphere(p, d);
  BemOptions o;
  o.reference_point = Vec3(0.3, -0.2, -0.1);
  o.headings_rad = {0.0};
  const BemSolver solver(hemisphere, o);
  const HydroDatabase db = make_hydro_database(solver, o, {solver.solve(1.0)});
  HydrostaticsOptions ho;
  ho.reference_point = o.reference_point;
  const Hydrostatics h = compute_hydrostatics(hemisphere, ho);
  MassProperties mass;
  mass.mass = h.water.density * h.volume;
  mass.centre_of_gravity = Vec3(h.centre_of_buoyancy.x(), h.centre_of_buoyancy.y(), -0.2);
  const Mat6 expected = compute_stability(h, mass).restoring;
  const Eigen::MatrixXd got = panel_restoring_matrix(db, mass);
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff()) << got << "\n\n" << expected;
}

TEST(SectionalLoads, StillWaterShearAndMomentOfABoxFollowBeamStatics) {
  // Box L x B x T with two point masses of half the displacement each at x = +-L/4. The part
  // forward of x = L/8 carries buoyancy rho g B T (3L/8), the forward mass, and the pressure on the
  // bow end P = rho g B T^2 / 2 at 2T/3 below the surface: the cut's forces on the part are
  // Fx = P (compression), Fz = -(buoyancy - weight), and its moment about the cut
  // My = 3L/16 buoyancy - L/8 weight - 2T/3 P.
  BoxParameters p;
  p.length = 8;
  p.beam = 2;
  p.draft = 1;
  MeshDensity d;
  d.panel_size = 0.5;  // a panel edge at the cut
  const Mesh box = generate_box(p, d);
  const HydroDatabase db = solve_database(box, {1.0}, {180});
  const Real rg = db.water.density * db.water.gravity, disp = db.water.density * p.length * p.beam * p.draft;
  const std::vector<MassItem> items{{"aft", disp / 2, {-2, 0, -0.2}, Mat3::Zero()}, {"fore", disp / 2, {2, 0, -0.2}, Mat3::Zero()}};
  const Vec6 load = still_water_sectional_load(db, items, {"x = L/8", {Vec3(1, 0, 0), Vec3(1, 0, 0)}, {}});
  const Real buoyancy = rg * p.beam * p.draft * 3.0, weight = disp / 2 * db.water.gravity, end = rg * p.beam * p.draft * p.draft / 2;
  EXPECT_NEAR(load[0], end, 1e-9 * buoyancy);
  EXPECT_NEAR(load[1], 0, 1e-9 * buoyancy);
  EXPECT_NEAR(load[2], -(buoyancy - weight), 1e-9 * buoyancy);
  EXPECT_NEAR(load[4], 1.5 * buoyancy - 1.0 * weight - 2.0 / 3 * p.draft * end, 1e-9 * buoyancy);
  EXPECT_NEAR(load[3], 0, 1e-9 * buoyancy);
  EXPECT_NEAR(load[5], 0, 1e-9 * buoyancy);
}

TEST(SectionalLoads, TwinHullCentreplaneLoadsInHeadSeasFollowTheMirrorSymmetry) {
  // In head seas the flow and the motions are mirror-symmetric about y = 0: the load of the port
  // half on the starboard half is the mirror image of the reverse load and, by Newton, its
  // opposite. That leaves the vertical shear, the longitudinal force and the pitch-connecting
  // moment zero; the side force, the prying (transverse bending) moment and the yaw-splitting
  // moment survive (the deck's mass heaving with the hulls pries them apart). The SWATH-B
  // generator hull, masses in each hull and on the cross-deck either side of y = 0.
  SwathParameters p;
  MeshDensity d;
  d.target_panels = 800;
  const Mesh swath = generate_swath(p, d).mesh;
  const HydroDatabase db = solve_database(swath, {0.5, 0.8, 1.1}, {180, 90});
  const std::vector<MassItem> items = test::swath_mass_items(p, compute_hydrostatics(swath));
  // The equations of motion with the restoring the loads assume (the solver's flattened quads are
  // not quite the hydrostatics' triangles: the two restoring matrices differ by ~1e-4 of C55 here).
  const MassProperties mass = combine_mass_items(items);
  const MotionModel model = rigid(rigid_body_mass_matrix(mass, db.rotation_center), panel_restoring_matrix(db, mass));
  const MotionRaos motions = solve_motions(db, model);
  const auto loads = sectional_loads(db, motions, model, items, {"centreplane", {Vec3(0, 0, 0), Vec3(0, 1, 0)}, {}});
  for (size_t f = 0; f < loads.size(); ++f) {
    const Real forces = loads[f].leftCols(3).cwiseAbs().maxCoeff(), moments = loads[f].rightCols(3).cwiseAbs().maxCoeff();
    EXPECT_LT(std::abs(loads[f](0, 0)), 1e-6 * forces) << "longitudinal force, omega " << db.omega[f];
    EXPECT_LT(std::abs(loads[f](0, 2)), 1e-6 * forces) << "vertical shear";
    EXPECT_LT(std::abs(loads[f](0, 4)), 1e-6 * moments) << "pitch-connecting moment";
    EXPECT_GT(std::abs(loads[f](0, 3)), 1e-3 * moments) << "prying moment";
  }
}

TEST(SectionalLoads, RefusesWhatItCannotDo) {
  HydroDatabase db;
  MotionRaos m;
  EXPECT_THROW(sectional_loads(db, m, {}, {}, {"c", {}, {}}), InputError);
  SphereParameters p;
  MeshDensity d;
  d.target_panels = 100;
  const HydroDatabase solved = solve_database(generate_sphere(p, d), {1.0}, {0});
  const std::vector<MassItem> on_plane{{"centre", 1000, Vec3(0, 0, -0.3), Mat3::Zero()}};
  EXPECT_THROW(still_water_sectional_load(solved, on_plane, {"c", {Vec3::Zero(), Vec3::UnitX()}, {}}), InputError);
  // Motions that were not solved from this database's panels.
  EXPECT_THROW(sectional_loads(solved, m, {}, {}, {"c", {Vec3::Zero(), Vec3::UnitX()}, {}}), InputError);
}

TEST(SectionalLoads, AtSpeedThePartsStillAddUpToTheEquationsOfMotion) {
  // The SWATH-B generator hull at 11.6 kn with drag strips and an aft fin on each hull, cut at the
  // centreplane and at a transverse plane through struts and hulls, each seen from both sides, in
  // head, bow-quartering and following seas (omega_e < 0 there for the short waves: the conjugated
  // frame). Then the mirror symmetry in head seas, and U = 0 through the speed solver reproducing
  // the database's loads.
  SwathParameters p;
  MeshDensity d;
  d.target_panels = 600;
  const Mesh swath = generate_swath(p, d).mesh;
  BemOptions o;
  for (Real h : {180.0, 135.0, 0.0}) o.headings_rad.push_back(h * pi / 180);
  const BemSolver solver(swath, o);
  const std::vector<Real> omega{0.5, 0.8, 1.1, 2.0};  // 2.0 > g / U: met at omega_e < 0 in following seas
  std::vector<FrequencyResult> results;
  for (Real w : omega) results.push_back(solver.solve(w));
  const HydroDatabase db = make_hydro_database(solver, o, results);
  const Hydrostatics h = compute_hydrostatics(swath);
  const Real total = h.water.density * h.volume, xb = h.centre_of_buoyancy.x();
  std::vector<MassItem> items;
  for (Real y : {-p.hull_spacing / 2, p.hull_spacing / 2})
    for (Real dx : {-15.0, 15.0}) {
      items.push_back({"hull", 0.175 * total, {xb + dx, y, -6.0}, inertia_from_radii_of_gyration(0.175 * total, {1.5, 10, 10})});
      items.push_back({"deck", 0.075 * total, {xb + dx, y / 2, 6.0}, inertia_from_radii_of_gyration(0.075 * total, {3, 8, 8})});
    }
  const MassProperties mass = combine_mass_items(items);
  MotionModel model = rigid(rigid_body_mass_matrix(mass, db.rotation_center), panel_restoring_matrix(db, mass));
  model.drag = drag_strips(db.panels, {"all", {}, 1.0, 1.0}, 6.0);
  for (Real y : {-p.hull_spacing / 2, p.hull_spacing / 2}) model.fins.push_back({"aft", Vec3(xb - 25, y * 1.2, -6.0), 6.0, 2.0, 0.0, 2.2});
  const Real U = 11.6 * 1852.0 / 3600.0;  // 11.6 kn
  // The cuts whose loads the motions at speed carry (the grid's functionals of the scattered wave).
  std::vector<Cut> cuts;
  for (const auto& [point, normal] : {std::pair{Vec3(0, 0, 0), Vec3(0, 1, 0)}, std::pair{Vec3(xb + 1, 0, 0), Vec3(1, 0, 0)}})
    for (Real side : {1.0, -1.0}) cuts.push_back({"", {point, side * normal}, {}});
  const MotionRaos at_speed = solve_motions_at_speed(solver, omega, o.headings_rad, U, model, {}, cuts);
  bool met_negative = false;
  for (const auto& e : at_speed.encounter_frequency) met_negative |= (e.array() < 0).any();
  EXPECT_TRUE(met_negative);
  for (const auto& [point, normal] : {std::pair{Vec3(0, 0, 0), Vec3(0, 1, 0)}, std::pair{Vec3(xb + 1, 0, 0), Vec3(1, 0, 0)}}) {
    const auto a = sectional_loads(db, at_speed, model, items, {"a", {point, normal}, {}});
    const auto b = sectional_loads(db, at_speed, model, items, {"b", {point, -normal}, {}});
    const Real scale = largest(a);
    ASSERT_GT(scale, 0);
    for (size_t f = 0; f < a.size(); ++f) EXPECT_LT((a[f] + b[f]).cwiseAbs().maxCoeff(), 1e-6 * scale) << "frequency " << f;
  }
  // Head seas (direction 0 here): still mirror-symmetric at speed.
  const auto centre = sectional_loads(db, at_speed, model, items, {"centreplane", {Vec3(0, 0, 0), Vec3(0, 1, 0)}, {}});
  for (size_t f = 0; f < centre.size(); ++f) {
    const Real forces = centre[f].leftCols(3).cwiseAbs().maxCoeff(), moments = centre[f].rightCols(3).cwiseAbs().maxCoeff();
    EXPECT_LT(std::abs(centre[f](0, 2)), 1e-6 * forces) << "vertical shear";
    EXPECT_LT(std::abs(centre[f](0, 4)), 1e-6 * moments) << "pitch-connecting moment";
  }
  // The fins and the speed change the loads.
  const MotionRaos at_rest = solve_motions(db, model);
  const auto rest = sectional_loads(db, at_rest, model, items, {"centreplane", {Vec3(0, 0, 0), Vec3(0, 1, 0)}, {}});
  EXPECT_GT((centre[1] - rest[1]).cwiseAbs().maxCoeff(), 0.05 * rest[1].cwiseAbs().maxCoeff());
  const MotionRaos zero = solve_motions_at_speed(solver, omega, o.headings_rad, 0.0, model, {}, cuts);
  const auto again = sectional_loads(db, zero, model, items, {"centreplane", {Vec3(0, 0, 0), Vec3(0, 1, 0)}, {}});
  for (size_t f = 0; f < rest.size(); ++f)
    EXPECT_LT((again[f] - rest[f]).cwiseAbs().maxCoeff(), 1e-9 * rest[f].cwiseAbs().maxCoeff()) << "frequency " << f;
}

TEST(SectionalLoads, FromTheTranslatingPulsatingSolve) {
  // The 6 x 2 x 1 m box solved by the translating-pulsating source (the source formulation with
  // Brard's waterline integral, no lid), k0 L 0.9 from 135 deg: at U = 0 its motions, a cut's
  // loads and the panel pressures are those of the zero-speed solve of the same formulation
  // (within 2e-3 of the largest; measured 1.2e-5, 1.9e-4, 3.2e-4: the Green functions' numerics),
  // and at Fn 0.2 the two sides of a cut still add up to the equations of motion (1e-6): the cuts
  // integrate the pressures the body's forces are made of.
  const BoxParameters p = test::box_6x2x1();
  const Mesh box = test::box_mesh(p, 150);
  BemOptions o;
  o.formulation = BemFormulation::source;
  o.remove_irregular_frequencies = false;
  o.headings_rad = {0.75 * pi};
  // The database's solver takes the fore-aft symmetry (its panels in another order), the
  // translating-pulsating one cannot.
  const BemSolver zero_speed(box, o);
  const HydroDatabase db = make_hydro_database(zero_speed, o, {zero_speed.solve(1.2)});
  o.use_fore_aft_symmetry = false;
  const BemSolver solver(box, o);
  const Hydrostatics hs = compute_hydrostatics(box);
  const std::vector<MassItem> items = box_masses(p, hs.water.density * hs.volume, -0.3);
  const Stability s = compute_stability(hs, combine_mass_items(items));
  const MotionModel model = rigid(s.mass_matrix, s.restoring);
  const MotionRaos rest = solve_motions(db, model);
  const MotionRaos zero = solve_motions_translating_pulsating(solver, db.omega, db.wave_direction, 0.0, model, nullptr, db.panels.centroid);
  EXPECT_LT((zero.motion[0] - rest.motion[0]).cwiseAbs().maxCoeff(), 2e-3 * rest.motion[0].cwiseAbs().maxCoeff());
  const Cut cut{"fore", {Vec3(1.1, 0, 0), Vec3(1, 0, 0)}, {}};
  const auto expected = sectional_loads(db, rest, model, items, cut), loads = sectional_loads(db, zero, model, items, cut);
  EXPECT_LT((loads[0] - expected[0]).cwiseAbs().maxCoeff(), 2e-3 * largest(expected));
  const Eigen::VectorXcd expected_pressure = panel_pressures(db, rest, 0, 0), pressure = panel_pressures(db, zero, 0, 0);
  EXPECT_LT((pressure - expected_pressure).cwiseAbs().maxCoeff(), 2e-3 * expected_pressure.cwiseAbs().maxCoeff());
  const Real U = 0.2 * std::sqrt(db.water.gravity * p.length);
  const MotionRaos at_speed = solve_motions_translating_pulsating(solver, db.omega, db.wave_direction, U, model, nullptr, db.panels.centroid);
  const auto a = sectional_loads(db, at_speed, model, items, cut);
  const auto b = sectional_loads(db, at_speed, model, items, {"aft", {cut.plane.point, -cut.plane.normal}, {}});
  EXPECT_LT((a[0] + b[0]).cwiseAbs().maxCoeff(), 1e-6 * largest(a));
  EXPECT_GT((a[0] - loads[0]).cwiseAbs().maxCoeff(), 0.05 * largest(a));  // the speed matters
}
