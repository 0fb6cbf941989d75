// Motions of free-floating bodies from the panel solver's database: the long-wave limits (heave
// follows the wave, pitch and roll follow the wave slope, no relative motion), and the heave
// resonance of a hemisphere against Hulme's (1982) added mass and damping.
#include <gtest/gtest.h>

#include "response/response_fixtures.hpp"
#include "mesh_fixtures.hpp"
#include "wave_solutions.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "seaload/bem/solver.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/motions.hpp"
#include "seaload/response/named_responses.hpp"

using namespace seaload;
using test::rigid;
using test::solve_database;

namespace {

// A freely floating body in equilibrium: mass rho V, CoG above the centre of buoyancy by `rise`.
MotionModel free_floating(const Mesh& mesh, Real rise, const Vec3& radii, MassProperties* out = nullptr) {
  const Hydrostatics h = compute_hydrostatics(mesh);
  MassProperties m;
  m.mass = h.water.density * h.volume;
  m.centre_of_gravity = h.centre_of_buoyancy + Vec3(0, 0, rise);
  m.inertia_about_cog = inertia_from_radii_of_gyration(m.mass, radii);
  if (out) *out = m;
  const Stability s = compute_stability(h, m);
  return rigid(s.mass_matrix, s.restoring);
}

}  // namespace

TEST(Motions, LongWavesCarryTheBodyWithTheWave) {
  // A 4 x 2 x 1 m box, CoG 0.1 m above its centre of buoyancy (GM > 0 both ways), at kL = 0.008:
  // heave -> the wave elevation, pitch -> minus the slope along x, roll -> the slope along y. (The
  // roll limit needs the Froude-Krylov moments integrated over each panel: with the incident wave
  // taken at the centroids it was 2 % off here, h^2 / (12 T GM), whatever the frequency.)
  BoxParameters p;
  p.length = 4;
  p.beam = 2;
  p.draft = 1;
  MeshDensity d;
  d.target_panels = 300;
  const Mesh box = generate_box(p, d);
  const Real w = std::sqrt(0.002 * default_gravity);  // k = 0.002 /m
  const HydroDatabase db = solve_database(box, {w}, {180, 90, 135}, Vec3::Zero());
  const MotionModel model = free_floating(box, 0.1, {0.7, 1.2, 1.3});
  const MotionRaos r = solve_motions(db, model);
  const Real k = w * w / default_gravity;
  for (int h = 0; h < 3; ++h) {
    const Real b = db.wave_direction[h];
    const Complex slope_x(0, -k * std::cos(b)), slope_y(0, -k * std::sin(b));  // d eta/dx, d eta/dy at the origin
    EXPECT_NEAR(std::abs(r.motion[0](h, 2) - 1.0), 0, 0.005) << "heave, heading " << h;
    if (std::abs(slope_x) > 1e-9) {
      EXPECT_NEAR(std::abs(r.motion[0](h, 4) / -slope_x - 1.0), 0, 0.01) << "pitch";
    }
    if (std::abs(slope_y) > 1e-9) {
      EXPECT_NEAR(std::abs(r.motion[0](h, 3) / slope_y - 1.0), 0, 0.01) << "roll";
    }
    // Every point rides with the wave: the relative motion is a small fraction of the amplitude.
    for (const Vec3& at : {Vec3(2, 1, 0), Vec3(-2, -1, 0.5)})
      EXPECT_LT(std::abs(relative_vertical_motion(r, 0, at, default_gravity, INFINITY)[h]), 0.01);
  }
}

TEST(Motions, HemisphereHeavesMostWhereHydrostaticsAndAddedMassPredict) {
  // Hulme (1982): a33, b33 and the Haskind exciting force of a floating hemisphere (a = 1). The
  // undamped natural frequency solves omega^2 (M + A33(omega)) = rho g pi a^2; there the heave is
  // 90 degrees behind the force and |xi3| = |X3| / (omega B33).
  std::ifstream in(std::string(SEALOAD_TEST_DATA) + "/hulme1982_hemisphere_heave.csv");
  std::vector<Real> ka, a33, b33, x3;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 'k') continue;
    std::stringstream s(line);
    std::vector<std::string> c;
    for (std::string v; std::getline(s, v, ',');) c.push_back(v);
    if (c.size() < 6 || c[5].empty()) continue;
    ka.push_back(std::stod(c[0]));
    a33.push_back(std::stod(c[1]));
    b33.push_back(std::stod(c[2]));
    x3.push_back(std::stod(c[5]));
  }
  auto at = [&](const std::vector<Real>& v, Real k) {
    size_t i = 1;
    while (ka[i] < k) ++i;
    return v[i - 1] + (v[i] - v[i - 1]) * (k - ka[i - 1]) / (ka[i] - ka[i - 1]);
  };
  // M = rho 2/3 pi, C = rho g pi: omega^2 a / g = 1.5 / (1 + a33).
  const Real kn = find_root([&](Real k) { return k * (1 + at(a33, k)) - 1.5; }, 0.5, 2.0);
  const Real g = default_gravity, wn = std::sqrt(kn * g), rho = default_water_density, scale = rho * 2 * pi / 3;
  const Real expected_peak = rho * g * at(x3, kn) / (wn * at(b33, kn) * scale * wn);

  SphereParameters p;
  MeshDensity d;
  d.target_panels = 1000;
  const Mesh hemisphere = generate_sphere(p, d);
  std::vector<Real> omega;
  for (Real f = 0.9; f <= 1.1001; f += 0.05) omega.push_back(wn * f);
  const HydroDatabase db = solve_database(hemisphere, omega, {180}, Vec3::Zero());
  const MotionModel model = free_floating(hemisphere, 0.0, {0.6, 0.6, 0.6});
  const Real computed_wn = natural_frequency(db, model, 2);
  EXPECT_NEAR(computed_wn / wn, 1.0, 0.005);
  const MotionRaos r = solve_motions(db, model);
  // Phase of heave relative to the exciting force: -90 degrees at omega_n (index 2), crossing there.
  auto lag = [&](size_t f) { return std::arg(r.motion[f](0, 2) / db.excitation(f)(0, 2)); };
  EXPECT_NEAR(lag(2), -pi / 2, 0.02);
  EXPECT_GT(lag(1), -pi / 2);
  EXPECT_LT(lag(3), -pi / 2);
  EXPECT_NEAR(std::abs(r.motion[2](0, 2)) / expected_peak, 1.0, 0.02);
}

