// Forward speed: zero speed reproduces the zero-speed motions, the speed-corrected coefficients
// obey the Timman-Newman symmetry and the published strip-theory relations, and the
// Froude-Krylov force of a wave met at an encounter frequency equals the analytic one of a box.
#include <gtest/gtest.h>

#include "response/cases.hpp"
#include "response/response_fixtures.hpp"

#include <cmath>
#include <limits>

#include "seaload/core/numerics.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/forward_speed.hpp"

using namespace seaload;
using test::rigid;

namespace {

Mesh box_mesh(Real length, Real beam, Real draft, int panels) {
  BoxParameters p;
  p.length = length;
  p.beam = beam;
  p.draft = draft;
  MeshDensity d;
  d.target_panels = panels;
  return generate_box(p, d);
}

MotionModel floating(const Mesh& mesh) {
  const Hydrostatics h = compute_hydrostatics(mesh);
  MassProperties m;
  m.mass = h.water.density * h.volume;
  m.centre_of_gravity = h.centre_of_buoyancy + Vec3(0, 0, 0.1);
  m.inertia_about_cog = inertia_from_radii_of_gyration(m.mass, {0.8, 1.5, 1.5});
  const Stability s = compute_stability(h, m);
  return rigid(s.mass_matrix, s.restoring);
}

}  // namespace

TEST(ForwardSpeed, ZeroSpeedIsTheZeroSpeedSolution) {
  const Mesh box = box_mesh(6, 2, 1, 300);
  BemOptions o;
  o.headings_rad = {pi, 0.75 * pi, 0.3};
  const BemSolver solver(box, o);
  const std::vector<Real> omega = {0.8, 1.6, 2.4};
  std::vector<FrequencyResult> results;
  for (Real w : omega) results.push_back(solver.solve(w));
  const HydroDatabase db = make_hydro_database(solver, o, results);
  const MotionModel model = floating(box);
  const MotionRaos a = solve_motions(db, model), b = solve_motions_at_speed(solver, omega, o.headings_rad, 0.0, model);
  for (size_t f = 0; f < omega.size(); ++f) {
    EXPECT_LT((a.motion[f] - b.motion[f]).norm(), 1e-10 * a.motion[f].norm());
    for (size_t h = 0; h < 3; ++h) EXPECT_EQ(encounter_frequency(b, f, h), omega[f]);
  }
}

