#include "seaload/green/rankine.hpp"

#include <cmath>

#include "seaload/core/errors.hpp"

namespace seaload {

FlatPanel make_flat_panel(const std::vector<Vec3>& corners) {
  if (corners.size() < 3 || corners.size() > 4) throw Error("a flat panel has 3 or 4 corners");
  FlatPanel p;
  p.corners = corners;
  const Vec3 vector_area = corners.size() == 3 ? Vec3(0.5 * (corners[1] - corners[0]).cross(corners[2] - corners[0]))
                                               : Vec3(0.5 * (corners[2] - corners[0]).cross(corners[3] - corners[1]));
  p.area = vector_area.norm();
  p.normal = vector_area / p.area;
  // Area centroid of the fan of triangles from a corner, averaged over the two diagonals of a quad
  // (a warped quad's fans differ; the mean does not depend on the corner order).
  const size_t n = corners.size();
  const size_t starts = n == 4 ? 2 : 1;
  for (size_t first = 0; first < starts; ++first) {
    Vec3 c = Vec3::Zero();
    Real total = 0;
    for (size_t t = 1; t + 1 < n; ++t) {
      const Vec3 &a = corners[first], &b = corners[(first + t) % n], &d = corners[(first + t + 1) % n];
      const Real w = 0.5 * (b - a).cross(d - a).dot(p.normal);
      c += w * (a + b + d) / 3.0;
      total += w;
    }
    p.centroid += c / total / static_cast<Real>(starts);
  }
  for (const Vec3& a : corners)
    for (const Vec3& b : corners) p.diameter = std::max(p.diameter, (a - b).norm());
  // Corners of a warped quad are moved onto the mean plane through the centroid (Hess & Smith).
  for (Vec3& c : p.corners) c -= p.normal * p.normal.dot(c - p.centroid);
  return p;
}

PanelIntegral rankine_exact(const FlatPanel& s, const Vec3& P) {
  // Newman (1986), "Distributions of sources and normal dipoles over a quadrilateral panel",
  // J. Eng. Math. 20: Int 1/r dS = sum_i d_i L_i - h Omega, with, for edge i from a to b of length
  // l, L_i = ln((r_a + r_b + l) / (r_a + r_b - l)), d_i the distance of the field point's projection
  // from the edge's line (positive on the panel's side), h the height above the panel along its
  // normal and Omega the solid angle the panel subtends, signed with h.
  // grad = -sum_i m_i L_i - Omega n, m_i the edge's outward in-plane normal.
  PanelIntegral out;
  const size_t n = s.corners.size();
  const Real h = (P - s.centroid).dot(s.normal);
  Real omega = 0;
  bool inside = true;  // the field point's projection lies inside the panel
  for (size_t i = 0; i < n; ++i) {
    const Vec3& a = s.corners[i];
    const Vec3& b = s.corners[(i + 1) % n];
    const Vec3 edge = b - a;
    const Real l = edge.norm();
    const Vec3 m = edge.cross(s.normal) / l;  // outward for corners counter-clockwise about the normal
    const Real ra = (P - a).norm(), rb = (P - b).norm();
    const Real d = -(P - a).dot(m);
    inside &= d >= 0;
    const Real denom = ra + rb - l;
    const Real L = denom > 1e-14 * (ra + rb) ? std::log((ra + rb + l) / denom) : 0.0;  // on the edge line's extension
    out.potential += d * L;
    out.gradient -= m * L;
  }
  // Solid angle by Van Oosterom & Strackee (1983) over a fan of triangles.
  const Vec3 A = s.corners[0] - P;
  for (size_t t = 1; t + 1 < n; ++t) {
    const Vec3 B = s.corners[t] - P, C = s.corners[t + 1] - P;
    const Real a = A.norm(), b = B.norm(), c = C.norm();
    const Real num = A.dot(B.cross(C));
    const Real den = a * b * c + A.dot(B) * c + A.dot(C) * b + B.dot(C) * a;
    omega += 2 * std::atan2(num, den);
  }
  // num > 0 when P lies below the panel (opposite its normal): the sign convention flips.
  omega = -omega;
  // In the panel's plane: 2 pi on the panel (the limit from the normal's side), 0 beside it.
  if (std::abs(h) < 1e-12 * s.diameter) omega = inside ? 2 * pi : 0.0;
  out.potential -= h * omega;
  out.gradient -= omega * s.normal;
  return out;
}

namespace {

void triangle_points(const Vec3& a, const Vec3& b, const Vec3& c, int level, const std::function<void(const Vec3&, Real)>& visit) {
  if (level > 0) {
    const Vec3 ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
    triangle_points(a, ab, ca, level - 1, visit);
    triangle_points(ab, b, bc, level - 1, visit);
    triangle_points(ca, bc, c, level - 1, visit);
    triangle_points(ab, bc, ca, level - 1, visit);
    return;
  }
  static const Real w[4] = {-27.0 / 48, 25.0 / 48, 25.0 / 48, 25.0 / 48};
  static const Real bary[4][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};
  const Real area = 0.5 * (b - a).cross(c - a).norm();
  for (int k = 0; k < 4; ++k) visit(bary[k][0] * a + bary[k][1] * b + bary[k][2] * c, w[k] * area);
}

}  // namespace

void for_each_quadrature_point(const FlatPanel& s, int levels, const std::function<void(const Vec3&, Real)>& visit) {
  if (s.corners.size() == 3) return triangle_points(s.corners[0], s.corners[1], s.corners[2], levels, visit);
  // Q(u, v) = (1-u)(1-v) c0 + u (1-v) c1 + u v c2 + (1-u) v c3; dS = |Q_u x Q_v| du dv.
  const Vec3 &c0 = s.corners[0], &c1 = s.corners[1], &c2 = s.corners[2], &c3 = s.corners[3];
  const int m = 1 << levels;
  const Real g = 0.5 / std::sqrt(3.0);  // 2-point Gauss abscissae 1/2 -+ g on [0, 1]
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (Real du : {0.5 - g, 0.5 + g})
        for (Real dv : {0.5 - g, 0.5 + g}) {
          const Real u = (i + du) / m, v = (j + dv) / m;
          const Vec3 q = (1 - u) * (1 - v) * c0 + u * (1 - v) * c1 + u * v * c2 + (1 - u) * v * c3;
          const Vec3 qu = (1 - v) * (c1 - c0) + v * (c2 - c3), qv = (1 - u) * (c3 - c0) + u * (c2 - c1);
          visit(q, qu.cross(qv).norm() / (4.0 * m * m));
        }
}

PanelIntegral rankine(const FlatPanel& s, const Vec3& P, Real far_ratio) {
  const Real dist = (P - s.centroid).norm();
  if (dist < far_ratio * s.diameter) return rankine_exact(s, P);
  // Four Gauss points: enough beyond 4 diameters.
  PanelIntegral out;
  for_each_quadrature_point(s, 0, [&](const Vec3& Q, Real w) {
    const Vec3 R = P - Q;
    const Real r = R.norm();
    out.potential += w / r;
    out.gradient -= w * R / (r * r * r);
  });
  return out;
}

}  // namespace seaload
