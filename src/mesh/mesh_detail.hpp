// Mesh helpers shared inside the mesh module.
#pragma once
#include "seaload/mesh/mesh.hpp"

namespace seaload::detail {

// The same panel with its corner order reversed (normal flipped).
Face flipped(const Face& f);

// Appends the mirror image about the plane `axis` = 0 (0: x, 1: y), corner order reversed so
// normals keep pointing into the fluid. Vertices on the plane are duplicated; merge afterwards.
void append_mirror(Mesh& mesh, int axis);

}  // namespace seaload::detail
