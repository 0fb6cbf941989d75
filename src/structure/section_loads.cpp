// The loads each mode carries across a plane through the structure's shells (calculix.hpp).
#include <array>
#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/structure/calculix.hpp"

namespace seaload {

namespace {

// sigma n for the stress in Voigt order (sxx, syy, szz, txy, tyz, tzx).
Vec3 traction(const Vec6& s, const Vec3& n) {
  return {s[0] * n.x() + s[3] * n.y() + s[5] * n.z(), s[3] * n.x() + s[1] * n.y() + s[4] * n.z(), s[5] * n.x() + s[4] * n.y() + s[2] * n.z()};
}

// A shell node's stress resultants per unit length: N = Int sigma dzeta and M = Int zeta sigma dzeta
// through the thickness, from the linear fit sigma = a + b zeta over its brick nodes (zeta along the
// element's normal from the node); false when the node has fewer than two through the thickness.
bool resultants(const DryModes& s, const DryMode& mode, const std::vector<size_t>& bricks, const Vec3& x, const Vec3& normal, Vec6& n_out,
                Vec6& m_out) {
  if (bricks.size() < 2) return false;
  Eigen::MatrixXd a(bricks.size(), 2);
  Eigen::MatrixXd b(bricks.size(), 6);
  Real lo = 0, hi = 0;
  for (size_t i = 0; i < bricks.size(); ++i) {
    const Real zeta = (s.result_position[bricks[i]] - x).dot(normal);
    lo = std::min(lo, zeta), hi = std::max(hi, zeta);
    a.row(static_cast<long>(i)) << 1, zeta;
    b.row(static_cast<long>(i)) = mode.stress[bricks[i]].transpose();
  }
  const Real t = hi - lo;
  if (!(t > 0)) return false;
  const Eigen::MatrixXd fit = a.colPivHouseholderQr().solve(b);  // 2 x 6: a, b
  // Centred on the mid-surface zeta_m = (lo + hi) / 2: sigma = (a + b zeta_m) + b (zeta - zeta_m).
  const Real mid = (lo + hi) / 2;
  n_out = t * (fit.row(0) + mid * fit.row(1)).transpose();
  m_out = t * t * t / 12 * fit.row(1).transpose();
  return true;
}

Vec3 element_normal(const DryModes& s, const StructuralElement& e, size_t corners) {
  Vec3 normal = Vec3::Zero();
  for (size_t k = 0; k < corners; ++k) normal += s.node_position[e.nodes[k]].cross(s.node_position[e.nodes[(k + 1) % corners]]);
  return normal.normalized();
}

}  // namespace

std::vector<Vec6> modal_section_loads(const DryModes& s, const HalfSpace& plane, const std::vector<HalfSpace>& bounds, const Vec3& moment_point) {
  const Vec3 n = plane.normal.normalized();
  auto side = [&](const Vec3& x) { return (x - plane.point).dot(n); };
  std::vector<Vec6> out(s.modes.size(), Vec6::Zero());
  int crossed = 0;
  for (const StructuralElement& e : s.elements) {
    if (e.kind == StructuralElementKind::beam) {
      const Vec3 &a = s.node_position[e.nodes.front()], &b = s.node_position[e.nodes.back()];
      if ((side(a) < 0) != (side(b) < 0) && inside_all(bounds, a + side(a) / (side(a) - side(b)) * (b - a)))
        throw InputError("the cut crosses beam element " + std::to_string(e.id) +
                         " of the structural model: a beam's section loads are not taken from ccx yet (give the cut's modal_loads)");
      continue;
    }
    if (e.kind != StructuralElementKind::shell || e.result_nodes.empty()) continue;
    const size_t corners = e.nodes.size() == 3 || e.nodes.size() == 6 ? 3 : 4;
    // Where the plane crosses the element's edges (a corner on it counts on the positive side, so
    // a section along an edge is taken once, from the element behind it).
    std::vector<std::pair<Vec3, std::array<std::pair<size_t, Real>, 2>>> ends;
    for (size_t i = 0; i < corners; ++i) {
      const size_t j = (i + 1) % corners;
      const Real si = side(s.node_position[e.nodes[i]]), sj = side(s.node_position[e.nodes[j]]);
      if ((si < 0) == (sj < 0)) continue;
      const Real t = si / (si - sj);
      ends.push_back({(1 - t) * s.node_position[e.nodes[i]] + t * s.node_position[e.nodes[j]], {{{i, 1 - t}, {j, t}}}});
    }
    if (ends.size() != 2 || !inside_all(bounds, 0.5 * (ends[0].first + ends[1].first))) continue;
    const Vec3 normal = element_normal(s, e, corners), along = ends[1].first - ends[0].first;
    const Real length = along.norm();
    if (!(length > 0)) continue;
    // Across the thickness within the plane: d = n x e; the plane meets the shell at cos = d . normal.
    const Vec3 d = n.cross(along / length);
    const Real cosine = d.dot(normal);
    if (std::abs(cosine) < 0.1) continue;  // the plane runs along the shell, not through it
    ++crossed;
    for (size_t m = 0; m < s.modes.size(); ++m) {
      const DryMode& mode = s.modes[m];
      // Resultants at the two ends, linear along the edges; along the section by Simpson's rule.
      std::array<Vec6, 2> membrane, bending;
      bool ok = true;
      for (size_t k = 0; k < 2 && ok; ++k) {
        membrane[k].setZero(), bending[k].setZero();
        for (const auto& [corner, w] : ends[k].second) {
          Vec6 nk, mk;
          ok = ok && resultants(s, mode, e.result_nodes[corner], s.node_position[e.nodes[corner]], normal, nk, mk);
          membrane[k] += w * nk, bending[k] += w * mk;
        }
      }
      if (!ok) continue;
      Vec6 total = Vec6::Zero();
      const Real weights[3] = {1.0 / 6, 4.0 / 6, 1.0 / 6};
      for (int q = 0; q < 3; ++q) {
        const Real u = 0.5 * q;
        const Vec6 nq = (1 - u) * membrane[0] + u * membrane[1], mq = (1 - u) * bending[0] + u * bending[1];
        const Vec3 x = (1 - u) * ends[0].first + u * ends[1].first;
        // On the part (the normal's side), from the rest: traction -sigma n over dA = dl dzeta / |cos|,
        // at x + zeta d / cos across the thickness.
        const Vec3 force = -traction(nq, n), couple = -(d / cosine).cross(traction(mq, n));
        total.head<3>() += weights[q] * length / std::abs(cosine) * force;
        total.tail<3>() += weights[q] * length / std::abs(cosine) * ((x - moment_point).cross(force) + couple);
      }
      out[m] += total;
    }
  }
  if (crossed == 0) throw InputError("the cut crosses none of the structural model's shell elements");
  return out;
}

}  // namespace seaload
