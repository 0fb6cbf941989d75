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
