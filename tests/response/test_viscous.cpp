// Cross-flow drag and fins: the strips' projected areas, the equivalent linearization converging
// to the dissipation of the quadratic drag (regular waves) and to Borgman's sigma (a sea state),
// the fin formulas' limits, and an aft fin stiffening pitch at speed but doing nothing at rest.
#include <gtest/gtest.h>

#include "response/response_fixtures.hpp"

#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/environment/spectrum.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/forward_speed.hpp"
#include "seaload/response/viscous.hpp"

using namespace seaload;

namespace {

struct Floating {
  HydroDatabase db;
  MotionModel model;
};

// A 6 x 2 x 1 box, freely floating, solved at the given frequencies in head and beam seas.
Floating floating_box(const std::vector<Real>& omega) {
  const BoxParameters p = test::box_6x2x1();
  const Mesh box = test::box_mesh(p, 300);
  BemOptions o;
  o.headings_rad = {pi, pi / 2};
  const BemSolver solver(box, o);
  std::vector<FrequencyResult> results;
  for (Real w : omega) results.push_back(solver.solve(w));
  Floating out{make_hydro_database(solver, o, results), {}};
  const Hydrostatics h = compute_hydrostatics(box);
  MassProperties m;
  m.mass = h.water.density * h.volume;
  m.centre_of_gravity = Vec3(0, 0, -0.4);
  m.inertia_about_cog = inertia_from_radii_of_gyration(m.mass, {0.7, 1.6, 1.7});
  const Stability s = compute_stability(h, m);
  out.model.mass = s.mass_matrix;
  out.model.stiffness = s.restoring;
  return out;
}

// The strip's relative velocity per metre of wave amplitude (body minus wave, along the strip).
Complex relative_velocity(const MotionRaos& m, size_t f, size_t h, const DragStrip& s) {
  const Eigen::Vector3cd e = s.direction.cast<Complex>();  // real: e.dot(v) does not conjugate v
  const Complex body = Complex(0, encounter_frequency(m, f, h)) * e.dot(point_displacement(m, f, s.position).row(h).transpose());
  return body - e.dot(incident_velocity(m, f, s.position, default_gravity, INFINITY).row(h).transpose());
}

}  // namespace

TEST(Viscous, StripsProjectTheHullsSections) {
  Floating b = floating_box({1.0});
  DragComponent all{"box", {}, 1.2, 0.8};
  const std::vector<DragStrip> strips = drag_strips(b.db.panels, all, 1.0);
  Real vertical = 0, lateral = 0;
  for (const DragStrip& s : strips) (s.direction.z() != 0 ? vertical : lateral) += s.drag_area;
  EXPECT_NEAR(vertical, 1.2 * 6 * 2, 1e-9);  // Cd x the bottom (a surface-piercing box has no deck)
  EXPECT_NEAR(lateral, 0.8 * 6 * 1, 1e-9);   // Cd x the side
  // A twin hull: one strip per hull at each x, each at its hull's y.
  SwathParameters sp;
  MeshDensity d;
  d.target_panels = 600;
  BemOptions o;
  const BemSolver swath(generate_swath(sp, d).mesh, o);
  const HydroDatabase twin = make_hydro_database(swath, o, {swath.solve(1.0)});
  const std::vector<DragStrip> hulls = drag_strips(twin.panels, {"lower hulls", {{Vec3(0, 0, -3.3), -Vec3::UnitZ()}}, 1, 1}, 5.0);
  ASSERT_FALSE(hulls.empty());
  for (const DragStrip& s : hulls) EXPECT_NEAR(std::abs(s.position.y()), sp.hull_spacing / 2, 0.3);
  DragComponent none{"nothing", {{Vec3(0, 0, 5), Vec3::UnitZ()}}, 1, 1};
  EXPECT_THROW(drag_strips(b.db.panels, none, 1.0), InputError);
}

TEST(Viscous, RegularWaveLinearizationDissipatesWhatTheQuadraticDragDoes) {
  Floating b = floating_box({1.2, 2.0, 2.6});
  b.model.drag = drag_strips(b.db.panels, {"box", {}, 1.0, 1.0}, 1.0);
  b.model.linearization.wave_amplitude = 1.5;
  const MotionRaos linear = solve_motions(b.db, b.model);
  EXPECT_GT(linear.drag_iterations, 1);
  EXPECT_LT(linear.drag_iterations, b.model.linearization.max_iterations);
  const Real rho = default_water_density, a = 1.5;
  for (size_t f = 0; f < 3; ++f)
    for (size_t h = 0; h < 2; ++h)
      for (size_t s = 0; s < b.model.drag.size(); ++s) {
        const DragStrip& strip = b.model.drag[s];
        const Complex W = a * relative_velocity(linear, f, h, strip);
        const Real w = b.db.omega[f], bs = linear.drag_damping[f](h, s);
        // Energy per cycle: nonlinear 1/2 rho CdA Int |w|^3 dt against linear b Int w^2 dt (midpoint rule).
        const int n = 4000;
        Real nonlinear = 0, lin = 0;
        for (int i = 0; i < n; ++i) {
          const Real t = (i + 0.5) / n * 2 * pi / w, v = (W * std::exp(Complex(0, w * t))).real();
          nonlinear += 0.5 * rho * strip.drag_area * std::abs(v) * v * v;
          lin += bs * v * v;
        }
        EXPECT_NEAR(lin / nonlinear, 1.0, 1e-4) << f << " " << h << " " << s;
      }
  // The drag damps: the heave and pitch responses are smaller than without it.
  b.model.drag.clear();
  const MotionRaos inviscid = solve_motions(b.db, b.model);
  for (size_t f = 0; f < 3; ++f) EXPECT_LT(std::abs(linear.motion[f](0, 2)), std::abs(inviscid.motion[f](0, 2)));
}

