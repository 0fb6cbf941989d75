#include "seaload/mesh/io.hpp"

#include <fstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/mesh/operations.hpp"

namespace fs = std::filesystem;

namespace seaload {

Mesh read_mesh_file(const fs::path& path, const MeshReadOptions& options) {
  const std::string ext = lowercase_extension(path);
  const std::string source = path.string();
  if (ext != "gdf" && ext != "dat" && ext != "stl")
    throw InputError("unknown mesh format '." + ext + "': expected .gdf (WAMIT), .dat (Nemoh) or .stl", {source});
  if (!fs::is_regular_file(path)) throw InputError("mesh file not found", {source});
  Mesh m;
  if (ext == "stl") {
    m = read_stl(read_file(path, true), source);
  } else {
    std::ifstream in(path);
    if (!in) throw InputError("cannot open mesh file", {source});
    m = ext == "gdf" ? read_gdf(in, source) : read_nemoh(in, source);
  }
  if (options.prepare) prepare_wetted_mesh(m, source);
  if (options.expand_symmetry) m = expand_symmetry(m);
  return m;
}

void write_mesh_file(const Mesh& mesh, const fs::path& path, const MeshWriteOptions& options) {
  const std::string ext = lowercase_extension(path);
  // Formats without symmetry flags get the full mesh; Nemoh keeps y = 0 symmetry only.
  Mesh m = mesh;
  if (ext == "stl" || ext == "vtk") m = expand_symmetry(m);
  if (ext == "dat" && m.symmetry.about_x0) {
    Mesh x_only = m;
    x_only.symmetry.about_y0 = false;
    m = expand_symmetry(x_only);
    m.symmetry.about_y0 = mesh.symmetry.about_y0;
  }
  const bool binary = ext == "stl" && options.stl_binary;
  write_file_atomically(
      path,
      [&](std::ostream& out) {
        if (ext == "gdf") write_gdf(m, out, options.gravity);
        else if (ext == "dat") write_nemoh(m, out);
        else if (ext == "stl") write_stl(m, out, binary);
        else if (ext == "vtk") write_vtk(m, out);
        else
          throw InputError("unknown mesh format '." + ext + "' for '" + path.string() +
                           "': expected .gdf, .dat, .stl or .vtk");
      },
      binary);
}

}  // namespace seaload
