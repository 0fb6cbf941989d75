// Parametric SWATH: two lower hulls (bodies of revolution of circular section) each joined to the
// waterline by one vertical strut. The hull panels on top of each hull stop at the strut's sides,
// where the strut panels start, so the junction line is shared node for node (no slivers).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "mesh/generator_detail.hpp"
#include "mesh/mesh_detail.hpp"
#include "mesh/revolution.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/operations.hpp"

namespace seaload {

namespace {

// Section size as a fraction of the full section at a fraction xi (0: full, 1: tip) of a taper.
Real taper(const std::string& shape, Real xi) {
  xi = std::clamp(xi, 0.0, 1.0);
  if (shape == "ellipsoidal" || shape == "elliptic") return std::sqrt(1.0 - xi * xi);
  if (shape == "parabolic") return 1.0 - xi * xi;
  return 1.0 - xi;  // conical
}

struct SwathGeometry {
  const SwathParameters& p;
  Real R;  // hull radius

  Real x_fwd() const { return p.hull_length / 2; }
  Real x_aft() const { return -p.hull_length / 2; }
  Real strut_fwd() const { return p.strut_x_offset + p.strut_length / 2; }
  Real strut_aft() const { return p.strut_x_offset - p.strut_length / 2; }
  Real axis_z() const { return -(p.draft - R); }

