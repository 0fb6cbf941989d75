// Regions of the body as intersections of half-spaces (parts for sectional loads and drag).
#pragma once
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

struct HalfSpace {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitY();  // the half-space the normal points into
};

// True when x lies strictly inside every half-space.
inline bool inside_all(const std::vector<HalfSpace>& region, const Vec3& x) {
  for (const HalfSpace& h : region)
    if ((x - h.point).dot(h.normal) <= 0) return false;
  return true;
}

}  // namespace seaload
