#include "bem/influence.hpp"

#include <array>
#include <limits>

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

Influence<Real> rankine_influence(const Collocation& x, const SourcePanel& p, Real image_sign, BemFormulation f, bool self,
                                  bool reference) {
  const Real far_ratio = reference ? std::numeric_limits<Real>::infinity() : 4.0;
  const PanelIntegral direct = rankine(*p.panel, x.point, far_ratio), image = rankine(*p.image, x.point, far_ratio);
  const PanelIntegral bottom = p.bottom ? rankine(*p.bottom, x.point, far_ratio) : PanelIntegral{};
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

// K F(X, V) with F = 2 I - 2 pi i e^V J0 (wave_term.hpp), and K^2 dF/dX, K^2 dF/dV: what every
// point of a panel integral needs, at horizontal distance R and vertical sum z + zeta.
struct WavePoint {
  Complex value, d_dr, d_dz;  // d/dR and d/dz of K F
};
WavePoint wave_point(Real R, Real z_sum, Real K, long long& evaluations) {
  const WaveTerm w = wave_term(K * R, std::min(0.0, K * z_sum));
  ++evaluations;
  // dF/dX = 2 I_X + 2 pi i e^V J1, dF/dV = 2 I_V - 2 pi i e^V J0.
  return {K * Complex(2 * w.value, -2 * pi * w.ev_j0), K * K * Complex(2 * w.d_dx, 2 * pi * w.ev_j1),
          K * K * Complex(2 * w.d_dv, -2 * pi * w.ev_j0)};
}

// Adds weight * (the point's value, its x-gradient) for the horizontal offset (dx, dy) = x - xi.
void accumulate(const WavePoint& p, Real dx, Real dy, Real R, Real weight, WaveSum& out) {
  out.value += weight * p.value;
  if (R > 0) {
    out.gradient[0] += weight * p.d_dr * (dx / R);
    out.gradient[1] += weight * p.d_dr * (dy / R);
  }
  out.gradient[2] += weight * p.d_dz;
}

void add_point(const Vec3& x, const Vec3& xi, Real weight, Real K, WaveSum& out, long long& evaluations) {
  const Real dx = x.x() - xi.x(), dy = x.y() - xi.y(), R = std::sqrt(dx * dx + dy * dy);
  if (R == 0 && x.z() + xi.z() >= 0) return;  // the singular point itself (a polar rule never lands there)
  accumulate(wave_point(R, x.z() + xi.z(), K, evaluations), dx, dy, R, weight, out);
}

// The influence from the sum over the source panel s at collocation x: the source matrix's entry
// and the normal one of the formulation.
Influence<Complex> influence_of(const WaveSum& sum, const Collocation& x, const FlatPanel& s, BemFormulation f) {
  Influence<Complex> out;
  out.source = sum.value;
  const Vec3& m = s.normal;
  if (f == BemFormulation::source) {
    out.normal = x.normal.x() * sum.gradient[0] + x.normal.y() * sum.gradient[1] + x.normal.z() * sum.gradient[2];
  } else {
    // grad_xi of the wave part is (-gx, -gy, gz) of grad_x (it depends on x - xi and z + zeta).
    out.normal = -(-m.x() * sum.gradient[0] - m.y() * sum.gradient[1] + m.z() * sum.gradient[2]);
  }
  return out;
}

// Finite depth: the depth correction is smooth, one point at the panel's centroid.
void add_depth_correction(const Collocation& x, const FlatPanel& s, BemFormulation f, const FiniteDepthCorrection& depth,
                          Influence<Complex>& out) {
  const Vec3& m = s.normal;
  const Real dx = x.point.x() - s.centroid.x(), dy = x.point.y() - s.centroid.y(), R = std::sqrt(dx * dx + dy * dy);
  const FiniteDepthWave c = depth(R, x.point.z(), s.centroid.z());
  const Real cx = R > 0 ? dx / R : 0, cy = R > 0 ? dy / R : 0;
  out.source += s.area * c.value;
  if (f == BemFormulation::source)
    out.normal += s.area * (c.d_dr * (x.normal.x() * cx + x.normal.y() * cy) + c.d_dz * x.normal.z());
  else  // grad_xi = (-dW/dR (dx, dy)/R, dW/dzeta)
    out.normal -= s.area * (-c.d_dr * (m.x() * cx + m.y() * cy) + c.d_dzeta * m.z());
}

// Beyond this many panel diameters from the panel's image the panel is one point at its centroid.
constexpr Real one_point_diameters = 4;

}  // namespace

Influence<Complex> wave_influence(const Collocation& x, const SourcePanel& p, Real K, BemFormulation f, bool self,
                                  const FiniteDepthCorrection* depth, long long& evaluations, bool reference) {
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
  } else if (d > one_point_diameters * s.diameter && !reference) {
    add_point(x.point, s.centroid, s.area, K, sum, evaluations);
  } else {
    // Near the panel's image the gradient grows like the image source's 1/r1: the panel split
    // twice (64 points) there, 4 points a little farther.
    const int levels = reference ? 2 : d > 1.5 * s.diameter ? 0 : 2;
    for_each_quadrature_point(s, levels, [&](const Vec3& xi, Real w) { add_point(x.point, xi, w, K, sum, evaluations); });
  }
  Influence<Complex> out = influence_of(sum, x, s, f);
  if (depth) add_depth_correction(x, s, f, *depth, out);
  return out;
}

bool wave_influence_pair(const Collocation& xa, const SourcePanel& pb, const Collocation& xb, const SourcePanel& pa, Real K,
                         BemFormulation f, const FiniteDepthCorrection* depth, long long& evaluations, Influence<Complex>& ab,
                         Influence<Complex>& ba) {
  const FlatPanel &sa = *pa.panel, &sb = *pb.panel;
  // |x_a - image of b| = |x_b - image of a| (the reflections are isometries and involutions).
  const Real d = (xa.point - pb.image->centroid).norm();
  if (!(d > one_point_diameters * std::max(sa.diameter, sb.diameter))) return false;
  // x_a - M c_b = -M (x_b - M c_a) for a reflection M: the same R and z + zeta, one evaluation.
  const Real dx = xa.point.x() - sb.centroid.x(), dy = xa.point.y() - sb.centroid.y(), R = std::sqrt(dx * dx + dy * dy);
  const Real dx_b = xb.point.x() - sa.centroid.x(), dy_b = xb.point.y() - sa.centroid.y();
  const WavePoint w = wave_point(R, xa.point.z() + sb.centroid.z(), K, evaluations);
  WaveSum sum_ab, sum_ba;
  accumulate(w, dx, dy, R, sb.area, sum_ab);
  accumulate(w, dx_b, dy_b, R, sa.area, sum_ba);
  ab = influence_of(sum_ab, xa, sb, f);
  ba = influence_of(sum_ba, xb, sa, f);
  if (depth) {
    add_depth_correction(xa, sb, f, *depth, ab);
    add_depth_correction(xb, sa, f, *depth, ba);
  }
  return true;
}

}  // namespace seaload::bem_detail
