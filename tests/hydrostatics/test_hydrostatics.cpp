// Hydrostatics against closed forms (hemisphere, spherical cap, submerged sphere, vertical
// cylinder, box) and the error falling as the mesh is refined.
#include <gtest/gtest.h>

#include <functional>

#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/operations.hpp"
#include "mesh_fixtures.hpp"

using namespace seaload;

namespace {

const Real rg = default_water_density * default_gravity;

struct Exact {
  Real volume, zb, awp, i_transverse, i_longitudinal;
};

// Largest relative error of the checked quantities and of the restoring coefficients
// C33, C44, C55 (about the origin), scaled by rho g times the waterplane inertia for C44/C55.
Real worst_error(const Mesh& m, const Exact& e) {
  const Hydrostatics h = compute_hydrostatics(m);
  auto rel = [](Real a, Real b) { return std::abs(a - b) / std::abs(b); };
  Real err = rel(h.volume, e.volume);
  err = std::max(err, rel(h.centre_of_buoyancy.z(), e.zb));
  err = std::max(err, std::abs(h.centre_of_buoyancy.x()) + std::abs(h.centre_of_buoyancy.y()));
  if (e.awp > 0) {
    err = std::max(err, rel(h.waterplane_area, e.awp));
    err = std::max(err, rel(h.waterplane_inertia_transverse, e.i_transverse));
    err = std::max(err, rel(h.waterplane_inertia_longitudinal, e.i_longitudinal));
    err = std::max(err, rel(h.buoyancy_restoring(2, 2), rg * e.awp));
    const Real scale = rg * std::max(e.i_transverse, std::abs(e.volume * e.zb));
    err = std::max(err, std::abs(h.buoyancy_restoring(3, 3) - rg * (e.i_transverse + e.volume * e.zb)) / scale);
    err = std::max(err, std::abs(h.buoyancy_restoring(4, 4) - rg * (e.i_longitudinal + e.volume * e.zb)) / scale);
  }
  return err;
}

void expect_converges(const std::function<Mesh(int)>& make, const Exact& e) {
  const Real coarse = worst_error(make(2000), e), fine = worst_error(make(8000), e);
  EXPECT_LT(fine, 1e-3) << "coarse " << coarse;
  EXPECT_LT(fine, 0.5 * coarse);
}

MeshDensity panels(int n) {
  MeshDensity d;
  d.target_panels = n;
  return d;
}

}  // namespace

TEST(Hydrostatics, FloatingHemisphere) {
  // Radius a: V = 2/3 pi a^3, zB = -3a/8, Awp = pi a^2, I = pi a^4 / 4 (so C44 = 0 about the centre).
  const Real a = 2.0;
  SphereParameters p;
  p.radius = a;
  expect_converges([&](int n) { return generate_sphere(p, panels(n)); },
                   {2 * pi * a * a * a / 3, -3 * a / 8, pi * a * a, pi * std::pow(a, 4) / 4, pi * std::pow(a, 4) / 4});
}

TEST(Hydrostatics, SphericalCapAtAnyDraft) {
  // Centre 0.4 R above the waterline: immersed cap of height h = 0.6 R, V = pi h^2 (3R - h) / 3,
  // centroid 3 (2R - h)^2 / (4 (3R - h)) below the sphere's centre, Awp = pi h (2R - h).
  const Real R = 1.0, h = 0.6;
  SphereParameters p;
  p.centre_z = R - h;
  const Real rw2 = h * (2 * R - h);
  expect_converges([&](int n) { return generate_sphere(p, panels(n)); },
                   {pi * h * h * (3 * R - h) / 3, (R - h) - 3 * std::pow(2 * R - h, 2) / (4 * (3 * R - h)), pi * rw2,
                    pi * rw2 * rw2 / 4, pi * rw2 * rw2 / 4});
}

TEST(Hydrostatics, SubmergedSphereHasNoWaterplane) {
  SphereParameters p;
  p.centre_z = -3.0;
  const Mesh m = generate_sphere(p, panels(8000));
  const Hydrostatics h = compute_hydrostatics(m);
  EXPECT_NEAR(h.volume / (4 * pi / 3), 1.0, 2e-3);
  EXPECT_NEAR(h.centre_of_buoyancy.z(), -3.0, 1e-12);  // the mesh is symmetric about its equator
  EXPECT_NEAR(h.waterplane_area, 0.0, 1e-9);
  EXPECT_NEAR(h.buoyancy_restoring(2, 2), 0.0, 1e-6);
  // Restoring in roll and pitch is rho g V zB alone.
  EXPECT_NEAR(h.buoyancy_restoring(3, 3), rg * h.volume * -3.0, 1e-6 * rg);
}

