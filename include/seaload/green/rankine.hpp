// Rankine (1/r) panel integrals: the potential and velocity of a unit source density on a flat
// panel, exact near the panel (Newman 1986; Hess & Smith 1964), by Gauss points far away.
#pragma once
#include <functional>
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
void for_each_quadrature_point(const FlatPanel& panel, int levels, const std::function<void(const Vec3&, Real)>& visit);

// Exact integral over the flat panel, for any field point (the potential is continuous across the
// panel; on it the normal gradient is the limit from the side the normal points to, -2 pi... see
// rankine.cpp).
PanelIntegral rankine_exact(const FlatPanel& panel, const Vec3& point);

// The same with `far_ratio`: beyond far_ratio panel diameters a 4-point Gauss rule, nearer the
// exact formula.
PanelIntegral rankine(const FlatPanel& panel, const Vec3& point, Real far_ratio = 4.0);

}  // namespace seaload
