// Interior free-surface lids from the waterline, for irregular-frequency removal.
#include <cmath>
#include <map>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/mesh/operations.hpp"

namespace seaload {

namespace {

// Waterline loops of a full mesh: edges at z = 0 used by one panel only, chained in the
// direction the panels give them (counter-clockwise seen from above for a body's outer surface).
std::vector<std::vector<int>> waterline_loops(const Mesh& m, Real tol) {
  std::map<std::pair<int, int>, int> uses;  // directed edge -> count, undirected via min/max key
  std::map<std::pair<int, int>, std::pair<int, int>> directed;
  for (const Face& f : m.faces) {
    const int n = corner_count(f);
    for (int k = 0; k < n; ++k) {
      const int a = f[k], b = f[(k + 1) % n];
      const auto key = std::minmax(a, b);
      ++uses[key];
      directed[key] = {a, b};
    }
  }
  std::map<int, int> next;  // waterline vertex -> the next one along the loop
  for (const auto& [key, count] : uses) {
    if (count != 1) continue;
    const auto [a, b] = directed[key];
    if (std::abs(m.vertices[a].z()) > tol || std::abs(m.vertices[b].z()) > tol) continue;
    // Panels run counter-clockwise seen from the fluid; below the waterline the edge a -> b
    // on top of a panel runs clockwise seen from above the body: the loop goes b -> a.
    next[b] = a;
  }
  std::vector<std::vector<int>> loops;
  while (!next.empty()) {
    std::vector<int> loop;
    int v = next.begin()->first;
    while (next.count(v)) {
      loop.push_back(v);
      const int w = next[v];
      next.erase(v);
      v = w;
    }
    if (v != loop.front() || loop.size() < 3) throw InputError("the waterline is not a closed loop: cannot make a lid (use --no-lid)");
    loops.push_back(loop);
  }
  return loops;
}

}  // namespace

void add_waterline_lid(Mesh& m) {
  if (m.symmetry.any()) throw Error("add_waterline_lid: expand the mesh's symmetry first");
  if (!m.lid_faces.empty()) return;
  Real size = 0;
  for (const Vec3& v : m.vertices) size = std::max(size, v.norm());
  const Real tol = 1e-6 * std::max(size, 1.0);
  for (const std::vector<int>& waterline : waterline_loops(m, tol)) {
    const std::vector<int>& loop = waterline;
    const int n = static_cast<int>(loop.size());
    // Area centroid of the polygon and its mean edge length.
    Real area = 0, edge = 0, radius = 0;
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < n; ++k) {
      const Vec3 &a = m.vertices[loop[k]], &b = m.vertices[loop[(k + 1) % n]];
      const Real cross = a.x() * b.y() - b.x() * a.y();
      area += cross / 2;
      c += (a + b) * cross / 6;
      edge += (b - a).norm() / n;
    }
    c /= area;
    c.z() = 0;
    // Rings scaled from the centroid need every waterline edge to face it (a star-shaped waterplane).
    for (int k = 0; k < n; ++k) {
      const Vec3 a = m.vertices[loop[k]] - c, b = m.vertices[loop[(k + 1) % n]] - c;
      if ((a.x() * b.y() - b.x() * a.y()) * area <= 0) {
        std::ostringstream s;
        s << "the waterplane around (" << c.x() << ", " << c.y() << ") is not star-shaped about its centroid: "
          << "cannot make a lid automatically (give lid panels in the mesh, or use --no-lid)";
        throw InputError(s.str());
      }
      radius += a.norm() / n;
    }
    // Rings twice the waterline spacing apart: the lid only carries the extended equation, whose
    // solution is zero; it need not be as fine as the body.
    const int rings = std::max(1, static_cast<int>(std::lround(radius / (2 * edge))));
    // ring[r][k]: vertex of ring r (r = rings is the waterline itself).
    std::vector<std::vector<int>> ring(rings + 1, std::vector<int>(n));
    const int centre = static_cast<int>(m.vertices.size());
    m.vertices.push_back(c);
    for (int r = 1; r <= rings; ++r)
      for (int k = 0; k < n; ++k) {
        if (r == rings) {
          ring[r][k] = loop[k];
          continue;
        }
        ring[r][k] = static_cast<int>(m.vertices.size());
        m.vertices.push_back(c + (m.vertices[loop[k]] - c) * (static_cast<Real>(r) / rings));
      }
    // Normals up: corners counter-clockwise seen from above; the loop runs counter-clockwise when area > 0.
    const bool ccw = area > 0;
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      m.lid_faces.push_back(ccw ? Face{centre, ring[1][k], ring[1][k1], -1} : Face{centre, ring[1][k1], ring[1][k], -1});
      for (int r = 2; r <= rings; ++r)
        m.lid_faces.push_back(ccw ? Face{ring[r - 1][k], ring[r][k], ring[r][k1], ring[r - 1][k1]}
                                  : Face{ring[r - 1][k], ring[r - 1][k1], ring[r][k1], ring[r][k]});
    }
  }
}

}  // namespace seaload