TEST(Hydrostatics, VerticalCylinder) {
  const Real a = 1.0, T = 2.0;
  CylinderParameters p;
  p.radius = a;
  p.draft = T;
  expect_converges([&](int n) { return generate_cylinder(p, panels(n)); },
                   {pi * a * a * T, -T / 2, pi * a * a, pi * std::pow(a, 4) / 4, pi * std::pow(a, 4) / 4});
}

TEST(Hydrostatics, BoxIsExactAndRestoringMatrixFollowsTheReferencePoint) {
  const Mesh m = test::box_mesh(4, 2, 1, 0.5);
  HydrostaticsOptions o;
  o.reference_point = Vec3(1.0, 0.5, -0.2);
  const Hydrostatics h = compute_hydrostatics(m, o);
  const Real V = 8, A = 8, It = 4.0 * 8 / 12, Il = 2.0 * 64 / 12;  // L B^3/12, B L^3/12
  EXPECT_NEAR(h.volume, V, 1e-12);
  EXPECT_NEAR(h.centre_of_buoyancy.z(), -0.5, 1e-12);
  EXPECT_NEAR(h.waterplane_area, A, 1e-12);
  EXPECT_NEAR(h.waterplane_inertia_transverse, It, 1e-12);
  EXPECT_NEAR(h.waterplane_inertia_longitudinal, Il, 1e-12);
  EXPECT_NEAR(h.bm_transverse, It / V, 1e-12);
  const Mat6& C = h.buoyancy_restoring;
  const Real x = 1.0, y = 0.5, z = -0.2;
  EXPECT_NEAR(C(2, 2), rg * A, 1e-6);
  EXPECT_NEAR(C(2, 3), rg * (0 - y * A), 1e-6);                   // rho g Int (y - yr) dA
  EXPECT_NEAR(C(2, 4), -rg * (0 - x * A), 1e-6);                  // -rho g Int (x - xr) dA
  EXPECT_NEAR(C(3, 3), rg * (It + A * y * y + V * (-0.5 - z)), 1e-6);
  EXPECT_NEAR(C(4, 4), rg * (Il + A * x * x + V * (-0.5 - z)), 1e-6);
  EXPECT_NEAR(C(3, 4), -rg * (A * x * y), 1e-6);                  // -rho g Int (x - xr)(y - yr) dA
  EXPECT_NEAR(C(3, 5), -rg * V * (0 - x), 1e-6);
  EXPECT_NEAR(C(4, 5), -rg * V * (0 - y), 1e-6);
  EXPECT_EQ(C(3, 2), C(2, 3));
  EXPECT_EQ(C(5, 3), 0.0);
}

TEST(Hydrostatics, ThreeVolumeEstimatesAgreeOnClosedMeshes) {
  SwathParameters s;
  MeshDensity d;
  d.target_panels = 1200;
  const Mesh swath = generate_swath(s, d).mesh;
  CylinderParameters c;
  const Mesh cyl = generate_cylinder(c, d);
  SphereParameters sp;
  sp.centre_z = -2;
  const Mesh sphere = generate_sphere(sp, d);
  for (const Mesh* m : {&swath, &cyl, &sphere}) {
    const Vec3 v = compute_hydrostatics(*m).volume_estimates;
    EXPECT_NEAR(v.x() / v.z(), 1.0, 1e-6);
    EXPECT_NEAR(v.y() / v.z(), 1.0, 1e-6);
  }
}

TEST(Hydrostatics, HalfMeshGivesTheFullBodysValues) {
  CylinderParameters c;
  MeshDensity d;
  d.target_panels = 1000;
  const Mesh full = generate_cylinder(c, d);
  const Mesh quarter = keep_symmetric_part(full, {true, true});
  const Hydrostatics a = compute_hydrostatics(full), b = compute_hydrostatics(quarter);
  EXPECT_NEAR(a.volume, b.volume, 1e-12);
  EXPECT_NEAR((a.buoyancy_restoring - b.buoyancy_restoring).norm(), 0.0, 1e-6);
}
