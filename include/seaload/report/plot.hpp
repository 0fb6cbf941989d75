// Plots for reports, drawn with PLplot's cairo drivers (PNG or SVG by the file's extension).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

using Polygon3 = std::vector<Vec3>;

// Three orthographic views of a panel mesh (plan from above, profile from port, body plan from
// ahead) at equal scale, wetted panels in blue and lid panels in orange, axes in metres.
void plot_mesh_views(const std::vector<Polygon3>& wetted_panels, const std::vector<Polygon3>& lid_panels,
                     const std::string& title, const std::filesystem::path& file);

}  // namespace seaload
