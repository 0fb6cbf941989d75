#include "seaload/mesh/mesh.hpp"

#include <algorithm>
#include <limits>

namespace seaload {

PanelGeometry panel_geometry(const Mesh& mesh, const Face& f) {
  PanelGeometry g;
  const int n = corner_count(f);
  const Vec3& a = mesh.vertices[f[0]];
  const Vec3& b = mesh.vertices[f[1]];
  const Vec3& c = mesh.vertices[f[2]];
  Vec3 vector_area;
  if (n == 3) {
    vector_area = 0.5 * (b - a).cross(c - a);
    g.centroid = (a + b + c) / 3.0;
  } else {
    const Vec3& d = mesh.vertices[f[3]];
    vector_area = 0.5 * (c - a).cross(d - b);  // exact vector area of any (warped) quad
    // Area centroid of the quad projected on its mean plane: independent of the corner order.
    const Vec3 n = vector_area.normalized();
    const Vec3 mean = (a + b + c + d) / 4.0;
    auto project = [&](const Vec3& p) { return Vec3(p - n * n.dot(p - mean)); };
    const Vec3 pa = project(a), pb = project(b), pc = project(c), pd = project(d);
    const Real a1 = 0.5 * (pb - pa).cross(pc - pa).dot(n);
    const Real a2 = 0.5 * (pc - pa).cross(pd - pa).dot(n);
    g.centroid = std::abs(a1 + a2) > 0 ? Vec3(((pa + pb + pc) * a1 + (pa + pc + pd) * a2) / (3.0 * (a1 + a2))) : mean;
  }
  g.area = vector_area.norm();
  g.normal = g.area > 0 ? Vec3(vector_area / g.area) : Vec3::Zero();
  if (n == 4 && g.area > 0) {
    const Vec3 mean = (a + b + c + mesh.vertices[f[3]]) / 4.0;
    g.warp = std::abs((a - mean).dot(g.normal));
  }
  Real longest = 0, shortest = std::numeric_limits<Real>::max();
  for (int i = 0; i < n; ++i) {
    const Real e = (mesh.vertices[f[(i + 1) % n]] - mesh.vertices[f[i]]).norm();
    longest = std::max(longest, e);
    shortest = std::min(shortest, e);
  }
  g.aspect_ratio = shortest > 0 ? longest / shortest : std::numeric_limits<Real>::infinity();
  return g;
}

std::vector<PanelGeometry> panel_geometries(const Mesh& mesh, const std::vector<Face>& faces) {
  std::vector<PanelGeometry> out;
  out.reserve(faces.size());
  for (const Face& f : faces) out.push_back(panel_geometry(mesh, f));
  return out;
}

BoundingBox bounding_box(const Mesh& mesh) {
  BoundingBox box{Vec3::Constant(std::numeric_limits<Real>::max()), Vec3::Constant(-std::numeric_limits<Real>::max())};
  for (const Face& f : mesh.faces)
    for (int i = 0; i < corner_count(f); ++i) {
      box.min = box.min.cwiseMin(mesh.vertices[f[i]]);
      box.max = box.max.cwiseMax(mesh.vertices[f[i]]);
    }
  return box;
}

}  // namespace seaload
