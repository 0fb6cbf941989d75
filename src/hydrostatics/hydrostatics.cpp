#include "seaload/hydrostatics/hydrostatics.hpp"

#include "seaload/core/errors.hpp"
#include "seaload/mesh/operations.hpp"

namespace seaload {

namespace {

// Integral of x_i x_j over a flat triangle with corners p[0..2] and area A:
// A/12 (sum_k p_k,i p_k,j + (sum_k p_k,i)(sum_k p_k,j)) (exact for quadratic integrands).
Real second_moment(const Vec3 p[3], Real area, int i, int j) {
  Real sum = 0;
  for (int k = 0; k < 3; ++k) sum += p[k][i] * p[k][j];
  const Real si = p[0][i] + p[1][i] + p[2][i], sj = p[0][j] + p[1][j] + p[2][j];
  return area / 12.0 * (sum + si * sj);
}

}  // namespace

Hydrostatics compute_hydrostatics(const Mesh& input, const HydrostaticsOptions& o) {
  const Mesh mesh = input.symmetry.any() ? expand_symmetry(input) : input;
  Hydrostatics h;
  h.reference_point = o.reference_point;
  h.water.density = o.water.density;
  h.water.gravity = o.water.gravity;
  // Surface integrals over the wetted surface S (normal n into the fluid). With the waterplane
  // closing S, Gauss gives V = Int x n_x = Int y n_y = Int z n_z, V x_B = Int x^2/2 n_x, ..., and
  // for any f(x, y): Int_wp f dA = -Int_S f n_z dS.
  Vec3 vol = Vec3::Zero(), moment = Vec3::Zero();
  Real awp = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (const Face& f : mesh.faces)
    for_each_surface_triangle(mesh, f, [&](const Vec3& p0, const Vec3& p1, const Vec3& p2, Real w) {
      const Vec3 p[3] = {p0, p1, p2};
      const Vec3 vector_area = 0.5 * (p1 - p0).cross(p2 - p0);
      const Real area = vector_area.norm();
      if (area == 0) return;
      const Vec3 n = vector_area / area;
      const Vec3 c = (p0 + p1 + p2) / 3.0;
      const Real wa = w * area;
      h.wetted_area += wa;
      for (int a = 0; a < 3; ++a) {
        vol[a] += n[a] * wa * c[a];
        moment[a] += 0.5 * n[a] * w * second_moment(p, area, a, a);
      }
      awp -= n.z() * wa;
      sx -= n.z() * wa * c.x();
      sy -= n.z() * wa * c.y();
      sxx -= n.z() * w * second_moment(p, area, 0, 0);
      syy -= n.z() * w * second_moment(p, area, 1, 1);
      sxy -= n.z() * w * second_moment(p, area, 0, 1);
    });
  h.volume_estimates = vol;
  h.volume = vol.mean();
  if (!(h.volume > 0)) throw InputError("the mesh encloses no volume below the waterline (check its normals)");
  for (int a = 0; a < 3; ++a) h.centre_of_buoyancy[a] = moment[a] / vol[a];
  h.waterplane_area = awp;
  const Real rg = o.water.density * o.water.gravity;
  const Vec3 r = o.reference_point;
  if (awp > 0) {
    h.waterplane_centroid = {sx / awp, sy / awp};
    const Real xf = sx / awp, yf = sy / awp;
    h.waterplane_inertia_transverse = syy - awp * yf * yf;
    h.waterplane_inertia_longitudinal = sxx - awp * xf * xf;
    h.waterplane_product = sxy - awp * xf * yf;
  }
  h.bm_transverse = h.waterplane_inertia_transverse / h.volume;
  h.bm_longitudinal = h.waterplane_inertia_longitudinal / h.volume;
  // Waterplane moments about the reference point's x and y.
  const Real wx = sx - awp * r.x(), wy = sy - awp * r.y();
  const Real wxx = sxx - 2 * r.x() * sx + r.x() * r.x() * awp;
  const Real wyy = syy - 2 * r.y() * sy + r.y() * r.y() * awp;
  const Real wxy = sxy - r.x() * sy - r.y() * sx + r.x() * r.y() * awp;
  const Vec3 b = h.centre_of_buoyancy - r;
  Mat6& C = h.buoyancy_restoring;
  C(2, 2) = rg * awp;
  C(2, 3) = C(3, 2) = rg * wy;
  C(2, 4) = C(4, 2) = -rg * wx;
  C(3, 3) = rg * (wyy + h.volume * b.z());
  C(3, 4) = C(4, 3) = -rg * wxy;
  C(4, 4) = rg * (wxx + h.volume * b.z());
  C(3, 5) = -rg * h.volume * b.x();
  C(4, 5) = -rg * h.volume * b.y();
  return h;
}

}  // namespace seaload
