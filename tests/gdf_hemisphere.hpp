// A floating hemisphere (radius 1) as a mesh tool writes it: `rings` rings in polar angle from the
// pole to the waterline, 4 x rings panels round each, the pole ring of quads with a repeated
// corner; written as a GDF and read back as a user's file is. For the hemisphere tests and
// bench/bench_bem_accuracy: the family is self-similar (h ~ 1 / rings), as convergence orders need.
#pragma once
#include <cmath>
#include <sstream>
#include <vector>

#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/mesh/operations.hpp"

namespace seaload::test {

inline Mesh gdf_hemisphere(int rings) {
  Mesh g;
  const int around = 4 * rings;
  g.vertices.push_back(Vec3(0, 0, -1));
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < around; ++j) {
      const Real theta = 0.5 * pi * i / rings, phi = 2 * pi * j / around;
      g.vertices.push_back(Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), -std::cos(theta)));
    }
  auto vertex = [&](int i, int j) { return i == 0 ? 0 : 1 + (i - 1) * around + j % around; };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < around; ++j) g.faces.push_back({vertex(i, j), vertex(i, j + 1), vertex(i + 1, j + 1), vertex(i + 1, j)});
  std::stringstream file;
  write_gdf(g, file);
  Mesh m = read_gdf(file, "hemisphere.gdf");
  prepare_wetted_mesh(m, "hemisphere.gdf", false);
  return m;
}

// The meshes of the same-mesh comparison (README, "Error budget on a given mesh"): seaload's own
// sphere and the GDF at about 1300 panels, then at about 2300.
struct ComparisonMesh {
  const char* name;
  Mesh mesh;
  bool coarse;  // the ~1300-panel pair
};
inline std::vector<ComparisonMesh> same_mesh_comparison() {
  std::vector<ComparisonMesh> out;
  for (int target : {1296, 2304}) {
    MeshDensity d;
    d.target_panels = target;
    out.push_back({"seaload sphere", generate_sphere({}, d), target == 1296});
    out.push_back({"GDF, degenerate pole quads", gdf_hemisphere(target == 1296 ? 18 : 24), target == 1296});
  }
  return out;
}

}  // namespace seaload::test
