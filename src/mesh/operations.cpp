#include "seaload/mesh/operations.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "mesh/mesh_detail.hpp"
#include "mesh/point_index.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/progress.hpp"

namespace seaload {

namespace {

Real mesh_size(const Mesh& m) {
  if (m.vertices.empty()) return 1.0;
  Vec3 lo = m.vertices[0], hi = m.vertices[0];
  for (const Vec3& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Real d = (hi - lo).norm();
  return d > 0 ? d : 1.0;
}

Real geometric_tolerance(const Mesh& m) { return 1e-6 * mesh_size(m); }

std::string point_str(const Vec3& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

// Drops vertices no face uses and renumbers.
void remove_unused_vertices(Mesh& m) {
  std::vector<int> used(m.vertices.size(), -1);
  std::vector<Vec3> kept;
  auto renumber = [&](std::vector<Face>& faces) {
    for (Face& f : faces)
      for (int i = 0; i < corner_count(f); ++i) {
        if (used[f[i]] < 0) {
          used[f[i]] = static_cast<int>(kept.size());
          kept.push_back(m.vertices[f[i]]);
        }
        f[i] = used[f[i]];
      }
  };
  renumber(m.faces);
  renumber(m.lid_faces);
  m.vertices = std::move(kept);
}

// Removes repeated corners (a quad with two equal corners becomes a triangle); false when
// fewer than three distinct corners remain.
bool simplify_face(Face& f) {
  std::vector<int> c;
  for (int i = 0; i < corner_count(f); ++i)
    if (c.empty() || c.back() != f[i]) c.push_back(f[i]);
  while (c.size() > 1 && c.front() == c.back()) c.pop_back();
  if (c.size() < 3) return false;
  f = {c[0], c[1], c[2], c.size() == 4 ? c[3] : -1};
  return true;
}

// For each undirected edge, the faces using it and whether each runs it low -> high index.
struct EdgeUse {
  int face;
  bool forward;
};
std::map<std::pair<int, int>, std::vector<EdgeUse>> edge_map(const std::vector<Face>& faces) {
  std::map<std::pair<int, int>, std::vector<EdgeUse>> edges;
  for (int fi = 0; fi < static_cast<int>(faces.size()); ++fi) {
    const Face& f = faces[fi];
    const int n = corner_count(f);
    for (int i = 0; i < n; ++i) {
      const int a = f[i], b = f[(i + 1) % n];
      edges[{std::min(a, b), std::max(a, b)}].push_back({fi, a < b});
    }
  }
  return edges;
}

// Connected parts of the surface (faces joined through shared edges): component index per face.
std::vector<int> face_components(const std::vector<Face>& faces, int* count) {
  std::vector<int> parent(faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [edge, uses] : edge_map(faces))
    for (size_t k = 1; k < uses.size(); ++k) parent[root(uses[k].face)] = root(uses[0].face);
  std::map<int, int> ids;
  std::vector<int> comp(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    const int r = root(static_cast<int>(i));
    comp[i] = ids.emplace(r, static_cast<int>(ids.size())).first->second;
  }
  if (count) *count = static_cast<int>(ids.size());
  return comp;
}

}  // namespace

namespace detail {

Face flipped(const Face& f) {
  return is_triangle(f) ? Face{f[2], f[1], f[0], -1} : Face{f[3], f[2], f[1], f[0]};
}

void append_mirror(Mesh& m, int axis) {
  const int nv = static_cast<int>(m.vertices.size());
  for (int i = 0; i < nv; ++i) {
    Vec3 v = m.vertices[i];
    v[axis] = -v[axis];
    m.vertices.push_back(v);
  }
  auto mirror_faces = [nv](std::vector<Face>& faces) {
    const size_t nf = faces.size();
    for (size_t i = 0; i < nf; ++i) {
      Face f = faces[i];
      for (int k = 0; k < corner_count(f); ++k) f[k] += nv;
      faces.push_back(flipped(f));
    }
  };
  mirror_faces(m.faces);
  mirror_faces(m.lid_faces);
}

}  // namespace detail

// Volume contribution of a face: the integral of z n_z over its triangles (exact for flat triangles).
static Real face_volume_z(const Mesh& m, const Face& f) {
  Real v = 0;
  for_each_surface_triangle(m, f, [&](const Vec3& a, const Vec3& b, const Vec3& c, Real w) {
    v += w * 0.5 * (b - a).cross(c - a).z() * (a.z() + b.z() + c.z()) / 3.0;
  });
  return v;
}

Real enclosed_volume(const Mesh& m) {
  Real v = 0;
  for (const Face& f : m.faces) v += face_volume_z(m, f);
  return v;
}

void merge_duplicate_vertices(Mesh& m, Real tolerance) {
  if (tolerance < 0) tolerance = geometric_tolerance(m);
  detail::PointIndex index(tolerance);
  std::vector<int> map(m.vertices.size());
  std::vector<Vec3> merged;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    int j = index.find(m.vertices[i]);
    if (j < 0) {
      j = index.insert(m.vertices[i]);
      merged.push_back(m.vertices[i]);
    }
    map[i] = j;
  }
  m.vertices = std::move(merged);
  auto remap = [&](std::vector<Face>& faces) {
    std::vector<Face> out;
    for (Face f : faces) {
      for (int i = 0; i < corner_count(f); ++i) f[i] = map[f[i]];
      if (simplify_face(f)) out.push_back(f);
    }
    faces = std::move(out);
  };
  remap(m.faces);
  remap(m.lid_faces);
  remove_unused_vertices(m);
}

int clip_at_waterline(Mesh& m) {
  const Real tol = geometric_tolerance(m);
  for (Vec3& v : m.vertices)
    if (std::abs(v.z()) < tol) v.z() = 0;
  std::map<std::pair<int, int>, int> crossing;  // waterline vertex on an edge, shared by both panels
  auto waterline_vertex = [&](int a, int b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = crossing.find(key);
    if (it != crossing.end()) return it->second;
    const Vec3 &pa = m.vertices[a], &pb = m.vertices[b];
    Vec3 p = pa + (pb - pa) * (pa.z() / (pa.z() - pb.z()));
    p.z() = 0;
    m.vertices.push_back(p);
    const int idx = static_cast<int>(m.vertices.size()) - 1;
    crossing[key] = idx;
    return idx;
  };
  std::vector<Face> kept;
  int changed = 0;
  for (const Face& f : m.faces) {
    const int n = corner_count(f);
    bool any_above = false, any_below = false;
    for (int i = 0; i < n; ++i) {
      any_above |= m.vertices[f[i]].z() > 0;
      any_below |= m.vertices[f[i]].z() < 0;
    }
    if (!any_above && !any_below) {  // lies in the free surface: interior lid
      m.lid_faces.push_back(f);
      ++changed;
      continue;
    }
    if (!any_above) {
      kept.push_back(f);
      continue;
    }
    ++changed;
    if (!any_below) continue;
    // Sutherland-Hodgman clip of the polygon against z <= 0.
    std::vector<int> poly;
    for (int i = 0; i < n; ++i) {
      const int a = f[i], b = f[(i + 1) % n];
      const Real za = m.vertices[a].z(), zb = m.vertices[b].z();
      if (za <= 0) poly.push_back(a);
      if ((za < 0 && zb > 0) || (za > 0 && zb < 0)) poly.push_back(waterline_vertex(a, b));
    }
    // A clipped quad may become a pentagon: split into a quad and a triangle.
    if (poly.size() == 3) kept.push_back({poly[0], poly[1], poly[2], -1});
    else if (poly.size() == 4) kept.push_back({poly[0], poly[1], poly[2], poly[3]});
    else if (poly.size() == 5) {
      kept.push_back({poly[0], poly[1], poly[2], poly[3]});
      kept.push_back({poly[0], poly[3], poly[4], -1});
    }
  }
  m.faces = std::move(kept);
  remove_unused_vertices(m);
  return changed;
}

int orient_normals(Mesh& m) {
  const auto edges = edge_map(m.faces);
  std::vector<std::vector<std::pair<int, std::pair<int, int>>>> neighbours(m.faces.size());
  for (const auto& [edge, uses] : edges)
    if (uses.size() == 2) {
      neighbours[uses[0].face].push_back({uses[1].face, edge});
      neighbours[uses[1].face].push_back({uses[0].face, edge});
    }
  auto runs_forward = [&](const Face& f, const std::pair<int, int>& e) {
    const int n = corner_count(f);
    for (int i = 0; i < n; ++i)
      if (f[i] == e.first && f[(i + 1) % n] == e.second) return true;
    return false;
  };
  // Breadth-first walk: a neighbour must run the shared edge the other way.
  int flips = 0;
  std::vector<char> seen(m.faces.size(), 0);
  std::vector<int> component(m.faces.size(), -1);
  int ncomp = 0;
  for (size_t start = 0; start < m.faces.size(); ++start) {
    if (seen[start]) continue;
    std::vector<int> queue{static_cast<int>(start)};
    seen[start] = 1;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int fi = queue[q];
      component[fi] = ncomp;
      for (const auto& [nb, e] : neighbours[fi]) {
        if (seen[nb]) continue;
        seen[nb] = 1;
        if (runs_forward(m.faces[fi], e) == runs_forward(m.faces[nb], e)) {
          m.faces[nb] = detail::flipped(m.faces[nb]);
          ++flips;
        }
        queue.push_back(nb);
      }
    }
    ++ncomp;
  }
  // Each part must enclose a positive volume with the waterplane: otherwise its normals point inwards.
  std::vector<Real> volume(ncomp, 0.0);
  for (size_t i = 0; i < m.faces.size(); ++i) volume[component[i]] += face_volume_z(m, m.faces[i]);
  for (size_t i = 0; i < m.faces.size(); ++i)
    if (volume[component[i]] < 0) {
      m.faces[i] = detail::flipped(m.faces[i]);
      ++flips;
    }
  return flips;
}

namespace {
bool has_mirror_twins(const Mesh& m, int axis) {
  const Real tol = 1e-5 * mesh_size(m);
  const auto geo = panel_geometries(m, m.faces);
  detail::PointIndex index(tol);
  for (const auto& g : geo) index.insert(g.centroid);
  for (const auto& g : geo) {
    Vec3 c = g.centroid;
    c[axis] = -c[axis];
    const int j = index.find(c);
    if (j < 0 || std::abs(geo[j].area - g.area) > 1e-6 * std::max(g.area, 1e-30) + tol * tol) return false;
  }
  return !geo.empty();
}
}  // namespace

Symmetry detect_symmetry(const Mesh& m) {
  Symmetry s;
  if (m.symmetry.any()) return m.symmetry;
  s.about_x0 = has_mirror_twins(m, 0);
  s.about_y0 = has_mirror_twins(m, 1);
  return s;
}

Mesh keep_symmetric_part(const Mesh& mesh, Symmetry planes) {
  if (mesh.symmetry.any()) throw InputError("mesh already holds only a symmetric part");
  const Symmetry found = detect_symmetry(mesh);
  if (planes.about_y0 && !found.about_y0) throw InputError("mesh is not symmetric about y = 0: cannot keep the half");
  if (planes.about_x0 && !found.about_x0) throw InputError("mesh is not symmetric about x = 0: cannot keep the quarter");
  const Real tol = geometric_tolerance(mesh);
  Mesh out = mesh;
  auto keep = [&](const std::vector<Face>& faces) {
    std::vector<Face> kept;
    for (const Face& f : faces) {
      bool keep = true;
      for (int axis : {0, 1}) {
        if (!(axis == 0 ? planes.about_x0 : planes.about_y0)) continue;
        bool below = false, above = false;
        for (int i = 0; i < corner_count(f); ++i) {
          below |= mesh.vertices[f[i]][axis] < -tol;
          above |= mesh.vertices[f[i]][axis] > tol;
        }
        if (below && above) throw InputError("a panel straddles a symmetry plane: cannot split the mesh there");
        keep &= !below;
      }
      if (keep) kept.push_back(f);
    }
    return kept;
  };
  out.faces = keep(mesh.faces);
  out.lid_faces = keep(mesh.lid_faces);
  out.symmetry = planes;
  remove_unused_vertices(out);
  return out;
}

Mesh expand_symmetry(const Mesh& mesh) {
  Mesh m = mesh;
  if (m.symmetry.about_x0) detail::append_mirror(m, 0);
  if (m.symmetry.about_y0) detail::append_mirror(m, 1);
  m.symmetry = {};
  merge_duplicate_vertices(m);
  return m;
}

std::vector<OpenEdge> open_edges(const Mesh& m) {
  const Real tol = geometric_tolerance(m);
  std::vector<OpenEdge> open;
  for (const auto& [edge, uses] : edge_map(m.faces)) {
    if (uses.size() != 1) continue;
    const Vec3 &a = m.vertices[edge.first], &b = m.vertices[edge.second];
    auto on_plane = [&](int axis) { return std::abs(a[axis]) < tol && std::abs(b[axis]) < tol; };
    if (on_plane(2)) continue;  // waterline
    if (m.symmetry.about_x0 && on_plane(0)) continue;
    if (m.symmetry.about_y0 && on_plane(1)) continue;
    open.push_back({a, b});
  }
  return open;
}

void require_watertight(const Mesh& m, const std::string& source) {
  const auto open = open_edges(m);
  if (open.empty()) return;
  throw InputError("the wetted surface is not closed by the waterplane: " + std::to_string(open.size()) +
                       " open edge(s) away from z = 0, the first between " + point_str(open[0].a) + " and " +
                       point_str(open[0].b),
                   {source});
}

void require_valid_panels(const Mesh& m, const std::string& source) {
  for (size_t i = 0; i < m.vertices.size(); ++i)
    if (!m.vertices[i].allFinite())
      throw InputError("vertex " + std::to_string(i + 1) + " has a non-finite coordinate", {source});
  const Real size = mesh_size(m);
  auto check = [&](const std::vector<Face>& faces, const char* what) {
    for (size_t i = 0; i < faces.size(); ++i) {
      for (int k = 0; k < corner_count(faces[i]); ++k)
        if (faces[i][k] < 0 || faces[i][k] >= static_cast<int>(m.vertices.size()))
          throw InputError(std::string(what) + " " + std::to_string(i + 1) + " refers to a vertex that does not exist",
                           {source});
      if (panel_geometry(m, faces[i]).area <= 1e-12 * size * size)
        throw InputError(std::string(what) + " " + std::to_string(i + 1) + " at " +
                             point_str(panel_geometry(m, faces[i]).centroid) + " has zero area",
                         {source});
    }
  };
  check(m.faces, "panel");
  check(m.lid_faces, "lid panel");
}

void require_distinct_panels(const Mesh& m, const std::string& source) {
  // Two panels on the same corners (in any order) are one surface counted twice: the influence
  // matrix of the panel solver would be singular.
  std::map<std::vector<int>, size_t> seen;
  for (size_t i = 0; i < m.faces.size(); ++i) {
    std::vector<int> corners(m.faces[i].begin(), m.faces[i].begin() + corner_count(m.faces[i]));
    std::sort(corners.begin(), corners.end());
    const auto [it, fresh] = seen.emplace(corners, i);
    if (!fresh)
      throw InputError("panels " + std::to_string(it->second + 1) + " and " + std::to_string(i + 1) + " at " +
                           point_str(panel_geometry(m, m.faces[i]).centroid) + " have the same corners (a duplicate panel)",
                       {source});
  }
}

MeshQuality mesh_quality(const Mesh& m) {
  MeshQuality q;
  const auto geo = panel_geometries(m, m.faces);
  q.panels = static_cast<int>(m.faces.size());
  q.lid_panels = static_cast<int>(m.lid_faces.size());
  if (geo.empty()) return q;
  std::vector<Real> areas;
  q.min_aspect_ratio = geo[0].aspect_ratio;
  for (size_t i = 0; i < geo.size(); ++i) {
    (is_triangle(m.faces[i]) ? q.triangles : q.quads)++;
    areas.push_back(geo[i].area);
    q.min_aspect_ratio = std::min(q.min_aspect_ratio, geo[i].aspect_ratio);
    q.max_aspect_ratio = std::max(q.max_aspect_ratio, geo[i].aspect_ratio);
    q.max_warp = std::max(q.max_warp, geo[i].warp);
  }
  std::sort(areas.begin(), areas.end());
  q.min_area = areas.front();
  q.max_area = areas.back();
  q.median_area = areas[areas.size() / 2];
  face_components(m.faces, &q.components);
  return q;
}

PreparationReport prepare_wetted_mesh(Mesh& m, const std::string& source, bool require_closed) {
  PreparationReport report;
  require_valid_panels(m, source);
  merge_duplicate_vertices(m);
  require_distinct_panels(m, source);
  report.panels_clipped = clip_at_waterline(m);
  if (m.faces.empty()) throw InputError("no panel lies below the free surface z = 0", {source});
  report.normals_flipped = orient_normals(m);
  if (report.normals_flipped > 0)
    log_warning(source + ": " + std::to_string(report.normals_flipped) + " of " + std::to_string(m.faces.size()) +
                " panel normals pointed into the body; they were flipped to point into the fluid");
  if (require_closed) require_watertight(m, source);
  report.open_edges = open_edges(m);
  return report;
}

}  // namespace seaload
