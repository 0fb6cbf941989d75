// Legacy VTK polydata (ASCII), readable by ParaView: panels as polygons, with the panel normals
// and a flag telling wetted panels (0) from lid panels (1) as cell data.
#include <iomanip>
#include <ostream>

#include "seaload/core/errors.hpp"
#include "seaload/mesh/io.hpp"

namespace seaload {

void write_vtk(const Mesh& m, std::ostream& out, const std::vector<std::pair<std::string, std::vector<Real>>>& cell_scalars) {
  const size_t n = m.faces.size() + m.lid_faces.size();
  size_t entries = 0;
  for (const auto* faces : {&m.faces, &m.lid_faces})
    for (const Face& f : *faces) entries += 1 + corner_count(f);
  out << "# vtk DataFile Version 3.0\nseaload panel mesh\nASCII\nDATASET POLYDATA\n" << std::setprecision(12);
  out << "POINTS " << m.vertices.size() << " double\n";
  for (const Vec3& v : m.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
  out << "POLYGONS " << n << " " << entries << "\n";
  for (const auto* faces : {&m.faces, &m.lid_faces})
    for (const Face& f : *faces) {
      out << corner_count(f);
      for (int k = 0; k < corner_count(f); ++k) out << " " << f[k];
      out << "\n";
    }
  out << "CELL_DATA " << n << "\nSCALARS lid int 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < n; ++i) out << (i < m.faces.size() ? 0 : 1) << "\n";
  out << "NORMALS normal double\n";
  for (const auto* faces : {&m.faces, &m.lid_faces})
    for (const Face& f : *faces) {
      const Vec3 nrm = panel_geometry(m, f).normal;
      out << nrm.x() << " " << nrm.y() << " " << nrm.z() << "\n";
    }
  for (const auto& [name, values] : cell_scalars) {
    if (values.size() != m.faces.size())
      throw Error("VTK cell data '" + name + "': " + std::to_string(values.size()) + " values for " + std::to_string(m.faces.size()) + " panels");
    out << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
    for (Real v : values) out << v << "\n";
    for (size_t i = 0; i < m.lid_faces.size(); ++i) out << "0\n";
  }
}

}  // namespace seaload
