// Panel mesh of a body's wetted surface (plus an optional interior free-surface lid).
//
// Conventions (docs/architecture.md): x forward, y to port, z up, origin on the mean free surface.
// Panel normals point out of the body into the fluid; vertices are listed counter-clockwise
// seen from the fluid, so the right-hand rule gives that normal (WAMIT GDF order).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

// A flat triangle or quadrilateral: four vertex indices, the fourth -1 for a triangle.
using Face = std::array<int, 4>;
inline bool is_triangle(const Face& f) { return f[3] < 0; }
inline int corner_count(const Face& f) { return is_triangle(f) ? 3 : 4; }

// Symmetry planes of a half or quarter mesh whose mirror images are implied (GDF ISX/ISY).
struct Symmetry {
  bool about_x0 = false;  // ISX: the plane x = 0 is a plane of symmetry, only x >= 0 is stored
  bool about_y0 = false;  // ISY: the plane y = 0 is a plane of symmetry, only y >= 0 is stored
  bool any() const { return about_x0 || about_y0; }
};

struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<Face> faces;      // wetted-surface panels
  std::vector<Face> lid_faces;  // interior free-surface panels (z = 0), for irregular-frequency removal
  Symmetry symmetry;            // implied mirror images (faces hold only the stored part)
};

// Geometry of one flat panel. A warped quad uses its mean plane: normal from the cross product
// of the diagonals, area of the projection on that plane (Hess & Smith 1964).
struct PanelGeometry {
  Vec3 centroid;     // area centroid
  Vec3 normal;       // unit normal into the fluid
  Real area = 0;     // m^2
  Real warp = 0;     // distance of the corners from the mean plane, m (0 for triangles)
  Real aspect_ratio = 1;  // longest edge / shortest edge
};

PanelGeometry panel_geometry(const Mesh& mesh, const Face& face);
std::vector<PanelGeometry> panel_geometries(const Mesh& mesh, const std::vector<Face>& faces);

// Calls visit(p0, p1, p2, weight) for flat triangles whose weighted sum is the panel's surface:
// a triangle itself, or a quad as the mean of its two triangulations (split along either
// diagonal), which keeps integrals over a warped quad independent of its first corner, so a
// mirror-image mesh gives mirror-image integrals. Each triangulation closes a closed mesh, so
// divergence-theorem identities hold exactly.
template <class Visit>
void for_each_surface_triangle(const Mesh& mesh, const Face& f, Visit&& visit) {
  const Vec3 &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
  if (is_triangle(f)) {
    visit(a, b, c, 1.0);
    return;
  }
  const Vec3& d = mesh.vertices[f[3]];
  visit(a, b, c, 0.5);
  visit(a, c, d, 0.5);
  visit(a, b, d, 0.5);
  visit(b, c, d, 0.5);
}

// Axis-aligned bounding box of the wetted panels' vertices.
struct BoundingBox {
  Vec3 min, max;
};
BoundingBox bounding_box(const Mesh& mesh);

}  // namespace seaload
