// Motions per sea state: the same as solving afresh with that sea state's drag linearization, a
// sea state asked for again comes from the cache, and without drag the RAOs do not depend on it.
#include <gtest/gtest.h>

#include "response/response_fixtures.hpp"

#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/sea_state.hpp"
#include "seaload/response/viscous.hpp"

using namespace seaload;
using test::rigid;
using test::solve_database;

namespace {

// A Pierson-Moskowitz-like shape of a given level at the frequencies (the module needs only values).
std::vector<Real> spectrum(const std::vector<Real>& omega, Real hs, Real wp) {
  std::vector<Real> s;
  for (Real w : omega) s.push_back(5.0 / 16 * hs * hs * std::pow(wp, 4) / std::pow(w, 5) * std::exp(-1.25 * std::pow(wp / w, 4)));
  return s;
}

}  // namespace

TEST(SeaStateMotions, EqualAFreshSolveAndAreCached) {
  const BoxParameters p = test::box_6x2x1();
  const Mesh box = test::box_mesh(p, 300);
  const std::vector<Real> omega{0.6, 1.0, 1.4, 1.8, 2.2, 2.6};
  const HydroDatabase db = solve_database(box, omega, {180, 90});
  const Hydrostatics h = compute_hydrostatics(box);
  MassProperties mass;
  mass.mass = h.water.density * h.volume;
  mass.centre_of_gravity = Vec3(0, 0, -0.2);
  mass.inertia_about_cog = inertia_from_radii_of_gyration(mass.mass, {0.7, 1.7, 1.7});
  const Stability s = compute_stability(h, mass);
  MotionModel model = rigid(s.mass_matrix, s.restoring);
  model.drag = drag_strips(db.panels, {"box", {}, 1.0, 1.0}, 0.5);
  const MotionRaos regular = solve_motions(db, model);
  SeaStateMotions per_sea(regular, model);
  const std::vector<Real> mild = spectrum(omega, 1.0, 1.2), severe = spectrum(omega, 4.0, 1.2);
  const MotionRaos& a = per_sea.in_sea_state(mild);
  const MotionRaos& b = per_sea.in_sea_state(severe);
  EXPECT_EQ(per_sea.solves(), 2);
  EXPECT_EQ(&per_sea.in_sea_state(mild), &a);  // from the cache
  EXPECT_EQ(per_sea.solves(), 2);
  for (const auto& [got, sea] : {std::pair{&a, &mild}, std::pair{&b, &severe}}) {
    MotionModel direct = model;
    direct.linearization.kind = DragLinearization::Kind::sea_state;
    direct.linearization.spectrum = *sea;
    const MotionRaos fresh = solve_motions(db, direct);
    for (size_t f = 0; f < omega.size(); ++f) {
      EXPECT_LT((got->motion[f] - fresh.motion[f]).cwiseAbs().maxCoeff(), 1e-12 * fresh.motion[f].cwiseAbs().maxCoeff());
      EXPECT_LT((got->drag_damping[f] - fresh.drag_damping[f]).cwiseAbs().maxCoeff(), 1e-9 * fresh.drag_damping[f].cwiseAbs().maxCoeff());
    }
  }
  // The higher sea (same peak, four times the Hs) has faster relative flow, more drag damping and
  // other RAOs: they depend on the sea state.
  EXPECT_GT(b.drag_damping[0].sum(), 2 * a.drag_damping[0].sum());
  Real change = 0, size = 0;
  for (size_t f = 0; f < omega.size(); ++f) {
    change = std::max(change, (b.motion[f] - a.motion[f]).cwiseAbs().maxCoeff());
    size = std::max(size, a.motion[f].cwiseAbs().maxCoeff());
  }
  EXPECT_GT(change, 0.01 * size);
  // Without drag the motions given, whatever the sea.
  SeaStateMotions undamped(solve_motions(db, rigid(s.mass_matrix, s.restoring)), rigid(s.mass_matrix, s.restoring));
  EXPECT_EQ(undamped.in_sea_state(severe).motion[2], solve_motions(db, rigid(s.mass_matrix, s.restoring)).motion[2]);
  EXPECT_EQ(undamped.solves(), 0);
  EXPECT_THROW(per_sea.in_sea_state({1.0}), InputError);
  EXPECT_THROW(SeaStateMotions(MotionRaos{}, model), InputError);
}
