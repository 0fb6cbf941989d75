// The dry modes as files (modes_files.hpp).
#include "seaload/structure/modes_files.hpp"

#include <iomanip>
#include <ostream>

#include "seaload/core/files.hpp"

namespace seaload {

void write_modes_csv(const std::filesystem::path& file, const DryModes& s) {
  write_file_atomically(file, [&](std::ostream& o) {
    o << "mode,natural_frequency_rad_s,generalized_mass,generalized_stiffness,rigid\n" << std::setprecision(10);
    for (size_t m = 0; m < s.modes.size(); ++m) {
      const DryMode& d = s.modes[m];
      const Real omega = d.rigid ? 0.0 : d.natural_frequency;
      o << m + 1 << "," << omega << ",1," << omega * omega << "," << (d.rigid ? "true" : "false") << "\n";
    }
  });
}

void write_mode_shapes_csv(const std::filesystem::path& file, const DryModes& s) {
  write_file_atomically(file, [&](std::ostream& o) {
    o << "mode,node,x,y,z,ux,uy,uz,rx,ry,rz\n" << std::setprecision(10);
    for (size_t m = 0; m < s.modes.size(); ++m)
      for (size_t n = 0; n < s.node_id.size(); ++n) {
        const Vec3 &x = s.node_position[n], &u = s.modes[m].translation[n], &r = s.modes[m].rotation[n];
        o << m + 1 << "," << s.node_id[n] << "," << x.x() << "," << x.y() << "," << x.z() << "," << u.x() << "," << u.y() << "," << u.z() << ","
          << r.x() << "," << r.y() << "," << r.z() << "\n";
      }
  });
}

void write_modes_vtk(const std::filesystem::path& file, const DryModes& s) {
  write_file_atomically(file, [&](std::ostream& o) {
    o << "# vtk DataFile Version 3.0\nseaload dry modes (CalculiX)\nASCII\nDATASET POLYDATA\nPOINTS " << s.node_position.size() << " double\n"
      << std::setprecision(10);
    for (const Vec3& x : s.node_position) o << x.x() << " " << x.y() << " " << x.z() << "\n";
    // Beams as polylines along their nodes (end, middle, end for B32); shells by their corners.
    std::vector<std::vector<size_t>> lines, polygons;
    for (const StructuralElement& e : s.elements) {
      if (e.kind == StructuralElementKind::beam)
        lines.push_back(e.nodes.size() == 3 ? std::vector<size_t>{e.nodes[0], e.nodes[1], e.nodes[2]} : e.nodes);
      if (e.kind == StructuralElementKind::shell) {
        const size_t corners = e.nodes.size() == 3 || e.nodes.size() == 6 ? 3 : 4;
        polygons.emplace_back(e.nodes.begin(), e.nodes.begin() + static_cast<long>(corners));
      }
    }
    auto cells = [&](const char* name, const std::vector<std::vector<size_t>>& list) {
      if (list.empty()) return;
      size_t size = 0;
      for (const auto& c : list) size += c.size() + 1;
      o << name << " " << list.size() << " " << size << "\n";
      for (const auto& c : list) {
        o << c.size();
        for (size_t n : c) o << " " << n;
        o << "\n";
      }
    };
    cells("LINES", lines);
    cells("POLYGONS", polygons);
    o << "POINT_DATA " << s.node_position.size() << "\n";
    for (size_t m = 0; m < s.modes.size(); ++m) {
      o << "VECTORS mode_" << m + 1 << " double\n";
      for (const Vec3& u : s.modes[m].translation) o << u.x() << " " << u.y() << " " << u.z() << "\n";
    }
  });
}

}  // namespace seaload
