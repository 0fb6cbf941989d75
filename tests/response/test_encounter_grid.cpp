// The encounter-frequency grid: its interpolation rule against functions it must reproduce
// exactly, the poles of a known rational function, and the motions and sectional loads of a SWATH
// at speed on the grid against the exact per-encounter-frequency solve.
#include <gtest/gtest.h>

#include "response/encounter_grid.hpp"
#include "response/response_fixtures.hpp"

#include <cmath>

#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/forward_speed.hpp"
#include "seaload/response/named_responses.hpp"
#include "seaload/response/sectional_loads.hpp"

using namespace seaload;

namespace {

Complex interpolate(const detail::Stencil& s, const std::vector<Real>& x, Complex (*f)(Real)) {
  Complex v = 0;
  for (const auto& [i, weight] : s) v += weight * f(x[i]);
  return v;
}

const Complex pole(1.3, 0.02);
Complex cubic(Real x) { return Complex(1 - 2 * x + 0.5 * x * x * x, x * x); }
Complex resonant(Real x) { return cubic(x) / (x - pole); }

}  // namespace

TEST(EncounterGrid, InterpolationIsExactAtNodesForCubicsAndForCubicsOverTheResonancesPoles) {
  const std::vector<Real> x{0.2, 0.5, 0.7, 1.0, 1.1, 1.6, 2.0};
  const detail::Stencil at_node = detail::interpolation_stencil(x, 1.1);
  ASSERT_EQ(at_node.size(), 1u);
  EXPECT_EQ(at_node[0].first, 4u);
  for (Real w : {0.2, 0.33, 0.95, 1.37, 1.99}) {
    EXPECT_LT(std::abs(interpolate(detail::interpolation_stencil(x, w), x, cubic) - cubic(w)), 1e-12) << w;
    EXPECT_LT(std::abs(interpolate(detail::interpolation_stencil(x, w, {pole}), x, resonant) - resonant(w)), 1e-10) << w;
    // Without the pole the peak at 1.3 is cut off.
    if (std::abs(w - 1.37) < 1e-9) {
      EXPECT_GT(std::abs(interpolate(detail::interpolation_stencil(x, w), x, resonant) - resonant(w)), 0.1 * std::abs(resonant(w)));
    }
  }
  for (size_t i = 0; i < x.size(); ++i)
    EXPECT_LT(std::abs(interpolate(detail::leave_one_out_stencil(x, i, {pole}), x, resonant) - resonant(x[i])), 1e-10) << i;
}

TEST(EncounterGrid, FindsTheResonancesPolesOfSampledFunctions) {
  // Two functions sharing the poles 0.9 + 0.01 i and 1.7 + 0.03 i over a smooth background.
  const Complex p1(0.9, 0.01), p2(1.7, 0.03);
  std::vector<Real> z;
  for (int i = 0; i <= 40; ++i) z.push_back(0.2 + 0.045 * i);
  Eigen::MatrixXcd f(static_cast<long>(z.size()), 2);
  for (size_t i = 0; i < z.size(); ++i) {
    f(i, 0) = 0.02 / (z[i] - p1) + std::exp(-z[i]);
    f(i, 1) = Complex(0, 0.05) / (z[i] - p2) + 0.01 / (z[i] - p1) + z[i] * z[i];
  }
  const std::vector<Complex> poles = detail::rational_poles(z, f, 1e-8);
  for (Complex p : {p1, p2}) {
    Real nearest = 1e300;
    for (Complex q : poles) nearest = std::min(nearest, std::abs(q - p));
    EXPECT_LT(nearest, 1e-6) << p;
  }
}