TEST(Motions, CriticalDampingAndBadMatrices) {
  SphereParameters p;
  MeshDensity d;
  d.target_panels = 300;
  const Mesh hemisphere = generate_sphere(p, d);
  const HydroDatabase db = solve_database(hemisphere, {2.5, 3.0, 3.5}, {180}, Vec3::Zero());
  MotionModel model = free_floating(hemisphere, 0.0, {0.6, 0.6, 0.6});
  const Real wn = natural_frequency(db, model, 2), bc = critical_damping(db, model, 2);
  // 2 sqrt(C (M + A)) = 2 C / omega_n at the natural frequency.
  EXPECT_NEAR(bc, 2 * model.stiffness(2, 2) / wn, 1e-6 * bc);
  EXPECT_THROW(natural_frequency(db, model, 0), NumericalError);  // no surge restoring
  model.mass = Eigen::MatrixXd::Identity(5, 5);
  EXPECT_THROW(solve_motions(db, model), InputError);
}

TEST(DisturbedRelativeMotion, ARestrainedCylindersSurfaceIsMcCamyAndFuchss) {
  // A vertical cylinder on the sea bed (radius a = 1, depth 3, the wall alone), held still: its
  // points' disturbed relative motion is the total elevation of the incident and scattered waves,
  // sum eps_m (-i)^m [J_m(kr) - J_m'(ka) / H_m'(ka) H_m(kr)] cos(m theta), H = J - i Y
  // (e^{+i omega t}; McCamy & Fuchs 1954), here at r = 2a; the incident-only relative motion is
  // e^{-ik x} alone.
  BemOptions o;
  o.headings_rad = {0.0};
  o.water.depth = 3.0;
  const BemSolver solver(test::bottom_mounted_cylinder_wall(3.0, 900), o);
  const Real ka = 1.0, w = std::sqrt(default_gravity * ka * std::tanh(ka * 3.0));
  const HydroDatabase db = solve_database(solver, {w});
  const MotionRaos held = solve_motions(db, rigid(1e3 * Eigen::MatrixXd::Identity(6, 6), 1e15 * Eigen::MatrixXd::Identity(6, 6)));
  ResponseRequests requests;
  const std::vector<Real> theta = {0.0, pi / 2, pi, 0.75 * pi};
  for (size_t k = 0; k < theta.size(); ++k) {
    ResponsePoint point{"p" + std::to_string(k), Vec3(2 * std::cos(theta[k]), 2 * std::sin(theta[k]), 0.5), {"relative_motion", "disturbed_relative_motion"}, {}, std::nullopt};
    point.disturbed = disturbed_surface(solver, db, point.position);
    requests.points.push_back(point);
  }
  const std::vector<MassItem> none;
  MotionModel model = rigid(1e3 * Eigen::MatrixXd::Identity(6, 6), 1e15 * Eigen::MatrixXd::Identity(6, 6));
  ResponseSet set(db, model, none, requests);
  const std::vector<NamedResponse> all = set.evaluate(held);
  for (size_t k = 0; k < theta.size(); ++k) {
    const Complex total = test::mccamy_fuchs_elevation(ka, 2 * ka, theta[k], false);
    auto value = [&](const std::string& name) {
      for (const NamedResponse& r : all)
        if (r.name == name) return r.value[0][0];
      ADD_FAILURE() << "no response " << name;
      return Complex(0);
    };
    const Complex disturbed = value("p" + std::to_string(k) + "_disturbed_relative_motion");
    EXPECT_NEAR(std::abs(disturbed - total), 0.0, 0.01 * std::abs(total)) << "theta " << theta[k] << ": " << disturbed << " against " << total;
    const Complex incident = value("p" + std::to_string(k) + "_relative_motion");
    EXPECT_NEAR(std::abs(incident - std::exp(Complex(0, -ka * 2 * std::cos(theta[k])))), 0.0, 1e-6);
  }
  // At speed it needs motions from an encounter-frequency grid prepared with the point: not given
  // otherwise, and refused when asked for by name.
  MotionRaos moving = held;
  moving.speed = 1.0;
  for (const NamedResponse& r : set.evaluate(moving)) EXPECT_EQ(r.name.find("disturbed"), std::string::npos) << r.name;
  EXPECT_THROW(set.evaluate(moving, {"p0_disturbed_relative_motion"}), InputError);
}