  // Hull radius as a fraction of R at x.
  Real radius_fraction(Real x) const {
    if (x > x_fwd() - p.nose_length) return taper(p.nose_shape, (x - (x_fwd() - p.nose_length)) / p.nose_length);
    if (x < x_aft() + p.tail_length) return taper(p.tail_shape, ((x_aft() + p.tail_length) - x) / p.tail_length);
    return 1.0;
  }
  Real radius(Real x) const { return R * radius_fraction(x); }
  // Strut thickness at x (0 outside the strut).
  Real thickness(Real x) const {
    const Real le = p.strut_end_length;
    if (x > strut_fwd() || x < strut_aft()) return 0.0;
    if (x > strut_fwd() - le) return p.strut_thickness * taper(p.strut_end_shape, (x - (strut_fwd() - le)) / le);
    if (x < strut_aft() + le) return p.strut_thickness * taper(p.strut_end_shape, ((strut_aft() + le) - x) / le);
    return p.strut_thickness;
  }
  bool in_strut(Real x) const {
    const Real eps = 1e-9 * p.hull_length;
    return x >= strut_aft() - eps && x <= strut_fwd() + eps;
  }
};

// Stations along x: between the shape's break points, evenly spaced in the arc length of the
// curve (x, r(x), t(x)/2), so the tapers and the strut ends get stations where the shape turns.
std::vector<Real> stations(const SwathGeometry& g, Real h) {
  const auto& p = g.p;
  std::vector<Real> breaks = {g.x_aft(), g.x_aft() + p.tail_length, g.x_fwd() - p.nose_length, g.x_fwd(),
                              g.strut_aft(), g.strut_aft() + p.strut_end_length, g.strut_fwd() - p.strut_end_length,
                              g.strut_fwd()};
  std::sort(breaks.begin(), breaks.end());
  const Real eps = 1e-9 * p.hull_length;
  breaks.erase(std::unique(breaks.begin(), breaks.end(), [eps](Real a, Real b) { return b - a < eps; }), breaks.end());
  std::vector<Real> xs;
  for (size_t b = 0; b + 1 < breaks.size(); ++b) {
    const Real x0 = breaks[b], x1 = breaks[b + 1];
    // Arc length on a grid clustered at both ends, where a taper's slope is steepest.
    const int M = 400;
    std::vector<Real> x(M + 1), s(M + 1, 0.0);
    for (int i = 0; i <= M; ++i) x[i] = x0 + (x1 - x0) * 0.5 * (1 - std::cos(pi * i / M));
    for (int i = 1; i <= M; ++i)
      s[i] = s[i - 1] + std::sqrt(std::pow(x[i] - x[i - 1], 2) + std::pow(g.radius(x[i]) - g.radius(x[i - 1]), 2) +
                                  std::pow(0.5 * (g.thickness(x[i]) - g.thickness(x[i - 1])), 2));
    const int n = std::max(1, static_cast<int>(std::lround(s[M] / h)));
    xs.push_back(x0);
    for (int k = 1; k < n; ++k) {
      const Real target = s[M] * k / n;
      const int i = static_cast<int>(std::lower_bound(s.begin(), s.end(), target) - s.begin());
      const Real f = (target - s[i - 1]) / (s[i] - s[i - 1]);
      xs.push_back(x[i - 1] + f * (x[i] - x[i - 1]));
    }
  }
  xs.push_back(breaks.back());
  return xs;
}

Mesh swath_mesh(const SwathParameters& p, Real R, Real h) {
  const SwathGeometry g{p, R};
  const std::vector<Real> xs = stations(g, h);
  const Real zh = g.axis_z();
  // Half of one hull (y >= 0 of its own centreplane), in hull-local y.
  const Real full_gap = std::asin(p.strut_thickness / (2 * R));
  const int strut_segments = std::max(2, detail::arc_segments(R * (pi - full_gap), h));
  std::vector<detail::Ring> rings;
  for (Real x : xs) {
    const Real r = g.radius(x);
    // At least two segments per half section: one would put all its nodes on the hull's
    // centreplane, and the mirrored half would repeat the same flat panel.
    detail::Ring ring{x, r, 0.0, pi, std::max(2, detail::arc_segments(r * pi, h))};
    if (g.in_strut(x)) {
      const Real t = g.thickness(x);
      if (t / 2 >= r) {
        std::ostringstream s;
        s << "the strut (thickness " << t << " m) is wider than the hull (diameter " << 2 * r << " m) at x = " << x
          << " m";
        throw InputError(s.str());
      }
      ring.angle_begin = std::asin(t / (2 * r));  // the hull surface ends at the strut's side
      ring.segments = strut_segments;
    }
    rings.push_back(ring);
  }
  Mesh m;
  detail::add_ring_surface(
      m, rings, [zh](Real x, Real r, Real a) { return Vec3(x, r * std::sin(a), zh + r * std::cos(a)); }, m.faces);
  // Strut side y = t(x)/2, from the junction with the hull up to the waterline.
  const Real full_height = -(zh + std::sqrt(R * R - p.strut_thickness * p.strut_thickness / 4));
  const int nz = std::max(1, static_cast<int>(std::lround(full_height / h)));
  std::vector<int> previous;
  for (Real x : xs) {
    if (!g.in_strut(x)) continue;
    const Real r = g.radius(x), t = g.thickness(x);
    const Real z_junction = zh + std::sqrt(r * r - t * t / 4);
    std::vector<int> column;
    for (int k = 0; k <= nz; ++k) {
      column.push_back(static_cast<int>(m.vertices.size()));
      m.vertices.emplace_back(x, t / 2, k == nz ? 0.0 : z_junction * (1.0 - static_cast<Real>(k) / nz));
    }
    if (!previous.empty())
      for (int k = 0; k < nz; ++k) m.faces.push_back({previous[k], column[k], column[k + 1], previous[k + 1]});
    previous = column;
  }
  detail::append_mirror(m, 1);  // the other half of the hull and strut
  merge_duplicate_vertices(m);
  for (Vec3& v : m.vertices) v.y() += p.hull_spacing / 2;  // port hull
  detail::append_mirror(m, 1);                             // starboard hull
  detail::finish_generated(m);
  return m;
}

void validate(const SwathParameters& p) {
  detail::require_positive(p.hull_length, "hull_length");
  detail::require_positive(p.nose_length, "nose_length");
  detail::require_positive(p.tail_length, "tail_length");
  detail::require_positive(p.hull_spacing, "hull_spacing");
  detail::require_positive(p.draft, "draft");
  detail::require_positive(p.strut_length, "strut_length");
  detail::require_positive(p.strut_thickness, "strut_thickness");
  detail::require_positive(p.strut_end_length, "strut_end_length");
  if (p.hull_diameter != 0) detail::require_positive(p.hull_diameter, "hull_diameter");
  else detail::require_positive(p.target_displacement, "target_displacement (needed when hull_diameter is 0)");
  for (const auto& [name, shape] : {std::pair{"nose_shape", p.nose_shape}, std::pair{"tail_shape", p.tail_shape}})
    if (shape != "ellipsoidal" && shape != "parabolic" && shape != "conical")
      throw InputError(std::string(name) + " must be ellipsoidal, parabolic or conical, found '" + shape + "'");
  if (p.strut_end_shape != "elliptic" && p.strut_end_shape != "parabolic")
    throw InputError("strut_end_shape must be elliptic or parabolic, found '" + p.strut_end_shape + "'");
  if (p.nose_length + p.tail_length > p.hull_length)
    throw InputError("nose_length + tail_length exceed hull_length");
  if (2 * p.strut_end_length > p.strut_length) throw InputError("2 strut_end_length exceed strut_length");
  if (std::abs(p.strut_x_offset) + p.strut_length / 2 > p.hull_length / 2)
    throw InputError("the strut (strut_length, strut_x_offset) reaches beyond the hull's ends");
  if (p.hull_diameter > 0 && p.hull_diameter >= p.draft)
    throw InputError("hull_diameter must be less than the draft (the strut needs height)");
  if (p.hull_diameter > 0 && p.hull_diameter >= p.hull_spacing) throw InputError("the hulls overlap: hull_diameter >= hull_spacing");
}

// Smallest hull radius whose surface stays outside the strut's sides along the whole strut.
Real minimum_radius(const SwathParameters& p) {
  const SwathGeometry unit{p, 1.0};
  Real r_min = p.strut_thickness / 2;
  for (int i = 0; i <= 2000; ++i) {
    const Real x = unit.strut_aft() + p.strut_length * i / 2000.0;
    const Real f = unit.radius_fraction(x);
    if (f > 0) r_min = std::max(r_min, unit.thickness(x) / (2 * f));
  }
  return 1.02 * r_min;
}

// Hull radius whose mesh at panel size h displaces the target volume (bisection; the volume
// grows with the radius).
Real radius_for_displacement(const SwathParameters& p, Real h) {
  Real lo = minimum_radius(p), hi = 0.49 * std::min(p.draft, p.hull_spacing);
  if (lo >= hi) throw InputError("no hull diameter fits: the strut is too thick for the draft and spacing");
  auto volume = [&](Real R) { return enclosed_volume(swath_mesh(p, R, h)); };
  const Real v_lo = volume(lo), v_hi = volume(hi);
  if (p.target_displacement < v_lo || p.target_displacement > v_hi) {
    std::ostringstream s;
    s << "target_displacement " << p.target_displacement << " m^3 cannot be met: hull diameters from " << 2 * lo
      << " to " << 2 * hi << " m give " << v_lo << " to " << v_hi << " m^3";
    throw InputError(s.str());
  }
  for (int it = 0; it < 60 && hi - lo > 1e-9 * hi; ++it) {
    const Real mid = 0.5 * (lo + hi);
    (volume(mid) < p.target_displacement ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

GeneratedSwath generate_swath(const SwathParameters& p, const MeshDensity& density) {
  validate(p);
  auto count_at = [&](Real R) {
    return [&p, R](Real h) { return static_cast<int>(swath_mesh(p, R, h).faces.size()); };
  };
  Real R = p.hull_diameter / 2, h = density.panel_size;
  if (R > 0) {
    h = detail::resolve_panel_size(density, p.hull_length, count_at(R));
  } else {
    // Radius at a first panel size, the panel size at that radius, then the radius again.
    const Real first_h = h > 0 ? h : std::sqrt(2 * (pi * p.draft * p.hull_length) / std::max(density.target_panels, 1));
    R = radius_for_displacement(p, first_h);
    h = detail::resolve_panel_size(density, p.hull_length, count_at(R));
    R = radius_for_displacement(p, h);
  }
  GeneratedSwath out;
  out.mesh = swath_mesh(p, R, h);
  out.hull_diameter = 2 * R;
  out.displacement = enclosed_volume(out.mesh);
  return out;
}

}  // namespace seaload
