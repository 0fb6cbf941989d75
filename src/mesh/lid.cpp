// Interior free-surface lids from the waterline, for irregular-frequency removal.
#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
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
  for (const std::vector<int>& loop : waterline_loops(m, tol)) {
    const int n = static_cast<int>(loop.size());
    // Area centroid of the polygon and its mean edge length.
    Real area = 0, edge = 0;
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
    // The core: a segment along the waterplane's long axis (principal axis of its second
    // moments), shortened by the half-width at each end; a point for a round waterplane. Each
    // waterline vertex is joined to its projection on the core by rings, so an elongated strut
    // gets strips across its width instead of slivers to its centre.
    Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d d = (m.vertices[loop[k]] - c).head<2>();
      second += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> axes(second);
    const Eigen::Vector2d along = axes.eigenvectors().col(1);
    Real lo = 0, hi = 0, half_width = 0;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d d = (m.vertices[loop[k]] - c).head<2>();
      lo = std::min(lo, d.dot(along));
      hi = std::max(hi, d.dot(along));
      half_width = std::max(half_width, std::abs(d.x() * along.y() - d.y() * along.x()));
    }
    const Real core_lo = std::min(0.0, lo + half_width), core_hi = std::max(0.0, hi - half_width);
    auto core_point = [&](const Vec3& w) {
      const Real t = std::clamp((w - c).head<2>().dot(along), core_lo, core_hi);
      return Vec3(c.x() + t * along.x(), c.y() + t * along.y(), 0.0);
    };
    // Rings twice the waterline spacing apart: the lid only carries the extended equation, whose
    // solution is zero; it need not be as fine as the body.
    const int rings = std::max(1, static_cast<int>(std::lround(half_width / (2 * edge))));
    // ring[r][k]: vertex of ring r (r = 0 the core point, r = rings the waterline itself).
    std::vector<std::vector<int>> ring(rings + 1, std::vector<int>(n));
    std::vector<Vec3> core(n);
    for (int k = 0; k < n; ++k) core[k] = core_point(m.vertices[loop[k]]);
    for (int r = 0; r <= rings; ++r)
      for (int k = 0; k < n; ++k) {
        if (r == rings) {
          ring[r][k] = loop[k];
          continue;
        }
        // Neighbouring waterline points with the same core point share its vertex.
        if (r == 0 && k > 0 && (core[k] - core[k - 1]).norm() < tol) {
          ring[0][k] = ring[0][k - 1];
          continue;
        }
        ring[r][k] = static_cast<int>(m.vertices.size());
        m.vertices.push_back(core[k] + (m.vertices[loop[k]] - core[k]) * (static_cast<Real>(r) / rings));
      }
    if ((core[0] - core[n - 1]).norm() < tol) ring[0][0] = ring[0][n - 1];
    // Normals up: corners counter-clockwise seen from above; the loop runs counter-clockwise when area > 0.
    const bool ccw = area > 0;
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      for (int r = 1; r <= rings; ++r) {
        Face f = ccw ? Face{ring[r - 1][k], ring[r][k], ring[r][k1], ring[r - 1][k1]}
                     : Face{ring[r - 1][k], ring[r - 1][k1], ring[r][k1], ring[r][k]};
        if (r == 1 && ring[0][k] == ring[0][k1]) f = ccw ? Face{ring[0][k], ring[1][k], ring[1][k1], -1} : Face{ring[0][k], ring[1][k1], ring[1][k], -1};
        // Every panel must face up: otherwise the waterplane is not convex enough for this construction.
        const Vec3 &p0 = m.vertices[f[0]], &p1 = m.vertices[f[1]], &p2 = m.vertices[f[2]];
        const Vec3 &p3 = is_triangle(f) ? p0 : m.vertices[f[3]];
        const Real up = is_triangle(f) ? (p1 - p0).cross(p2 - p0).z() : (p2 - p0).cross(p3 - p1).z();
        if (!(up > 0)) {
          std::ostringstream s;
          s << "the waterplane around (" << c.x() << ", " << c.y() << ") is not convex enough to make a lid automatically "
            << "(give lid panels in the mesh, or use --no-lid)";
          throw InputError(s.str());
        }
        m.lid_faces.push_back(f);
      }
    }
  }
}

}  // namespace seaload
