// Nemoh mesh file (Nemoh v2 "mesh.dat", as Capytaine's load_MAR reads it):
//   2 ISYM                 (ISYM = 1: y = 0 is a plane of symmetry, only y >= 0 is given)
//   ID X Y Z               node lines, ended by a line starting with 0
//   N1 N2 N3 N4            panel lines (node IDs), ended by a line starting with 0; N4 = N3 for a triangle
#include <iomanip>
#include <map>
#include <ostream>

#include "mesh/text_reader.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/mesh/operations.hpp"

namespace seaload {

Mesh read_nemoh(std::istream& in, const std::string& source) {
  detail::TokenReader r(in, source);
  Mesh m;
  const int two = r.integer("'2' at the start of a Nemoh mesh");
  if (two != 2) throw InputError("a Nemoh mesh starts with '2 ISYM', found " + std::to_string(two), r.where());
  const int isym = r.integer("ISYM on line 1");
  if (isym != 0 && isym != 1) throw InputError("ISYM must be 0 or 1, found " + std::to_string(isym), r.where());
  m.symmetry.about_y0 = isym == 1;
  std::map<int, int> index_of_id;
  while (true) {
    const int id = r.integer("a node ID (or 0 to end the node list)");
    const Real x = r.number("node x"), y = r.number("node y"), z = r.number("node z");  // in this order
    const Vec3 v(x, y, z);
    if (id == 0) break;
    if (!index_of_id.emplace(id, static_cast<int>(m.vertices.size())).second)
      throw InputError("node ID " + std::to_string(id) + " appears twice", r.where());
    m.vertices.push_back(v);
  }
  while (true) {
    Face f;
    int ids[4];
    for (int& id : ids) id = r.integer("a panel's node ID (or 0 to end the panel list)");
    if (ids[0] == 0) break;
    for (int k = 0; k < 4; ++k) {
      auto it = index_of_id.find(ids[k]);
      if (it == index_of_id.end())
        throw InputError("panel " + std::to_string(m.faces.size() + 1) + " refers to node " + std::to_string(ids[k]) +
                             ", which the node list does not have (" + std::to_string(m.vertices.size()) +
                             " nodes)",
                         r.where());
      f[k] = it->second;
    }
    if (f[3] == f[2] || f[3] == f[0]) f[3] = -1;
    m.faces.push_back(f);
  }
  merge_duplicate_vertices(m);
  return m;
}

void write_nemoh(const Mesh& m, std::ostream& out) {
  out << "2 " << (m.symmetry.about_y0 ? 1 : 0) << "\n" << std::setprecision(12);
  for (size_t i = 0; i < m.vertices.size(); ++i)
    out << i + 1 << " " << m.vertices[i].x() << " " << m.vertices[i].y() << " " << m.vertices[i].z() << "\n";
  out << "0 0. 0. 0.\n";
  for (const auto* faces : {&m.faces, &m.lid_faces})
    for (const Face& f : *faces)
      out << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << " " << (is_triangle(f) ? f[2] : f[3]) + 1 << "\n";
  out << "0 0 0 0\n";
}

}  // namespace seaload
