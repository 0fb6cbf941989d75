// Mesh files. Readers return the raw panels; read_mesh_file() also prepares them (merging,
// clipping at z = 0, orientation, watertightness). A panel lying wholly in z = 0 is an interior
// free-surface (lid) panel in every format, as WAMIT treats such panels in a GDF file.
//
// Formats by extension: .gdf (WAMIT low-order), .dat (Nemoh mesh), .stl (ASCII or binary,
// detected), .vtk (legacy VTK polydata, write only, for ParaView).
#pragma once
#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "seaload/core/types.hpp"
#include "seaload/mesh/mesh.hpp"

namespace seaload {

// `source` names the input in error messages (FILE:LINE: ...).
Mesh read_gdf(std::istream& in, const std::string& source);
Mesh read_nemoh(std::istream& in, const std::string& source);
Mesh read_stl(const std::string& bytes, const std::string& source);  // ASCII or binary

void write_gdf(const Mesh& mesh, std::ostream& out, Real gravity = default_gravity);
void write_nemoh(const Mesh& mesh, std::ostream& out);
void write_stl(const Mesh& mesh, std::ostream& out, bool binary = false);  // quads split in two triangles
// With `cell_scalars`: named values per wetted panel (in the mesh's face order) as cell data too,
// zero on lid panels.
void write_vtk(const Mesh& mesh, std::ostream& out, const std::vector<std::pair<std::string, std::vector<Real>>>& cell_scalars = {});

struct MeshReadOptions {
  bool expand_symmetry = false;  // append the mirror images of a half/quarter mesh
  bool prepare = true;           // prepare_wetted_mesh() after reading
};
Mesh read_mesh_file(const std::filesystem::path& path, const MeshReadOptions& options = {});

struct MeshWriteOptions {
  bool stl_binary = false;
  Real gravity = default_gravity;  // GDF header GRAV
};
// Writes atomically (temporary name, renamed when complete); format by extension.
void write_mesh_file(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

}  // namespace seaload
