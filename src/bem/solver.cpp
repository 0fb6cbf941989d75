#include "seaload/bem/solver.hpp"

#include <cmath>
#include <functional>

#include "seaload/core/errors.hpp"
#include "seaload/green/rankine.hpp"
#include "seaload/green/wave_term.hpp"

namespace seaload {

namespace {

FlatPanel panel_of(const Mesh& m, const Face& f) {
  std::vector<Vec3> c;
  for (int k = 0; k < corner_count(f); ++k) c.push_back(m.vertices[f[k]]);
  return make_flat_panel(c);
}

// The panel mirrored in the free surface (z -> -z), corners reversed so its normal is the mirror
// image of the original's.
FlatPanel image_of(const FlatPanel& p) {
  std::vector<Vec3> c(p.corners.rbegin(), p.corners.rend());
  for (Vec3& v : c) v.z() = -v.z();
  return make_flat_panel(c);
}

// Generalised normals n_1..6 = (n, (x - r) x n) at a panel.
Vec6 generalised_normal(const FlatPanel& p, const Vec3& ref) {
  Vec6 n;
  n.head<3>() = p.normal;
  n.tail<3>() = (p.centroid - ref).cross(p.normal);
  return n;
}

// Integral over panel p of the wave part K F(X, V) of G and its gradient at x, F = 2 I - 2 pi i e^V J0:
// one point at the centroid far from the panel's image; near it, where the gradient grows like
// the image source's 1/r1, triangles of a fan subdivided `levels` times with a 4-point rule each.
struct WaveIntegral {
  Complex value;
  Eigen::Matrix<Complex, 3, 1> gradient;
};

WaveIntegral wave_part(const FlatPanel& p, const FlatPanel& image, const Vec3& x, Real K) {
  auto add_point = [&](const Vec3& xi, Real weight, WaveIntegral& out) {
    const Real dx = x.x() - xi.x(), dy = x.y() - xi.y(), R = std::hypot(dx, dy);
    const Real X = K * R, V = K * (x.z() + xi.z());
    const WaveTerm w = wave_term(X, V);
    const Real ev = std::exp(V), j0 = std::cyl_bessel_j(0.0, X), j1 = std::cyl_bessel_j(1.0, X);
    out.value += K * weight * Complex(2 * w.value, -2 * pi * ev * j0);
    // dF/dX = 2 I_X + 2 pi i e^V J1, dF/dV = 2 I_V - 2 pi i e^V J0; grad = K^2 (dF/dX (dx, dy)/R, dF/dV).
    const Complex dF_dX(2 * w.d_dx, 2 * pi * ev * j1), dF_dV(2 * w.d_dv, -2 * pi * ev * j0);
    if (R > 0) {
      out.gradient[0] += K * K * weight * dF_dX * dx / R;
      out.gradient[1] += K * K * weight * dF_dX * dy / R;
    }
    out.gradient[2] += K * K * weight * dF_dV;
  };
  WaveIntegral out{Complex(0), Eigen::Matrix<Complex, 3, 1>::Zero()};
  const Real d = (x - image.centroid).norm();
  if (d > 4 * p.diameter) {
    add_point(p.centroid, p.area, out);
    return out;
  }
  const int levels = d > 1.5 * p.diameter ? 0 : 2;
  static const Real w4[4] = {-27.0 / 48, 25.0 / 48, 25.0 / 48, 25.0 / 48};
  static const Real b4[4][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {0.6, 0.2, 0.2}, {0.2, 0.6, 0.2}, {0.2, 0.2, 0.6}};
  std::function<void(const Vec3&, const Vec3&, const Vec3&, int)> triangle = [&](const Vec3& a, const Vec3& b, const Vec3& c, int level) {
    if (level > 0) {
      const Vec3 ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
      triangle(a, ab, ca, level - 1);
      triangle(ab, b, bc, level - 1);
      triangle(ca, bc, c, level - 1);
      triangle(ab, bc, ca, level - 1);
      return;
    }
    const Real area = 0.5 * (b - a).cross(c - a).norm();
    for (int k = 0; k < 4; ++k) add_point(b4[k][0] * a + b4[k][1] * b + b4[k][2] * c, w4[k] * area, out);
  };
  for (size_t t = 1; t + 1 < p.corners.size(); ++t) triangle(p.corners[0], p.corners[t], p.corners[t + 1], levels);
  return out;
}

}  // namespace

FrequencyResult solve_frequency(const Mesh& mesh, Real omega, const BemOptions& o) {
  if (mesh.symmetry.any()) throw Error("solve_frequency: expand the mesh's symmetry first");
  if (!(omega > 0)) throw InputError("the wave frequency must be positive");
  const int N = static_cast<int>(mesh.faces.size());
  std::vector<FlatPanel> panels, images;
  for (const Face& f : mesh.faces) {
    panels.push_back(panel_of(mesh, f));
    images.push_back(image_of(panels.back()));
  }
  const Real K = omega * omega / o.gravity;
  // Influence of a unit source density on panel j at collocation point i (the centroid):
  //   S_ij = Int_j G dS, D_ij = n_i . grad_i Int_j G dS,
  //   G = 1/r + 1/r1 + K (2 I(X, V) - 2 pi i e^V J0(X)), X = K R, V = K (z + zeta),
  // the Rankine parts integrated exactly near the panel, the wave part by quadrature (wave_part).
  // D: the source formulation's normal velocity (n_i . grad_x); P: the potential formulation's
  // dipole term 2 pi delta_ij - Int_j dG/dn_xi, with grad_xi G = (-gx, -gy, gz) of grad_x G for the
  // image and wave parts (they depend on z + zeta) and the solid angle for the direct 1/r part.
  const bool potential = o.formulation == BemFormulation::potential;
  Eigen::MatrixXcd S(N, N), L(N, N);
  // Rows are independent: one thread per block of collocation points (the evaluators are pure).
#pragma omp parallel for schedule(dynamic, 8)
  for (int i = 0; i < N; ++i) {
    const Vec3& x = panels[i].centroid;
    const Vec3& n = panels[i].normal;
    for (int j = 0; j < N; ++j) {
      const PanelIntegral direct = rankine(panels[j], x), image = rankine(images[j], x);
      const WaveIntegral wave = wave_part(panels[j], images[j], x, K);
      S(i, j) = direct.potential + image.potential + wave.value;
      if (!potential) {
        // (Eigen's dot conjugates its left operand: keep the real normal there.)
        L(i, j) = (direct.gradient + image.gradient).dot(n) + n.cast<Complex>().dot(wave.gradient);
        continue;
      }
      const Vec3& m = panels[j].normal;
      // Int_j n_xi . grad_xi (1/r) dS = Omega_j(x) = -n_j . grad_x Int_j 1/r dS; 0 on the panel (PV).
      const Real omega_direct = i == j ? 0.0 : -direct.gradient.dot(m);
      // Image: the dipole of the mirrored panel with its mirrored normal.
      const Real omega_image = -image.gradient.dot(images[j].normal);
      const Complex wave_dn = -m.x() * wave.gradient[0] - m.y() * wave.gradient[1] + m.z() * wave.gradient[2];
      L(i, j) = (i == j ? 2 * pi : 0.0) - omega_direct - omega_image - wave_dn;
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(L);
  // Potentials on the panels for normal velocities v: phi = S sigma with L sigma = v (source), or
  // L phi = -S v (potential).
  auto potentials = [&](const Eigen::MatrixXcd& v) -> Eigen::MatrixXcd {
    if (potential) return lu.solve(-(S * v));
    return S * lu.solve(v);
  };
  FrequencyResult out;
  out.omega = omega;
  // Radiation: d phi_j / dn = n_j (unit velocity of mode j).
  Eigen::MatrixXcd normals(N, 6);
  Eigen::VectorXd areas(N);
  for (int i = 0; i < N; ++i) {
    normals.row(i) = generalised_normal(panels[i], o.reference_point).transpose().cast<Complex>();
    areas[i] = panels[i].area;
  }
  out.radiation_potential = potentials(normals);
  // Force k from mode j: F_k = i omega rho Int phi_j n_k dS = -(i omega A_kj + B_kj) per unit velocity.
  const Eigen::MatrixXcd force = (normals.transpose() * areas.asDiagonal() * out.radiation_potential);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j) {
      out.added_mass(k, j) = -o.water_density * force(k, j).real();
      out.radiation_damping(k, j) = o.water_density * omega * force(k, j).imag();
    }
  // Diffraction: incident potential phi0 = (i g / omega) e^{Kz} e^{-iK(x cos b + y sin b)} (unit amplitude).
  for (Real beta : o.headings_rad) {
    Eigen::VectorXcd phi0(N), dphi0(N);
    for (int i = 0; i < N; ++i) {
      const Vec3& x = panels[i].centroid;
      const Complex e = Complex(0, o.gravity / omega) * std::exp(K * x.z()) *
                        std::exp(Complex(0, -K * (x.x() * std::cos(beta) + x.y() * std::sin(beta))));
      const Vec3 grad_re_k(-K * std::cos(beta), -K * std::sin(beta), 0);  // grad = (i grad_re_k + K e_z) phi0
      phi0[i] = e;
      dphi0[i] = e * (Complex(0, 1) * grad_re_k.dot(panels[i].normal) + K * panels[i].normal.z());
    }
    const Eigen::VectorXcd phi7 = potentials(Eigen::VectorXcd(-dphi0));
    const Complex iwr(0, omega * o.water_density);
    Vec6c fk, fd, fh;
    for (int k = 0; k < 6; ++k) {
      Complex a = 0, b = 0, h = 0;
      for (int i = 0; i < N; ++i) {
        const Complex nk = normals(i, k);
        a += phi0[i] * nk * areas[i];
        b += phi7[i] * nk * areas[i];
        // Haskind: F_k = i omega rho Int (phi0 dphi_k/dn - phi_k dphi0/dn) dS.
        h += (phi0[i] * nk - out.radiation_potential(i, k) * dphi0[i]) * areas[i];
      }
      fk[k] = iwr * a;
      fd[k] = iwr * b;
      fh[k] = iwr * h;
    }
    out.froude_krylov.push_back(fk);
    out.diffraction.push_back(fd);
    out.excitation.push_back(fk + fd);
    out.haskind.push_back(fh);
  }
  return out;
}

}  // namespace seaload
