// Dry modes at points of the wetted surface: each point moves with the nearest beam or shell
// element (calculix.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/structure/calculix.hpp"

namespace seaload {

namespace {

// Where a point lies against the structure: the element's nodes and their weights at the nearest
// point of it, and that point.
struct Attachment {
  std::vector<std::pair<size_t, Real>> weights;  // deck node, interpolation weight
  Vec3 at = Vec3::Zero();
  Real distance = std::numeric_limits<Real>::infinity();
  bool beam = false;
};

// Whether the point's orthogonal projection onto the triangle's plane falls inside it (a point
// alongside the element, not beyond its edge).
bool projects_inside(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const Real area2 = n.squaredNorm();
  if (!(area2 > 0)) return false;
  const Vec3 q = p - (p - a).dot(n) / area2 * n;
  const Real wa = (b - q).cross(c - q).dot(n) / area2, wb = (c - q).cross(a - q).dot(n) / area2;
  const Real tolerance = 1e-9;
  return wa >= -tolerance && wb >= -tolerance && 1 - wa - wb >= -tolerance;
}

// Nearest point of triangle abc to p, as barycentric weights (Ericson, Real-Time Collision
// Detection, 2005, section 5.1.5).
Vec3 nearest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const Real d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vec3 bp = p - b;
  const Real d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const Real vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const Real v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const Vec3 cp = p - c;
  const Real d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const Real vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const Real w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const Real va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const Real w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const Real denominator = 1 / (va + vb + vc), v = vb * denominator, w = vc * denominator;
  return {1 - v - w, v, w};
}

// The nearest of all, and the nearest of the elements the point lies alongside.
struct Candidates {
  Attachment nearest, alongside;
  void consider(const Vec3& p, const Vec3& at, const std::vector<std::pair<size_t, Real>>& weights, bool beam, bool inside) {
    const Real d = (p - at).norm();
    if (d < nearest.distance) nearest = {weights, at, d, beam};
    if (inside && d < alongside.distance) alongside = {weights, at, d, beam};
  }
};

// A point moves with the nearest element it lies alongside (its foot inside the element, not
// clamped to an end or a free edge) when that is within `max_distance`, else with the nearest: so
// a hull panel beyond a strut's end follows the hull's beam, not the strut's edge.
Attachment attach(const DryModes& s, const Vec3& p, Real max_distance) {
  Candidates best;
  const auto& x = s.node_position;
  for (const StructuralElement& e : s.elements) {
    if (e.kind == StructuralElementKind::beam) {
      // Piecewise linear along the beam's nodes, ordered along its axis.
      std::vector<size_t> nodes = e.nodes;
      const Vec3 a = x[nodes.front()], axis = x[nodes.back()] - a;
      std::sort(nodes.begin(), nodes.end(), [&](size_t i, size_t j) { return (x[i] - a).dot(axis) < (x[j] - a).dot(axis); });
      for (size_t k = 0; k + 1 < nodes.size(); ++k) {
        const Vec3 u = x[nodes[k]], v = x[nodes[k + 1]];
        const Real raw = (p - u).dot(v - u) / std::max((v - u).squaredNorm(), 1e-300), t = std::clamp(raw, 0.0, 1.0);
        best.consider(p, u + t * (v - u), {{nodes[k], 1 - t}, {nodes[k + 1], t}}, true, raw >= -1e-9 && raw <= 1 + 1e-9);
      }
    } else if (e.kind == StructuralElementKind::shell) {
      // Over the corner nodes, a quadrilateral as two triangles.
      const size_t corners = e.nodes.size() == 3 || e.nodes.size() == 6 ? 3 : 4;
      for (size_t t = 0; t + 2 < corners; ++t) {
        const size_t i = e.nodes[0], j = e.nodes[t + 1], k = e.nodes[t + 2];
        const Vec3 w = nearest_on_triangle(p, x[i], x[j], x[k]);
        best.consider(p, w[0] * x[i] + w[1] * x[j] + w[2] * x[k], {{i, w[0]}, {j, w[1]}, {k, w[2]}}, false, projects_inside(p, x[i], x[j], x[k]));
      }
    }
  }
  return best.alongside.distance <= max_distance ? best.alongside : best.nearest;
}

}  // namespace

std::vector<Vec3> mode_displacement_at(const DryModes& s, size_t mode, const std::vector<Vec3>& points, Real max_distance) {
  if (mode >= s.modes.size()) throw InputError("mode " + std::to_string(mode + 1) + " was not computed (" + std::to_string(s.modes.size()) + " modes)");
  const DryMode& m = s.modes[mode];
  std::vector<Vec3> out;
  out.reserve(points.size());
  for (const Vec3& p : points) {
    const Attachment a = attach(s, p, max_distance);
    if (!(a.distance <= max_distance)) {
      std::ostringstream msg;
      msg << "the point (" << p.x() << ", " << p.y() << ", " << p.z() << ") is "
          << (std::isinf(a.distance) ? std::string("not near any beam or shell element (the model has none)")
                                     : std::to_string(a.distance) + " m from the nearest beam or shell element")
          << ", farther than " << max_distance << " m: the structural model does not cover the wetted surface there";
      throw InputError(msg.str());
    }
    Vec3 u = Vec3::Zero(), theta = Vec3::Zero();
    for (const auto& [n, w] : a.weights) u += w * m.translation[n], theta += w * m.rotation[n];
    out.push_back(a.beam ? Vec3(u + theta.cross(p - a.at)) : u);
  }
  return out;
}

}  // namespace seaload
