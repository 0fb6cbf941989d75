// Rankine (1/r) panel integrals: the potential and velocity of a unit source density on a flat
// panel, exact near the panel (Newman 1986; Hess & Smith 1964), by Gauss points far away.
#pragma once
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

struct PanelIntegral {
  Real potential = 0;              // Int_S 1/|P - Q| dS_Q
  Vec3 gradient = Vec3::Zero();    // grad_P of the same
};

// A flat panel for influence integrals: corners in order (counter-clockwise seen from the side
// the unit normal points to), centroid, normal, area and diameter (longest corner distance).
struct FlatPanel {
  std::vector<Vec3> corners;
  Vec3 centroid = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
  Real area = 0;
  Real diameter = 0;
};
FlatPanel make_flat_panel(const std::vector<Vec3>& corners);

// Quadrature over a flat panel, the same for any corner order (so mirror-image panels get
// mirror-image rules): a triangle split into 4^levels similar triangles with the symmetric
// 4-point rule of Strang & Fix each; a quad mapped bilinearly from the unit square, split into
// 4^levels squares with 2 x 2 Gauss points each. Calls visit(point, weight), weights summing to
// the area.
template <class Visit>
void for_each_quadrature_point(const FlatPanel& panel, int levels, Visit&& visit);

// Exact integral over the flat panel, for any field point (the potential is continuous across the
// panel; on it the normal gradient is the limit from the side the normal points to, -2 pi... see
// rankine.cpp).
PanelIntegral rankine_exact(const FlatPanel& panel, const Vec3& point);

// The same with `far_ratio`: beyond far_ratio panel diameters a 4-point Gauss rule, nearer the
// exact formula.
PanelIntegral rankine(const FlatPanel& panel, const Vec3& point, Real far_ratio = 4.0);

namespace detail {
template <class Visit>
void triangle_points(const Vec3& a, const Vec3& b, const Vec3& c, int level, Visit& visit) {
  if (level > 0) {
    const Vec3 ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
    triangle_points(a, ab, ca, level - 1, visit);
    triangle_points(ab, b, bc, level - 1, visit);
    triangle_points(ca, bc, c, level - 1, visit);
    triangle_points(ab, bc, ca, level - 1, visit);
    return;
  }
  constexpr Real w[4] = {-27.0 / 48, 25.0 / 48, 25.0 / 48, 25.0 / 48};
  constexpr Real bary[4][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};
  const Real area = 0.5 * (b - a).cross(c - a).norm();
  for (int k = 0; k < 4; ++k) visit(Vec3(bary[k][0] * a + bary[k][1] * b + bary[k][2] * c), w[k] * area);
}
}  // namespace detail

template <class Visit>
void for_each_quadrature_point(const FlatPanel& s, int levels, Visit&& visit) {
  if (s.corners.size() == 3) return detail::triangle_points(s.corners[0], s.corners[1], s.corners[2], levels, visit);
  // Q(u, v) = (1-u)(1-v) c0 + u (1-v) c1 + u v c2 + (1-u) v c3; dS = |Q_u x Q_v| du dv.
  const Vec3 &c0 = s.corners[0], &c1 = s.corners[1], &c2 = s.corners[2], &c3 = s.corners[3];
  const int m = 1 << levels;
  const Real g = 0.28867513459481287;  // 2-point Gauss abscissae 1/2 -+ 1/(2 sqrt 3) on [0, 1]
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

}  // namespace seaload
