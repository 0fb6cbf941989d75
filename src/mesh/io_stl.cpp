// STL, ASCII ("solid ... facet normal ... outer loop vertex x y z ... endsolid") or binary
// (80-byte header, uint32 count, 50 bytes per triangle). Vertex order counter-clockwise seen
// from outside the body, as the format prescribes; the stored facet normal is not used.
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "mesh/text_reader.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/mesh/operations.hpp"

namespace seaload {

namespace {

// Zero-area facets are an error naming the facet (and its line in an ASCII file).
void check_facet_areas(const Mesh& m, const std::vector<int>& facet_lines, const std::string& source) {
  Vec3 lo = m.vertices.front(), hi = lo;
  for (const Vec3& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Real size2 = std::max((hi - lo).squaredNorm(), 1e-300);
  for (size_t i = 0; i < m.faces.size(); ++i) {
    const Face& f = m.faces[i];
    const Real area = 0.5 * (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm();
    if (area <= 1e-12 * size2)
      throw InputError("facet " + std::to_string(i + 1) + " has zero area (its corners are coincident or collinear)",
                       {source, facet_lines.empty() ? 0 : facet_lines[i], 0});
  }
}

Mesh read_binary_stl(const std::string& bytes, const std::string& source) {
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  Mesh m;
  for (uint32_t i = 0; i < count; ++i) {
    const char* rec = bytes.data() + 84 + 50 * static_cast<size_t>(i);
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * k, 12);
      const Vec3 v(xyz[0], xyz[1], xyz[2]);
      if (!v.allFinite()) throw InputError("facet " + std::to_string(i + 1) + " has a non-finite coordinate", {source});
      m.vertices.push_back(v);
    }
    const int b = 3 * static_cast<int>(i);
    m.faces.push_back({b, b + 1, b + 2, -1});
  }
  if (m.faces.empty()) throw InputError("binary STL holds no facets", {source});
  check_facet_areas(m, {}, source);
  return m;
}

Mesh read_ascii_stl(const std::string& bytes, const std::string& source) {
  std::istringstream in(bytes);
  detail::TokenReader r(in, source);
  std::string t, name;
  r.whole_line(name);  // "solid NAME"
  Mesh m;
  std::vector<int> facet_lines;
  auto expect = [&](const char* word) {
    if (!r.next(t) || t != word)
      throw InputError(std::string("expected '") + word + "', found '" + t + "'", r.where());
  };
  while (r.next(t)) {
    if (t == "endsolid") break;
    if (t != "facet") throw InputError("expected 'facet' or 'endsolid', found '" + t + "'", r.where());
    facet_lines.push_back(r.line());
    expect("normal");
    for (int c = 0; c < 3; ++c) r.number("a facet normal component");
    expect("outer");
    expect("loop");
    for (int k = 0; k < 3; ++k) {
      expect("vertex");
      const std::string what = "a vertex coordinate of facet " + std::to_string(facet_lines.size());
      const Real x = r.number(what), y = r.number(what), z = r.number(what);  // in this order
      m.vertices.emplace_back(x, y, z);
    }
    expect("endloop");
    expect("endfacet");
    const int b = 3 * static_cast<int>(m.faces.size());
    m.faces.push_back({b, b + 1, b + 2, -1});
  }
  if (m.faces.empty()) throw InputError("ASCII STL holds no facets", {source});
  check_facet_areas(m, facet_lines, source);
  return m;
}

}  // namespace

Mesh read_stl(const std::string& bytes, const std::string& source) {
  Mesh m;
  bool binary = false;
  if (bytes.size() >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    binary = bytes.size() == 84 + 50 * static_cast<size_t>(count);
  }
  if (binary) m = read_binary_stl(bytes, source);
  else if (bytes.compare(0, 5, "solid") == 0) m = read_ascii_stl(bytes, source);
  else throw InputError("neither ASCII STL (starts with 'solid') nor binary STL (84 + 50 n bytes)", {source});
  merge_duplicate_vertices(m);
  return m;
}

void write_stl(const Mesh& m, std::ostream& out, bool binary) {
  std::vector<std::array<int, 3>> triangles;
  for (const auto* faces : {&m.faces, &m.lid_faces})
    for (const Face& f : *faces) {
      triangles.push_back({f[0], f[1], f[2]});
      if (!is_triangle(f)) triangles.push_back({f[0], f[2], f[3]});
    }
  auto normal = [&](const std::array<int, 3>& t) {
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    return n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
  };
  if (binary) {
    char header[80] = {};
    std::snprintf(header, sizeof header, "seaload binary STL");
    out.write(header, 80);
    const uint32_t count = static_cast<uint32_t>(triangles.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : triangles) {
      float rec[12];
      const Vec3 n = normal(t);
      for (int c = 0; c < 3; ++c) rec[c] = static_cast<float>(n[c]);
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = static_cast<float>(m.vertices[t[k]][c]);
      out.write(reinterpret_cast<const char*>(rec), 48);
      const uint16_t attributes = 0;
      out.write(reinterpret_cast<const char*>(&attributes), 2);
    }
    return;
  }
  out << "solid seaload\n" << std::setprecision(12);
  for (const auto& t : triangles) {
    const Vec3 n = normal(t);
    out << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = m.vertices[t[k]];
      out << "      vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid seaload\n";
}

}  // namespace seaload
