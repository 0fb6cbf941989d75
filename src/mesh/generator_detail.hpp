// Helpers shared by the parametric generators.
#pragma once
#include <functional>

#include "seaload/mesh/generators.hpp"

namespace seaload::detail {

// InputError "NAME must be a positive length, found V" unless value > 0.
void require_positive(Real value, const char* name);

// Panel size from a density: the given size, or the size whose mesh has about the target count.
Real resolve_panel_size(const MeshDensity& density, Real body_size, const std::function<int(Real)>& count);

// Merges vertices, orients the wetted panels into the fluid and the lid panels upwards.
void finish_generated(Mesh& mesh);

}  // namespace seaload::detail
