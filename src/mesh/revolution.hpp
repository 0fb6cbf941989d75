// Surfaces swept through a sequence of rings (surfaces of revolution and the like): consecutive
// rings are joined by quads where their node counts agree and by a "zipper" of triangles where
// they differ, so panels stay near-square as a ring's radius shrinks towards a tip.
#pragma once
#include <functional>
#include <vector>

#include "seaload/mesh/mesh.hpp"

namespace seaload::detail {

struct Ring {
  Real axial = 0;        // position along the axis
  Real radius = 0;       // 0: the ring is a single point (a tip)
  Real angle_begin = 0;  // rad; nodes are spaced evenly from begin to end
  Real angle_end = 0;
  int segments = 0;      // 0 for a tip
};

// Maps (axial, radius, angle) to a point in space.
using RingMap = std::function<Vec3(Real axial, Real radius, Real angle)>;

// Appends the surface through `rings` to `mesh`; returns the vertex indices of each ring.
// Faces run consistently (orientation is left to orient_normals or the caller).
std::vector<std::vector<int>> add_ring_surface(Mesh& mesh, const std::vector<Ring>& rings, const RingMap& map,
                                               std::vector<Face>& faces);

// Node count for an arc of length `arc` at panel size h (at least 1 for a non-degenerate arc).
int arc_segments(Real arc, Real h);

// The panel size that makes make_mesh(h) have about `target` panels (bisection on log h).
Real panel_size_for_count(int target, Real h_min, Real h_max, const std::function<int(Real)>& count);

}  // namespace seaload::detail
