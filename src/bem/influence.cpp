#include "bem/influence.hpp"

#include <array>

#include "seaload/green/wave_term.hpp"

namespace seaload::bem_detail {

FlatPanel panel_of(const Mesh& m, const Face& f) {
  std::vector<Vec3> c;
  for (int k = 0; k < corner_count(f); ++k) c.push_back(m.vertices[f[k]]);
  return make_flat_panel(c);
}

FlatPanel reflected(const FlatPanel& p, const Vec3& signs) {
  std::vector<Vec3> c = p.corners;
  for (Vec3& v : c) v = v.cwiseProduct(signs);
  if (signs.prod() < 0) std::reverse(c.begin(), c.end());
  return make_flat_panel(c);
}

FlatPanel reflected_in_horizontal_plane(const FlatPanel& p, Real z0) {
  std::vector<Vec3> c(p.corners.rbegin(), p.corners.rend());
  for (Vec3& v : c) v.z() = 2 * z0 - v.z();
  return make_flat_panel(c);
}

Influence<Real> rankine_influence(const Collocation& x, const SourcePanel& p, Real image_sign, BemFormulation f, bool self) {
  const PanelIntegral direct = rankine(*p.panel, x.point), image = rankine(*p.image, x.point);
  const PanelIntegral bottom = p.bottom ? rankine(*p.bottom, x.point) : PanelIntegral{};
  Influence<Real> out;
  out.source = direct.potential + image_sign * image.potential + bottom.potential;
  if (f == BemFormulation::source) {
    out.normal = (direct.gradient + image_sign * image.gradient + bottom.gradient).dot(x.normal);
    return out;
  }
  // Int_j n_xi . grad_xi (1/r) dS = -n_j . grad_x Int_j 1/r dS (a solid angle); an image is the
  // dipole of the mirrored panel with its mirrored normal. On a lid panel the direct and
  // free-surface image dipoles cancel.
  const bool cancel = p.lid && image_sign > 0;
  const Real direct_dipole = cancel || self ? 0.0 : -direct.gradient.dot(p.panel->normal);
  const Real image_dipole = cancel ? 0.0 : -image_sign * image.gradient.dot(p.image->normal);
  const Real bottom_dipole = p.bottom ? -bottom.gradient.dot(p.bottom->normal) : 0.0;
  out.normal = -(direct_dipole + image_dipole + bottom_dipole);
  return out;
}

namespace {

// Gauss-Legendre on [0, 1], 6 points (A&S 25.4.30).
constexpr std::array<Real, 6> gl6_x = {0.033765242898423975, 0.16939530676686776, 0.38069040695840156,
                                       0.61930959304159844, 0.83060469323313224, 0.96623475710157603};
constexpr std::array<Real, 6> gl6_w = {0.085662246189585173, 0.18038078652406930, 0.23395696728634552,
                                       0.23395696728634552, 0.18038078652406930, 0.085662246189585173};

struct WaveSum {
  Complex value{0};
  Eigen::Matrix<Complex, 3, 1> gradient = Eigen::Matrix<Complex, 3, 1>::Zero();  // grad_x
};

// Adds weight * K F(x, xi) and its x-gradient, F = 2 I - 2 pi i e^V J0 (wave_term.hpp).
void add_point(const Vec3& x, const Vec3& xi, Real weight, Real K, WaveSum& out, long long& evaluations) {
  const Real dx = x.x() - xi.x(), dy = x.y() - xi.y(), R = std::hypot(dx, dy);
  const Real X = K * R, V = std::min(0.0, K * (x.z() + xi.z()));
  if (X == 0 && V == 0) return;  // the singular point itself (a polar rule never lands there)
  const WaveTerm w = wave_term(X, V);
  ++evaluations;
  out.value += K * weight * Complex(2 * w.value, -2 * pi * w.ev_j0);
  // dF/dX = 2 I_X + 2 pi i e^V J1, dF/dV = 2 I_V - 2 pi i e^V J0; grad = K^2 (dF/dX (dx, dy)/R, dF/dV).
  const Complex dF_dX(2 * w.d_dx, 2 * pi * w.ev_j1), dF_dV(2 * w.d_dv, -2 * pi * w.ev_j0);
  if (R > 0) {
    out.gradient[0] += K * K * weight * dF_dX * dx / R;
    out.gradient[1] += K * K * weight * dF_dX * dy / R;
  }
  out.gradient[2] += K * K * weight * dF_dV;
}

}  // namespace

Influence<Complex> wave_influence(const Collocation& x, const SourcePanel& p, Real K, BemFormulation f, bool self,
                                  const FiniteDepthCorrection* depth, long long& evaluations) {
  const FlatPanel& s = *p.panel;
  WaveSum sum;
  const size_t n = s.corners.size();
  const Real d = (x.point - p.image->centroid).norm();
  if (self && p.lid) {
    // The collocation point on the panel at V = 0: F ~ -2 ln(K R); triangles from the point to
    // each edge, r = u (edge point - x), dS = u du dv 2 A, cancel the singularity.
    for (size_t e = 0; e < n; ++e) {
      const Vec3 &a = s.corners[e], &b = s.corners[(e + 1) % n];
      const Real area2 = (a - x.point).cross(b - x.point).norm();
      for (size_t i = 0; i < gl6_x.size(); ++i)
        for (size_t j = 0; j < gl6_x.size(); ++j) {
          const Real u = gl6_x[i], v = gl6_x[j];
          const Vec3 xi = x.point + u * ((1 - v) * a + v * b - x.point);
          add_point(x.point, xi, gl6_w[i] * gl6_w[j] * u * area2, K, sum, evaluations);
        }
    }
  } else if (d > 4 * s.diameter) {
    add_point(x.point, s.centroid, s.area, K, sum, evaluations);
  } else {
    // Near the panel's image the gradient grows like the image source's 1/r1: the panel split
    // twice (64 points) there, 4 points a little farther.
    const int levels = d > 1.5 * s.diameter ? 0 : 2;
    for_each_quadrature_point(s, levels, [&](const Vec3& xi, Real w) { add_point(x.point, xi, w, K, sum, evaluations); });
  }
  Influence<Complex> out;
  out.source = sum.value;
  const Vec3& m = s.normal;
  if (f == BemFormulation::source) {
    out.normal = x.normal.x() * sum.gradient[0] + x.normal.y() * sum.gradient[1] + x.normal.z() * sum.gradient[2];
  } else {
    // grad_xi of the wave part is (-gx, -gy, gz) of grad_x (it depends on x - xi and z + zeta).
    out.normal = -(-m.x() * sum.gradient[0] - m.y() * sum.gradient[1] + m.z() * sum.gradient[2]);
  }
  if (depth) {
    // The depth correction is smooth: one point at the centroid.
    const Real dx = x.point.x() - s.centroid.x(), dy = x.point.y() - s.centroid.y(), R = std::hypot(dx, dy);
    const FiniteDepthWave c = (*depth)(R, x.point.z(), s.centroid.z());
    const Real cx = R > 0 ? dx / R : 0, cy = R > 0 ? dy / R : 0;
    out.source += s.area * c.value;
    if (f == BemFormulation::source)
      out.normal += s.area * (c.d_dr * (x.normal.x() * cx + x.normal.y() * cy) + c.d_dz * x.normal.z());
    else  // grad_xi = (-dW/dR (dx, dy)/R, dW/dzeta)
      out.normal -= s.area * (-c.d_dr * (m.x() * cx + m.y() * cy) + c.d_dzeta * m.z());
  }
  return out;
}

}  // namespace seaload::bem_detail
