// The loads each mode carries across a plane through the structure's shells (calculix.hpp).
#include <algorithm>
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

// Lagrange interpolation through the stations (distinct), at s: the weights of the values, or of
// their derivative.
std::vector<Real> lagrange_weights(const std::vector<Real>& stations, Real s, bool derivative) {
  const size_t n = stations.size();
  std::vector<Real> out(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    if (!derivative) {
      Real l = 1;
      for (size_t j = 0; j < n; ++j)
        if (j != i) l *= (s - stations[j]) / (stations[i] - stations[j]);
      out[i] = l;
      continue;
    }
    for (size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      Real product = 1 / (stations[i] - stations[j]);
      for (size_t q = 0; q < n; ++q)
        if (q != i && q != j) product *= (s - stations[q]) / (stations[i] - stations[q]);
      out[i] += product;
    }
  }
  return out;
}

// The weights of the nodal values in the slope at s of the least-squares cubic (quadratic, line:
// fewer stations) through the stations (ccx's nodal section forces, extrapolated element by element,
// are not smooth enough to differentiate between neighbours).
std::vector<Real> fitted_slope_weights(const std::vector<std::pair<Real, size_t>>& stations, Real s) {
  const long n = static_cast<long>(stations.size()), degree = std::min<long>(3, n - 1);
  Eigen::MatrixXd a(n, degree + 1);
  for (long i = 0; i < n; ++i)
    for (long p = 0; p <= degree; ++p) a(i, p) = std::pow(stations[static_cast<size_t>(i)].first - s, static_cast<Real>(p));
  // The slope at s is the coefficient of (x - s): row 1 of the pseudo-inverse.
  const Eigen::MatrixXd pseudo_inverse = a.completeOrthogonalDecomposition().pseudoInverse();
  std::vector<Real> out(static_cast<size_t>(n));
  for (long i = 0; i < n; ++i) out[static_cast<size_t>(i)] = degree >= 1 ? pseudo_inverse(1, i) : 0.0;
  return out;
}

// A beam the plane crosses: ccx's section moments and normal force there (interpolated along the
// element's nodes), from the section's axes (n1, n2 = t x n1, the axis t from the element's first
// node to its last) to global ones, on the part the plane's normal points to; ccx's are the loads
// on the section's side towards -t from the side towards +t. The shear from the moments'
// derivative along the beam (ccx's own section shear is unreliable: 6 times Euler-Bernoulli's on a
// free-free beam): for the part in direction d, F_perp = d x dM_part/ds (no distributed moments).
template <class Side>
bool beam_section_loads(const DryModes& s, const StructuralElement& e, const Vec3& n, const Side& side, const std::vector<HalfSpace>& bounds,
                        const Vec3& moment_point, std::vector<Vec6>& out) {
  const auto& x = s.node_position;
  const Vec3 t = (x[e.nodes.back()] - x[e.nodes.front()]).normalized();
  std::vector<size_t> nodes = e.nodes;
  std::vector<Real> along;
  std::sort(nodes.begin(), nodes.end(), [&](size_t i, size_t j) { return (x[i] - x[e.nodes.front()]).dot(t) < (x[j] - x[e.nodes.front()]).dot(t); });
  for (size_t k : nodes) along.push_back((x[k] - x[e.nodes.front()]).dot(t));
  for (size_t k = 0; k + 1 < nodes.size(); ++k) {
    const Real su = side(x[nodes[k]]), sv = side(x[nodes[k + 1]]);
    if ((su < 0) == (sv < 0)) continue;
    const Real w = su / (su - sv), at_s = (1 - w) * along[k] + w * along[k + 1];
    const Vec3 at = (1 - w) * x[nodes[k]] + w * x[nodes[k + 1]];
    if (!inside_all(bounds, at)) return false;
    const std::vector<Real> value = lagrange_weights(along, at_s, false);
    // The shear from the moments' slope over the seven beam nodes nearest the crossing on this
    // beam's line (the element's and its collinear neighbours'), centred on it.
    std::vector<std::pair<Real, size_t>> line;
    const Real length = along.back() - along.front();
    for (const StructuralElement& o : s.elements) {
      if (o.kind != StructuralElementKind::beam) continue;
      for (size_t q : o.nodes) {
        const Vec3 r = x[q] - x[e.nodes.front()];
        if ((r - r.dot(t) * t).norm() <= 1e-6 * length) line.push_back({r.dot(t), q});
      }
    }
    std::sort(line.begin(), line.end());
    line.erase(std::unique(line.begin(), line.end(), [](const auto& a, const auto& b) { return a.second == b.second; }), line.end());
    std::sort(line.begin(), line.end(), [&](const auto& a, const auto& b) { return std::abs(a.first - at_s) < std::abs(b.first - at_s); });
    line.resize(std::min<size_t>(line.size(), 7));
    const std::vector<Real> slope = fitted_slope_weights(line, at_s);
    const Vec3 n1 = (e.beam_direction - e.beam_direction.dot(t) * t).normalized(), n2 = t.cross(n1);
    const Real part = t.dot(n) < 0 ? 1.0 : -1.0;  // on the -t side: ccx's loads as they are
    const Vec3 into = -part * t;                   // from the cut into the part
    for (size_t m = 0; m < s.modes.size(); ++m) {
      if (s.modes[m].rigid) continue;
      if (s.modes[m].beam_section.empty())
        throw InputError("the cut crosses beam element " + std::to_string(e.id) + ", and ccx's second run (section forces) gave mode " +
                         std::to_string(m + 1) + " another shape than the first (modes at nearly equal frequencies?): give the cut's modal_loads");
      auto section_moment = [&](size_t q) {
        const Vec6& f = s.modes[m].beam_section[q];
        return Vec3(part * (f[4] * n1 + f[5] * n2 + f[3] * t));
      };
      Vec3 moment = Vec3::Zero(), derivative = Vec3::Zero();
      Real axial = 0;
      for (size_t i = 0; i < nodes.size(); ++i) moment += value[i] * section_moment(nodes[i]), axial += value[i] * part * s.modes[m].beam_section[nodes[i]][2];
      for (size_t i = 0; i < line.size(); ++i) derivative += slope[i] * section_moment(line[i].second);
      // d/ds along t; along `into` it is -part times that.
      const Vec3 force = into.cross(-part * derivative) + axial * t;
      out[m].head<3>() += force;
      out[m].tail<3>() += moment + (at - moment_point).cross(force);
    }
    return true;
  }
  return false;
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
      if (beam_section_loads(s, e, n, side, bounds, moment_point, out)) ++crossed;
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
  if (crossed == 0) throw InputError("the cut crosses none of the structural model's beams and shells");
  return out;
}

}  // namespace seaload
