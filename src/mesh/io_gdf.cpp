// WAMIT low-order geometric data file (WAMIT User Manual, section 6.1):
//   line 1  header text
//   line 2  ULEN GRAV
//   line 3  ISX ISY     (1: x = 0 resp. y = 0 is a plane of symmetry, only one side is given)
//   line 4  NPAN
//   then 4 vertices (x y z) per panel, counter-clockwise seen from the fluid; a triangle repeats a vertex.
#include <iomanip>
#include <ostream>

#include "mesh/text_reader.hpp"
#include "seaload/core/version.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/mesh/operations.hpp"

namespace seaload {

Mesh read_gdf(std::istream& in, const std::string& source) {
  detail::TokenReader r(in, source);
  std::string header;
  if (!r.whole_line(header)) throw InputError("empty file: expected a WAMIT GDF header line", {source});
  r.number("ULEN on line 2");
  r.number("GRAV on line 2");
  r.skip_rest_of_line();
  Mesh m;
  const int isx = r.integer("ISX on line 3");
  const int isy = r.integer("ISY on line 3");
  if ((isx != 0 && isx != 1) || (isy != 0 && isy != 1))
    throw InputError("ISX and ISY must be 0 or 1, found " + std::to_string(isx) + " " + std::to_string(isy),
                     r.where());
  m.symmetry.about_x0 = isx == 1;
  m.symmetry.about_y0 = isy == 1;
  r.skip_rest_of_line();
  const int npan = r.integer("NPAN (number of panels) on line 4");
  if (npan <= 0) throw InputError("NPAN must be positive, found " + std::to_string(npan), r.where());
  r.skip_rest_of_line();
  m.vertices.reserve(4 * static_cast<size_t>(npan));
  for (int p = 0; p < npan; ++p) {
    for (int k = 0; k < 4; ++k) {
      Vec3 v;
      for (int c = 0; c < 3; ++c) {
        std::string t;
        if (!r.next(t))
          throw InputError("the panel list is truncated: NPAN = " + std::to_string(npan) + " but panel " +
                               std::to_string(p + 1) + " is incomplete (file ends after " +
                               std::to_string(12 * p + 3 * k + c) + " of " + std::to_string(12 * npan) +
                               " coordinates)",
                           r.where());
        v[c] = r.to_number(t, "a vertex coordinate of panel " + std::to_string(p + 1));
      }
      m.vertices.push_back(v);
    }
    const int b = 4 * p;
    m.faces.push_back({b, b + 1, b + 2, b + 3});
  }
  std::string extra;
  if (r.next(extra))
    throw InputError("more numbers than NPAN = " + std::to_string(npan) + " panels hold (found '" + extra + "')",
                     r.where());
  // Repeated corners (triangles) and shared vertices are merged here, before any checks.
  for (const Vec3& v : m.vertices)
    if (!v.allFinite()) throw InputError("non-finite vertex coordinate", {source});
  merge_duplicate_vertices(m);
  return m;
}

void write_gdf(const Mesh& m, std::ostream& out, Real gravity) {
  out << "seaload " << version() << " mesh (WAMIT low-order GDF)\n";
  out << "1.0 " << gravity << "   ULEN GRAV\n";
  out << (m.symmetry.about_x0 ? 1 : 0) << " " << (m.symmetry.about_y0 ? 1 : 0) << "   ISX ISY\n";
  out << m.faces.size() + m.lid_faces.size() << "   NPAN\n";
  out << std::setprecision(12);
  for (const auto* faces : {&m.faces, &m.lid_faces})
    for (const Face& f : *faces)
      for (int k = 0; k < 4; ++k) {
        const Vec3& v = m.vertices[f[is_triangle(f) && k == 3 ? 2 : k]];
        out << v.x() << " " << v.y() << " " << v.z() << "\n";
      }
}

}  // namespace seaload