TEST(Viscous, SeaStateLinearizationMatchesBorgmansSigma) {
  std::vector<Real> omega;
  for (Real w = 0.8; w <= 3.01; w += 0.2) omega.push_back(w);
  Floating b = floating_box(omega);
  b.model.drag = drag_strips(b.db.panels, {"box", {}, 1.0, 1.0}, 2.0);
  const SpectrumPtr sea_state = issc_spectrum(2.0, 5.0, PeriodKind::zero_crossing);
  const WaveSpectrum& sea = *sea_state;
  b.model.linearization.kind = DragLinearization::Kind::sea_state;
  for (Real w : omega) b.model.linearization.spectrum.push_back(sea.density(w));
  const MotionRaos m = solve_motions(b.db, b.model);
  const Real rho = default_water_density;
  for (size_t h = 0; h < 2; ++h)
    for (size_t s = 0; s < b.model.drag.size(); ++s) {
      Real variance = 0;  // trapezoidal rule over the grid
      for (size_t f = 0; f < omega.size(); ++f) {
        const Real width = (f > 0 ? omega[f] - omega[f - 1] : 0) / 2 + (f + 1 < omega.size() ? omega[f + 1] - omega[f] : 0) / 2;
        variance += width * sea.density(omega[f]) * std::norm(relative_velocity(m, f, h, b.model.drag[s]));
      }
      const Real expected = 0.5 * rho * b.model.drag[s].drag_area * std::sqrt(8 / pi) * std::sqrt(variance);
      for (size_t f = 0; f < omega.size(); ++f) EXPECT_NEAR(m.drag_damping[f](h, s) / expected, 1.0, 1e-4);
    }
}

TEST(Fins, LiftSlopeAndInterferenceLimits) {
  Fin f{"fin", Vec3::Zero(), 2.0, 1.0, 0.0, 0.0};
  // AR = 2 span^2 / S = 1: 1.8 pi / (sqrt(5) + 1.8).
  EXPECT_NEAR(fin_lift_slope(f), 1.8 * pi / (std::sqrt(5.0) + 1.8), 1e-12);
  // Very high aspect ratio: 1.8 pi (the formula's lifting-line limit); sweep lowers it.
  Fin wide = f;
  wide.span = 100;
  EXPECT_NEAR(fin_lift_slope(wide), 1.8 * pi, 0.01);
  // Sweep lowers the slope of a high-aspect-ratio fin (towards 1.8 pi cos L), hardly a stubby one.
  Fin slender = f, swept = f;
  slender.span = 3;  // AR 9
  swept.span = 3;
  swept.sweep_deg = 30;
  EXPECT_LT(fin_lift_slope(swept), fin_lift_slope(slender));
  // Slender-body interference: 1 without a body, 2 as the body fills the span.
  EXPECT_EQ(wing_body_interference(f), 1.0);
  Fin on_body = f;
  on_body.body_radius = 1e-6;
  EXPECT_NEAR(wing_body_interference(on_body), 1.0, 1e-3);
  on_body.body_radius = 1e4;
  EXPECT_NEAR(wing_body_interference(on_body), 2.0, 1e-2);
  on_body.body_radius = 1.0;  // r / (r + span) = 0.5
  EXPECT_GT(wing_body_interference(on_body), 1.3);
  EXPECT_LT(wing_body_interference(on_body), 1.6);
}

TEST(Fins, AnAftFinStiffensPitchAtSpeedAndDoesNothingAtRest) {
  const Fin aft{"aft", Vec3(-2.5, 0, -0.8), 0.5, 0.5, 0, 0};
  const FinTerms at_speed = fin_terms({aft}, 5.0, default_water_density, Vec3::Zero(), 6);
  EXPECT_GT(at_speed.stiffness(4, 4), 0);  // restoring pitch moment: the aft fin meets the flow at -theta_5
  EXPECT_GT(at_speed.damping(2, 2), 0);
  EXPECT_GT(at_speed.damping(4, 4), 0);
  const Fin forward{"forward", Vec3(2.5, 0, -0.8), 0.5, 0.5, 0, 0};
  EXPECT_LT(fin_terms({forward}, 5.0, default_water_density, Vec3::Zero(), 6).stiffness(4, 4), 0);
  const FinTerms at_rest = fin_terms({aft}, 0.0, default_water_density, Vec3::Zero(), 6);
  EXPECT_EQ(at_rest.stiffness.norm(), 0);
  EXPECT_EQ(at_rest.damping.norm(), 0);
  // In the equations of motion: identical at rest, smaller heave and pitch near resonance at speed.
  Floating b = floating_box({1.0});
  const MotionRaos without = solve_motions(b.db, b.model);
  b.model.fins = {aft};
  const MotionRaos with = solve_motions(b.db, b.model);
  EXPECT_LT((with.motion[0] - without.motion[0]).norm(), 1e-12 * without.motion[0].norm());
}
