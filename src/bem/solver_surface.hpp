// The surface the panel solver integrates over, made from the mesh's flat panels and the smooth
// surface through its vertices (docs/architecture.md, "Solver surface"):
// - the smooth surface: vertex normals (the angle-weighted mean of the normals of the panels
//   meeting at a vertex, not across creases sharper than 30 degrees; the symmetry planes, and the
//   free surface for panels within 5 degrees of vertical, taken as mirrors), each panel's edges
//   bowed by the sagitta (N_b - N_a) . (b - a) / 8 at their midpoints, its inside the serendipity
//   (Q8) or quadratic (T6) surface through corners and edge midpoints;
// - waterline refinement: the quads of the two rows below the free surface (top within 1.5
//   waterline-panel heights, within 20 degrees of vertical) solved as two strips each across the
//   depth, the new corners on the
//   smooth surface (near the waterline the potential varies like r ln r, and halving the top two
//   rows of a hemisphere's 18 rings takes b33 at ka 2 from +0.52 % to +0.11 %);
// - mean surface: every corner moved along its vertex normal by the area-weighted mean gap
//   between the smooth surface and the flat panels around it, so the panels lie at the smooth
//   surface's mean height over them and the polyhedron loses the inscribed one's volume deficit
//   (the long-wave error: b11 at ka 0.4 is -0.4 % on an 18-ring hemisphere through the vertices).
// Outputs stay per mesh panel: the strips' potentials are averaged back by area.
#pragma once
#include <vector>

#include "seaload/green/rankine.hpp"
#include "seaload/mesh/mesh.hpp"

namespace seaload::bem_detail {

struct SolverSurface {
  std::vector<FlatPanel> faces;     // one per mesh body face, in order: its corners on the mean surface
  std::vector<FlatPanel> unknowns;  // the panels solved for: the faces, those of the waterline band as strips
  std::vector<int> parent;          // per unknown: its face
  std::vector<Real> share;          // per unknown: its area over the sum of its face's unknowns' areas
  std::vector<FlatPanel> lid;       // the mesh's lid faces, their corners at the waterline moved with the body's
};

// From the stored mesh's body faces. With both options off, the mesh's own flat panels, one
// unknown each.
SolverSurface solver_surface(const Mesh& stored, bool refine_waterline, bool mean_surface);

}  // namespace seaload::bem_detail
