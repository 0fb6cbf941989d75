#include "bem/solver_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "bem/influence.hpp"

namespace seaload::bem_detail {

namespace {

using Param = std::array<Real, 2>;

Real corner_angle(const Vec3& prev, const Vec3& at, const Vec3& next) {
  const Vec3 u = (prev - at).normalized(), v = (next - at).normalized();
  return std::acos(std::clamp(u.dot(v), -1.0, 1.0));
}

// Per face and corner: the vertex normal seen from that face (the angle-weighted mean of the
// normals of the faces meeting there and of their images in the mirror planes, leaving out those
// across a crease sharper than crease_deg from this face's).
std::vector<std::vector<Vec3>> corner_normals(const Mesh& mesh, const std::vector<FlatPanel>& flat, Real on_plane) {
  constexpr Real crease_deg = 30;
  struct Contribution {
    Vec3 normal;
    Real angle;
  };
  std::vector<std::vector<Contribution>> at(mesh.vertices.size());
  const Real cos_free_surface = std::cos(10.0 * pi / 180);  // n . (its mirror in z = 0): a face within 5 degrees of vertical
  for (size_t fi = 0; fi < mesh.faces.size(); ++fi) {
    const Face& f = mesh.faces[fi];
    const int n = corner_count(f);
    const Vec3& nf = flat[fi].normal;
    for (int k = 0; k < n; ++k) {
      const Vec3& x = mesh.vertices[f[k]];
      const Real angle = corner_angle(mesh.vertices[f[(k + n - 1) % n]], x, mesh.vertices[f[(k + 1) % n]]);
      std::vector<Vec3> mirrors;
      if (mesh.symmetry.about_y0 && std::abs(x.y()) < on_plane) mirrors.push_back(Vec3(1, -1, 1));
      if (mesh.symmetry.about_x0 && std::abs(x.x()) < on_plane) mirrors.push_back(Vec3(-1, 1, 1));
      // The free surface mirrors the flow near a wall-sided waterline; a flared side is a crease there.
      if (std::abs(x.z()) < on_plane && nf.dot(Vec3(nf.x(), nf.y(), -nf.z())) > cos_free_surface) mirrors.push_back(Vec3(1, 1, -1));
      at[f[k]].push_back({nf, angle});
      for (size_t a = 0; a < mirrors.size(); ++a) {
        at[f[k]].push_back({nf.cwiseProduct(mirrors[a]), angle});
        for (size_t b = a + 1; b < mirrors.size(); ++b) at[f[k]].push_back({nf.cwiseProduct(mirrors[a]).cwiseProduct(mirrors[b]), angle});
      }
    }
  }
  const Real cos_crease = std::cos(crease_deg * pi / 180);
  std::vector<std::vector<Vec3>> out(mesh.faces.size());
  for (size_t fi = 0; fi < mesh.faces.size(); ++fi)
    for (int k = 0; k < corner_count(mesh.faces[fi]); ++k) {
      Vec3 sum = Vec3::Zero();
      for (const Contribution& c : at[mesh.faces[fi][k]])
        if (c.normal.dot(flat[fi].normal) >= cos_crease) sum += c.angle * c.normal;
      out[fi].push_back(sum.normalized());
    }
  return out;
}

// The smooth surface over a face: corners and lifted edge midpoints, by the Q8 shape functions
// at (xi, eta) in [-1, 1]^2 (quads) or the T6 ones at barycentric (l1, l2) (triangles).
struct SmoothFace {
  std::vector<Vec3> corner, mid;  // mid[k] between corner k and k + 1
  Vec3 at(const Param& p) const {
    const Real a = p[0], b = p[1];
    Vec3 x = Vec3::Zero();
    if (corner.size() == 3) {
      const Real l[3] = {1 - a - b, a, b};
      for (int k = 0; k < 3; ++k) x += l[k] * (2 * l[k] - 1) * corner[k] + 4 * l[k] * l[(k + 1) % 3] * mid[k];
      return x;
    }
    const Real xi[4] = {-1, 1, 1, -1}, eta[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k) x += 0.25 * (1 + a * xi[k]) * (1 + b * eta[k]) * (a * xi[k] + b * eta[k] - 1) * corner[k];
    return x + 0.5 * (1 - a * a) * (1 - b) * mid[0] + 0.5 * (1 + a) * (1 - b * b) * mid[1] + 0.5 * (1 - a * a) * (1 + b) * mid[2] +
           0.5 * (1 - a) * (1 - b * b) * mid[3];
  }
};

// The parameters of a face's corners.
std::vector<Param> corner_params(int corners) {
  if (corners == 3) return {{{0, 0}}, {{1, 0}}, {{0, 1}}};
  return {{{-1, -1}}, {{1, -1}}, {{1, 1}}, {{-1, 1}}};
}

// Mean distance of the smooth surface from the flat panel through its corners, over the part of
// the face with corner parameters `params` (3 x 3 Gauss points on the bilinear or collapsed map).
Real mean_gap(const SmoothFace& face, const std::vector<Param>& params, const FlatPanel& flat) {
  const Real g[3] = {0.5 - std::sqrt(0.15), 0.5, 0.5 + std::sqrt(0.15)}, w[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  auto param_at = [&](Real u, Real v) -> Param {
    Param p;
    for (int d = 0; d < 2; ++d)
      p[d] = params.size() == 3 ? params[0][d] + u * (params[1][d] - params[0][d]) + u * v * (params[2][d] - params[1][d])
                                : (1 - u) * (1 - v) * params[0][d] + u * (1 - v) * params[1][d] + u * v * params[2][d] + (1 - u) * v * params[3][d];
    return p;
  };
  constexpr Real step = 1e-5;
  Real gap = 0, area = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Real u = g[i], v = g[j];
      const Vec3 du = (face.at(param_at(u + step, v)) - face.at(param_at(u - step, v))) / (2 * step);
      const Vec3 dv = (face.at(param_at(u, v + step)) - face.at(param_at(u, v - step))) / (2 * step);
      const Real dA = w[i] * w[j] * du.cross(dv).norm();
      gap += dA * (face.at(param_at(u, v)) - flat.centroid).dot(flat.normal);
      area += dA;
    }
  return gap / area;
}

}  // namespace

SolverSurface solver_surface(const Mesh& mesh, bool refine_waterline, bool mean_surface) {
  SolverSurface out;
  std::vector<FlatPanel> flat;
  for (const Face& f : mesh.faces) flat.push_back(panel_of(mesh, f));
  if (!refine_waterline && !mean_surface) {
    out.faces = out.unknowns = flat;
    for (const Face& f : mesh.lid_faces) out.lid.push_back(panel_of(mesh, f));
    for (size_t j = 0; j < flat.size(); ++j) out.parent.push_back(static_cast<int>(j));
    out.share.assign(flat.size(), 1.0);
    return out;
  }
  Real size = 0;
  for (const Vec3& v : mesh.vertices) size = std::max(size, v.norm());
  const Real on_plane = 1e-9 * std::max(size, 1.0);
  auto in_free_surface = [&](const Vec3& v) { return std::abs(v.z()) < on_plane; };
  const std::vector<std::vector<Vec3>> normals = corner_normals(mesh, flat, on_plane);

  std::vector<SmoothFace> smooth(mesh.faces.size());
  std::vector<int> waterline_edge(mesh.faces.size(), -1);
  for (size_t fi = 0; fi < mesh.faces.size(); ++fi) {
    const Face& f = mesh.faces[fi];
    const int n = corner_count(f);
    for (int k = 0; k < n; ++k) smooth[fi].corner.push_back(mesh.vertices[f[k]]);
    for (int k = 0; k < n; ++k) {
      const int l = (k + 1) % n;
      const Vec3 &a = smooth[fi].corner[k], &b = smooth[fi].corner[l];
      const Real sagitta = (normals[fi][l] - normals[fi][k]).dot(b - a) / 8;
      Vec3 direction = normals[fi][k] + normals[fi][l];
      if (in_free_surface(a) && in_free_surface(b)) {  // an edge in the free surface stays in it
        direction.z() = 0;
        waterline_edge[fi] = k;
      }
      smooth[fi].mid.push_back(0.5 * (a + b) + sagitta * direction.normalized());
    }
  }

  // The waterline band: panels of the wall (within 20 degrees of vertical) whose top lies within
  // 1.5 waterline-panel heights (the mean height of the panels with an edge in the free surface) of it.
  const Real steep_wall = std::sin(20 * pi / 180);
  Real waterline_height = 0;
  int waterline_panels = 0;
  std::vector<Real> top(mesh.faces.size(), -std::numeric_limits<Real>::infinity());
  for (size_t fi = 0; fi < mesh.faces.size(); ++fi) {
    Real bottom = std::numeric_limits<Real>::infinity();
    for (const Vec3& c : smooth[fi].corner) top[fi] = std::max(top[fi], c.z()), bottom = std::min(bottom, c.z());
    if (waterline_edge[fi] >= 0) {
      waterline_height += top[fi] - bottom;
      ++waterline_panels;
    }
  }
  if (waterline_panels) waterline_height /= waterline_panels;

  // The refined panels as corner points: the mesh's vertices, then the strips' new corners
  // (shared by neighbouring strips: the same edge gives bit-identical points from both faces).
  std::vector<Vec3> points = mesh.vertices;
  std::vector<Vec3> point_normal(points.size(), Vec3::Zero());
  std::vector<char> crease(points.size(), 0);
  std::map<std::array<Real, 3>, int> added;
  auto point_of = [&](const Vec3& x, const Vec3& normal) {
    const auto [it, fresh] = added.insert({{x.x(), x.y(), x.z()}, static_cast<int>(points.size())});
    if (fresh) {
      points.push_back(x);
      point_normal.push_back(normal);
      crease.push_back(0);
    }
    return it->second;
  };
  struct Refined {
    int parent;
    std::vector<Param> params;
    std::vector<int> corners;
  };
  std::vector<Refined> refined;
  for (size_t fi = 0; fi < mesh.faces.size(); ++fi) {
    const Face& f = mesh.faces[fi];
    const int n = corner_count(f), index = static_cast<int>(fi);
    const std::vector<Param> params = corner_params(n);
    for (int k = 0; k < n; ++k) {  // the vertex normal, and whether faces see it differently (a crease)
      Vec3& known = point_normal[f[k]];
      if (known.isZero()) known = normals[fi][k];
      else if (known.dot(normals[fi][k]) < 1 - 1e-12) crease[f[k]] = 1;
    }
    const bool in_band = refine_waterline && waterline_panels && top[fi] > -1.5 * waterline_height &&
                         std::abs(flat[fi].normal.z()) < steep_wall;
    if (!in_band) {
      refined.push_back({index, params, std::vector<int>(f.begin(), f.begin() + n)});
      continue;
    }
    auto midpoint = [&](int a, int b, Param& param) {  // of the edge between corners a and b, on the smooth surface
      param = {0.5 * (params[a][0] + params[b][0]), 0.5 * (params[a][1] + params[b][1])};
      return point_of(smooth[fi].at(param), (normals[fi][a] + normals[fi][b]).normalized());
    };
    if (n == 3) {
      // A triangle: its two edges of the most depth split at their midpoints, a quad and a triangle.
      int e = 0;
      auto depth = [&](int k) { return std::abs(smooth[fi].corner[k].z() - smooth[fi].corner[(k + 1) % 3].z()); };
      for (int k = 1; k < 3; ++k)
        if (depth(k) < depth(e)) e = k;
      const int c0 = e, c1 = (e + 1) % 3, c2 = (e + 2) % 3;
      Param m12, m20;
      const int p12 = midpoint(c1, c2, m12), p20 = midpoint(c2, c0, m20);
      refined.push_back({index, {params[c0], params[c1], m12, m20}, {f[c0], f[c1], p12, p20}});
      refined.push_back({index, {m20, m12, params[c2]}, {p20, p12, f[c2]}});
      continue;
    }
    // A quad: two strips parallel to the edge in the free surface (else the top edge): corners e,
    // e+1 on it, the edges e+1 -> e+2 and e+3 -> e split at their midpoints.
    int e = waterline_edge[fi];
    if (e < 0) {
      e = 0;
      for (int k = 1; k < 4; ++k)
        if (smooth[fi].corner[k].z() + smooth[fi].corner[(k + 1) % 4].z() > smooth[fi].corner[e].z() + smooth[fi].corner[(e + 1) % 4].z()) e = k;
    }
    const int c0 = e, c1 = (e + 1) % 4, c2 = (e + 2) % 4, c3 = (e + 3) % 4;
    Param m12, m30;
    const int p12 = midpoint(c1, c2, m12), p30 = midpoint(c3, c0, m30);
    refined.push_back({index, {params[c0], params[c1], m12, m30}, {f[c0], f[c1], p12, p30}});
    refined.push_back({index, {m30, m12, params[c2], params[c3]}, {p30, p12, f[c2], f[c3]}});
  }

  // Mean surface: each point moved along its normal by the area-weighted mean gap of the refined
  // panels around it; creases, the free surface and the symmetry planes keep their points in them.
  std::vector<Vec3> moved = points;
  if (mean_surface) {
    std::vector<Real> gap_area(points.size(), 0), area(points.size(), 0);
    for (const Refined& r : refined) {
      std::vector<Vec3> c;
      for (int p : r.corners) c.push_back(points[p]);
      const FlatPanel panel = make_flat_panel(c);
      const Real gap = mean_gap(smooth[r.parent], r.params, panel);
      for (int p : r.corners) {
        gap_area[p] += panel.area * gap;
        area[p] += panel.area;
      }
    }
    for (size_t p = 0; p < points.size(); ++p) {
      if (crease[p] || area[p] == 0) continue;
      Vec3 d = point_normal[p] * (gap_area[p] / area[p]);
      if (in_free_surface(points[p])) d.z() = 0;
      if (mesh.symmetry.about_y0 && std::abs(points[p].y()) < on_plane) d.y() = 0;
      if (mesh.symmetry.about_x0 && std::abs(points[p].x()) < on_plane) d.x() = 0;
      moved[p] += d;
    }
  }
  out.faces = flat;
  auto moved_panel = [&](const std::vector<int>& corners) {
    std::vector<Vec3> c;
    for (int p : corners) c.push_back(moved[p]);
    return make_flat_panel(c);
  };
  for (const Face& f : mesh.lid_faces) out.lid.push_back(moved_panel(std::vector<int>(f.begin(), f.begin() + corner_count(f))));
  std::vector<Real> face_area(mesh.faces.size(), 0);
  for (const Refined& r : refined) {
    out.unknowns.push_back(moved_panel(r.corners));
    out.parent.push_back(r.parent);
    face_area[r.parent] += out.unknowns.back().area;
  }
  for (size_t u = 0; u < out.unknowns.size(); ++u) out.share.push_back(out.unknowns[u].area / face_area[out.parent[u]]);
  return out;
}

}  // namespace seaload::bem_detail