TEST(ForwardSpeed, CoefficientsFollowTimmanNewmanAndTheStripTheoryRelations) {
  const Mesh box = box_mesh(6, 2, 1, 300);
  BemOptions o;
  const BemSolver solver(box, o);
  const Real w = 1.3, U = 4.0;
  const FrequencyResult r = solver.solve(w);
  // The relations hold for reciprocal zero-speed coefficients: symmetrise (they agree to 0.5 %).
  const Eigen::MatrixXd a0 = 0.5 * (r.added_mass + r.added_mass.transpose()), b0 = 0.5 * (r.radiation_damping + r.radiation_damping.transpose());
  Eigen::MatrixXd a, b, am, bm;
  forward_speed_radiation(a0, b0, w, U, a, b);
  forward_speed_radiation(a0, b0, w, -U, am, bm);
  const Real scale_a = a0.cwiseAbs().maxCoeff(), scale_b = b0.cwiseAbs().maxCoeff();
  // Timman & Newman (1962): A_jk(U) = A_kj(-U), B_jk(U) = B_kj(-U).
  EXPECT_LT((a - am.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale_a);
  EXPECT_LT((b - bm.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale_b);
  // Salvesen, Tuck & Faltinsen (1970), their eqs. for the coupled heave-pitch and sway-yaw terms.
  const Real w2 = w * w;
  EXPECT_NEAR(a(2, 4), a0(2, 4) - U / w2 * b0(2, 2), 1e-9 * scale_a);
  EXPECT_NEAR(b(2, 4), b0(2, 4) + U * a0(2, 2), 1e-9 * scale_b);
  EXPECT_NEAR(a(4, 2), a0(4, 2) + U / w2 * b0(2, 2), 1e-9 * scale_a);
  EXPECT_NEAR(b(4, 2), b0(4, 2) - U * a0(2, 2), 1e-9 * scale_b);
  EXPECT_NEAR(a(4, 4), a0(4, 4) + U * U / w2 * a0(2, 2), 1e-9 * scale_a);
  EXPECT_NEAR(b(4, 4), b0(4, 4) + U * U / w2 * b0(2, 2), 1e-9 * scale_b);
  EXPECT_NEAR(a(1, 5), a0(1, 5) + U / w2 * b0(1, 1), 1e-9 * scale_a);
  EXPECT_NEAR(b(1, 5), b0(1, 5) - U * a0(1, 1), 1e-9 * scale_b);
  EXPECT_NEAR(a(5, 5), a0(5, 5) + U * U / w2 * a0(1, 1), 1e-9 * scale_a);
  for (int k : {0, 1, 2, 3})
    for (int j : {0, 1, 2, 3}) EXPECT_NEAR(a(k, j), a0(k, j), 1e-12 * scale_a) << k << j;  // no m-terms among these
}

TEST(ForwardSpeed, FroudeKrylovOfAWaveMetAtEncounterFrequencyIsTheBoxsAnalyticForce) {
  // Box L x B x T: heave F3 = rho g e^{-kT} L B sinc(k L cos b / 2) sinc(k B sin b / 2) and surge
  // F1 = 2 i rho g (1 - e^{-kT}) / k sin(k L cos b / 2) B sinc(k B sin b / 2), for waves of omega0
  // met at 5 m/s in head and bow-quartering seas (the panel integration is of the incident
  // pressure itself, 2 x 2 Gauss points per panel).
  const Real L = 6, B = 2, T = 1, U = 5, g = default_gravity, rho = default_water_density;
  const Mesh box = box_mesh(L, B, T, 1200);
  const BemSolver solver(box, BemOptions{});
  auto sinc = [](Real u) { return std::abs(u) < 1e-12 ? 1.0 : std::sin(u) / u; };
  for (Real omega0 : {0.8, 1.5})
    for (Real beta : {pi, 0.75 * pi}) {
      const Encounter e = encounter(omega0, beta, U, g, INFINITY);
      ASSERT_GT(e.omega_e, omega0);  // met head on: faster
      const FrequencyResult r = solver.solve(e.solve_omega, {e.wave});
      const Real k = e.wave.wavenumber, c = std::cos(beta), s = std::sin(beta);
      const Complex f3 = rho * g * std::exp(-k * T) * L * B * sinc(k * L * c / 2) * sinc(k * B * s / 2);
      const Complex f1 = Complex(0, 2) * rho * g * (1 - std::exp(-k * T)) / k * std::sin(k * L * c / 2) * B * sinc(k * B * s / 2);
      EXPECT_LT(std::abs(r.froude_krylov[0][2] - f3), 1e-3 * std::abs(f3)) << omega0 << " " << beta;
      EXPECT_LT(std::abs(r.froude_krylov[0][0] - f1), 1e-3 * std::abs(f1)) << omega0 << " " << beta;
    }
}

TEST(ForwardSpeed, FollowingSeasMetAtNegativeEncounterFrequencyAreConjugated) {
  // Waves of 2 rad/s (k = 0.41, c = 4.9 m/s) overtaken at 8 m/s in following seas: omega_e < 0,
  // solved at |omega_e| with the wave turned round; the heave still follows the long wave.
  const Encounter e = encounter(2.0, 0.0, 8.0, default_gravity, INFINITY);
  EXPECT_LT(e.omega_e, 0);
  EXPECT_TRUE(e.conjugated);
  EXPECT_NEAR(e.solve_omega, -e.omega_e, 1e-12);
  EXPECT_NEAR(e.wave.direction_rad, pi, 1e-12);
  EXPECT_EQ(e.wave.omega0, -2.0);
  // Met exactly at zero encounter frequency (U cos b = g / (2 omega0) x 2): solved at the floor.
  const Real w0 = 1.0, k0 = w0 * w0 / default_gravity;
  EXPECT_EQ(encounter(w0, 0.0, w0 / k0, default_gravity, INFINITY).solve_omega, minimum_encounter_frequency);
  // A long wave overtaken: the body rides it whatever the encounter frequency.
  const Mesh box = box_mesh(6, 2, 1, 300);
  BemOptions o;
  const BemSolver solver(box, o);
  const Real w = 0.3;  // k = 0.0092, c = 32.7 m/s: overtaken at 40 m/s
  const MotionRaos m = solve_motions_at_speed(solver, {w}, {0.0}, 40.0, floating(box));
  EXPECT_LT(m.encounter_frequency[0][0], 0);
  EXPECT_NEAR(std::abs(m.motion[0](0, 2)), 1.0, 0.02);
  EXPECT_NEAR(std::arg(m.motion[0](0, 2)), 0.0, 0.02);  // in phase with the wave at the origin
  // The pitch follows the slope, -d eta/dx = i k0 for waves along +x: its sign shows the
  // conjugation (without it the pitch would be -i k0).
  const Real k = w * w / default_gravity;
  EXPECT_NEAR(m.motion[0](0, 4).imag() / k, 1.0, 0.03);
  EXPECT_NEAR(m.motion[0](0, 4).real() / k, 0.0, 0.03);
}

TEST(ForwardSpeed, TheElevationAtSpeedOfTheIncidentWaveIsItsUnitAmplitudeInEveryFrame) {
  // eta = -(1/g) (i omega_e - U d/dx) phi_I at a body-fixed point is the wave's own elevation
  // e^{-i k (x cos b + y sin b)} whatever the speed: the convective term turns omega_e back into
  // omega0. Head, beam and following seas (the last met at negative encounter frequency, solved
  // turned round), with d/dx by the surface points' central differences.
  const Real g = default_gravity, U = 6.0, spacing = 0.05;
  const Vec3 x(3.0, -2.0, 0.0);
  for (Real heading : {pi, pi / 2, 0.0}) {
    const Encounter e = encounter(1.6, heading, U, g, INFINITY);
    Eigen::MatrixXcd triplet(3, 1);
    for (int i = 0; i < 3; ++i) triplet(i, 0) = incident_wave_potential(e.wave, x + Vec3((i - 1) * spacing, 0, 0), g, INFINITY);
    const Complex eta = detail::surface_elevation_at_speed(triplet, e.solve_omega, U, spacing, g)(0, 0);
    const Real k = e.wave.wavenumber;
    const Complex expected = std::exp(Complex(0, -k * (x.x() * std::cos(heading) + x.y() * std::sin(heading))));
    EXPECT_NEAR(std::abs((e.conjugated ? std::conj(eta) : eta) - expected), 0.0, (k * spacing) * (k * spacing)) << heading;
  }
}

TEST(ForwardSpeed, ResonanceSpikesAreTheOnePointPeaksMetAtANarrowZeroSpeedResonance) {
  // Bow-quartering seas at 6 m/s, a smooth transfer function with a spike at omega0 1.0 (met at
  // omega_e 1.43), another at 0.65 met far from any pole, and a gentle peak at 1.25 met close to
  // one: only the first is the encounter-frequency method's, with the nearest of the narrow poles
  // (a broad one, half-width above a tenth of its frequency, nearer still, is not a trapped wave).
  const Real g = 9.81, U = 6.0, heading = 0.75 * pi;
  std::vector<Real> omega0;
  for (int k = 0; k <= 20; ++k) omega0.push_back(0.5 + 0.05 * k);
  auto met = [&](Real w) { return encounter(w, heading, U, g, std::numeric_limits<Real>::infinity()).solve_omega; };
  std::vector<Eigen::VectorXcd> value(omega0.size(), Eigen::VectorXcd::Constant(1, Complex(1.0, 0.5)));
  value[10](0) *= 3.0;  // omega0 1.0
  value[3](0) *= 2.5;   // omega0 0.65
  value[15](0) *= 1.3;  // omega0 1.25
  const std::vector<Complex> poles = {{met(1.0) + 0.02, 0.01}, {met(1.0) + 0.005, 0.4}, {met(1.0) + 0.05, 0.01}, {met(1.25), 0.01}};
  const std::vector<ResonanceSpike> spikes = resonance_spikes(omega0, {heading}, U, g, std::numeric_limits<Real>::infinity(), value, poles);
  ASSERT_EQ(spikes.size(), 1u);
  EXPECT_EQ(spikes[0].frequency, 10u);
  EXPECT_EQ(spikes[0].heading, 0u);
  EXPECT_NEAR(spikes[0].encounter_omega, met(1.0), 1e-12);
  EXPECT_NEAR(spikes[0].pole.real(), met(1.0) + 0.02, 1e-12);
  EXPECT_NEAR(spikes[0].pole.imag(), 0.01, 1e-12);
  EXPECT_NEAR(spikes[0].over_neighbours, 3.0, 1e-12);
  // At rest (U = 0) omega_e = omega0: the same spike is far from the poles, none reported.
  EXPECT_TRUE(resonance_spikes(omega0, {heading}, 0.0, g, std::numeric_limits<Real>::infinity(), value, poles).empty());
}