TEST(EncounterGrid, MotionsAndLoadsAtSpeedMatchTheExactSolveWithFewerPanelSolves) {
  // The SWATH-B generator hull (400 panels) at 11.6 kn in 24 wave frequencies and 7 headings from
  // following to head seas: the waves meet ~150 distinct encounter frequencies from ~0.1 to
  // ~2 rad/s, through the hull's trapped-wave resonances between the struts (1.2-1.8 rad/s).
  SwathParameters p;
  MeshDensity d;
  d.target_panels = 400;
  const Mesh swath = generate_swath(p, d).mesh;
  std::vector<Real> omega, headings;
  for (int i = 0; i < 24; ++i) omega.push_back(0.3 + 0.04 * i);
  for (int i = 0; i <= 6; ++i) headings.push_back(i * pi / 6);
  BemOptions o;
  o.headings_rad = headings;
  const BemSolver solver(swath, o);
  const std::vector<MassItem> items = test::swath_mass_items(p, compute_hydrostatics(swath));
  const MassProperties mass = combine_mass_items(items);
  const HydroDatabase db = solve_database(solver, omega);  // the panels and frequencies the loads integrate over
  const MotionModel model = test::rigid(rigid_body_mass_matrix(mass, o.reference_point), panel_restoring_matrix(db, mass));
  const Real U = 11.6 * 1852.0 / 3600.0;
  EncounterGridOptions exact_grid, interpolated;
  exact_grid.method = EncounterGridMethod::exact;
  EncounterGridReport exact_report;
  const Cut centreplane{"centreplane", {Vec3(0, 0, 0), Vec3(0, 1, 0)}, {}};
  // The wet deck's bow on the centreline, between the hulls, and a point beside a strut: their
  // disturbed relative motion from the grid's surface points.
  const std::vector<Vec3> deck{Vec3(20, 0, 4), Vec3(-5, 8, 4)};
  // At rest and at 11.6 kn on one grid: the waves at rest are met at their own frequencies.
  const std::vector<MotionRaos> exact =
      solve_motions_at_speeds(solver, omega, headings, {0.0, U}, model, exact_grid, &exact_report, {}, {centreplane}, deck);
  const EncounterGrid grid(solver, omega, headings, {0.0, U}, model, interpolated, {}, {centreplane}, deck);
  const EncounterGridReport& grid_report = grid.report();
  EXPECT_EQ(exact_report.panel_solves, exact_report.frequencies);
  EXPECT_LT(grid_report.panel_solves, 0.75 * exact_report.panel_solves);
  EXPECT_FALSE(grid_report.poles.empty());
  // Each dof's (and each load component's) worst difference within 1 % of its peak amplitude.
  auto check = [&](const std::vector<Eigen::MatrixXcd>& a, const std::vector<Eigen::MatrixXcd>& b, const char* what) {
    for (long k = 0; k < a[0].cols(); ++k) {
      Real peak = 0, worst = 0;
      for (size_t f = 0; f < a.size(); ++f) {
        peak = std::max(peak, a[f].col(k).cwiseAbs().maxCoeff());
        worst = std::max(worst, (a[f].col(k) - b[f].col(k)).cwiseAbs().maxCoeff());
      }
      EXPECT_LT(worst, 0.01 * peak) << what << " " << k;
    }
  };
  // At rest the grid's cases (diffraction by the adjoint functionals) equal the database's
  // (diffraction potentials on the panels).
  const MotionRaos at_rest = solve_motions(db, model);
  for (size_t f = 0; f < omega.size(); ++f) EXPECT_LT((exact[0].motion[f] - at_rest.motion[f]).norm(), 1e-10 * at_rest.motion[f].norm());
  const auto loads_at_rest = sectional_loads(db, at_rest, model, items, centreplane), exact_loads_at_rest = sectional_loads(db, exact[0], model, items, centreplane);
  for (size_t f = 0; f < omega.size(); ++f) EXPECT_LT((exact_loads_at_rest[f] - loads_at_rest[f]).norm(), 1e-9 * loads_at_rest[f].norm());
  const MotionRaos grid_at_rest = grid.motions(omega, headings, 0.0), grid_at_speed = grid.motions(omega, headings, U);
  check(at_rest.motion, grid_at_rest.motion, "motion at rest");
  check(exact[1].motion, grid_at_speed.motion, "motion");
  check(sectional_loads(db, exact[1], model, items, centreplane), sectional_loads(db, grid_at_speed, model, items, centreplane),
        "centreplane load");
  // The disturbed relative motion: the grid's at rest equals the database's (field potentials of
  // its panel potentials) and at speed the exact solve's.
  ResponseRequests requests;
  for (size_t k = 0; k < deck.size(); ++k) {
    ResponsePoint point{"deck" + std::to_string(k), deck[k], {"relative_motion", "disturbed_relative_motion", "disturbed_relative_velocity"}, {}, std::nullopt};
    point.disturbed = disturbed_surface(solver, db, deck[k]);
    requests.points.push_back(point);
  }
  ResponseSet set(db, model, items, requests);
  auto values = [&](const MotionRaos& m, const std::string& name) {
    std::vector<Eigen::MatrixXcd> out;
    for (const NamedResponse& r : set.evaluate(m, {name}))
      if (r.name == name)
        for (const Eigen::VectorXcd& v : r.value) out.push_back(v);
    EXPECT_EQ(out.size(), omega.size()) << name;
    return out;
  };
  for (size_t k = 0; k < deck.size(); ++k) {
    const std::string name = "deck" + std::to_string(k) + "_disturbed_relative_";
    for (const char* q : {"motion", "velocity"}) {
      const std::vector<Eigen::MatrixXcd> rest = values(at_rest, name + q), rest_grid = values(exact[0], name + q);
      for (size_t f = 0; f < omega.size(); ++f) EXPECT_LT((rest_grid[f] - rest[f]).norm(), 1e-8 * rest[f].norm()) << name << q << " at rest";
      check(values(exact[1], name + q), values(grid_at_speed, name + q), (name + q).c_str());
    }
    // The scattered and radiated waves matter there: against the incident wave alone the
    // relative motion at speed differs by more than half the wave's amplitude.
    const std::vector<Eigen::MatrixXcd> disturbed = values(exact[1], name + "motion"),
                                        incident = values(exact[1], "deck" + std::to_string(k) + "_relative_motion");
    Real difference = 0;
    for (size_t f = 0; f < omega.size(); ++f) difference = std::max(difference, (disturbed[f] - incident[f]).cwiseAbs().maxCoeff());
    EXPECT_GT(difference, 0.5) << name;
  }
  std::printf("exact %d solves, grid %d solves (%zu nodes, %d refinements, leave-one-out %.3g, %zu poles)\n", exact_report.panel_solves,
              grid_report.panel_solves, grid_report.nodes.size(), grid_report.refinements, grid_report.leave_one_out_error, grid_report.poles.size());

  // Headings and a speed the grid was not built for, from the same nodes (no panel solve),
  // against their own exact solve.
  const std::vector<Real> other_headings{75 * pi / 180, 165 * pi / 180};
  const Real other_speed = 8 * 1852.0 / 3600.0;
  const MotionRaos other_exact =
      solve_motions_at_speeds(solver, omega, other_headings, {other_speed}, model, exact_grid, nullptr, {}, {centreplane}).front();
  const MotionRaos other = grid.motions(omega, other_headings, other_speed);
  check(other_exact.motion, other.motion, "motion at 8 kn, 75 and 165 deg");
  check(sectional_loads(db, other_exact, model, items, centreplane), sectional_loads(db, other, model, items, centreplane),
        "centreplane load at 8 kn, 75 and 165 deg");
  // A wave met below the nodes' range is refused, not extrapolated.
  EXPECT_THROW(grid.motions({0.3}, {0.0}, 2 * U), InputError);
  // A cut the grid was not prepared for has no functionals.
  const Cut other_cut{"x = 0", {Vec3(0, 0, 0), Vec3(1, 0, 0)}, {}};
  EXPECT_THROW(sectional_loads(db, other, model, items, other_cut), InputError);

  // The database's solves as nodes: solved with the grid's functionals, the database is
  // unchanged and the grid needs fewer solves of its own, within the same bound.
  std::vector<FrequencyResult> seed;
  const HydroDatabase seeded_db = solve_database(solver, omega, encounter_grid_functionals(solver, {centreplane}), &seed);
  ASSERT_EQ(seed.size(), omega.size());
  for (size_t f = 0; f < omega.size(); ++f) {
    EXPECT_LT((seeded_db.added_mass[f] - db.added_mass[f]).norm(), 1e-12 * db.added_mass[f].norm());
    EXPECT_LT((seeded_db.diffraction[f] - db.diffraction[f]).norm(), 1e-12 * db.diffraction[f].norm());
  }
  EncounterGridReport seeded_report;
  const std::vector<MotionRaos> seeded =
      solve_motions_at_speeds(solver, omega, headings, {U}, model, interpolated, &seeded_report, seed, {centreplane});
  EXPECT_EQ(seeded_report.seeded_nodes, static_cast<int>(omega.size()));
  EXPECT_LT(seeded_report.panel_solves, grid_report.panel_solves);
  check(exact[1].motion, seeded[0].motion, "motion on the seeded grid");
  check(sectional_loads(db, exact[1], model, items, centreplane), sectional_loads(db, seeded[0], model, items, centreplane),
        "centreplane load on the seeded grid");
  EXPECT_THROW(EncounterGrid(solver, omega, headings, {U}, model, interpolated, seed, {}), InputError);  // seed of other functionals
  std::printf("seeded grid: %d solves of its own and %d of the database\n", seeded_report.panel_solves, seeded_report.seeded_nodes);
}
