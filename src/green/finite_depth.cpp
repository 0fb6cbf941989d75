#include "seaload/green/finite_depth.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/green/wave_term.hpp"

namespace seaload {

DispersionRoots dispersion_roots(Real nu, Real h, int count) {
  if (!(nu > 0) || !(h > 0)) throw NumericalError("dispersion_roots: needs nu > 0 and h > 0");
  DispersionRoots r;
  // k tanh(kh) - nu is increasing in k; k0 lies between nu and nu / tanh(nu h) (and sqrt(nu/h) + nu).
  r.k0 = find_root([&](Real k) { return k * std::tanh(k * h) - nu; }, 0.0, nu / std::tanh(std::min(nu * h, 20.0)) + nu, 1e-15);
  for (int n = 1; n <= count; ++n) {
    // m tan(mh) + nu = 0 on ((n - 1/2) pi/h, n pi/h): tan runs from -inf to 0 there.
    const Real lo = (n - 0.5) * pi / h, hi = n * pi / h;
    const Real eps = 1e-14 * hi;
    r.evanescent.push_back(find_root([&](Real m) { return m * std::tan(m * h) + nu; }, lo + eps, hi - eps, 1e-15 * hi));
  }
  return r;
}

namespace {

// The z, zeta dependence of the finite-depth integrand, 2 N / Delta = (k + nu) T / Dd with
//   T = e^{k V} + e^{k(z - zeta - 2h)} + e^{k(zeta - z - 2h)} + e^{-k(V + 4h)},  V = z + zeta,
//   Dd = (k - nu) - (k + nu) e^{-2kh}
// (cosh k(z+h) cosh k(zeta+h) e^{-kh} / (k sinh kh - nu cosh kh) multiplied out), and its z, zeta
// derivatives.
struct Integrand {
  Real value, d_dz, d_dzeta;
};
struct Depth {
  Real z, zeta, nu, h;
  Integrand finite(Real k, bool with_surface_term = true) const {
    const Real V = z + zeta;
    const Real a = with_surface_term ? std::exp(k * V) : 0.0, b = std::exp(k * (z - zeta - 2 * h)),
               c = std::exp(k * (zeta - z - 2 * h)), d = std::exp(-k * (V + 4 * h));
    const Real f = (k + nu) / ((k - nu) - (k + nu) * std::exp(-2 * k * h));
    return {f * (a + b + c + d), f * k * (a + b - c - d), f * k * (a - b + c - d)};
  }
  Real dd_prime(Real k) const { return 1 - std::exp(-2 * k * h) + 2 * h * (k + nu) * std::exp(-2 * k * h); }
  // Residue of (k + nu) T / Dd at k0, and its z, zeta derivatives.
  Integrand residue(Real k0) const {
    const Real V = z + zeta;
    const Real a = std::exp(k0 * V), b = std::exp(k0 * (z - zeta - 2 * h)), c = std::exp(k0 * (zeta - z - 2 * h)),
               d = std::exp(-k0 * (V + 4 * h));
    const Real f = (k0 + nu) / dd_prime(k0);
    return {f * (a + b + c + d), f * k0 * (a + b - c - d), f * k0 * (a - b + c - d)};
  }
};

// 1/r1 (free-surface image) and 1/r2 (sea-bed image) with their derivatives in R, z, zeta.
struct Images {
  Real r1, r1_r, r1_z, r2, r2_r, r2_z;
};
Images images(Real R, Real z, Real zeta, Real h) {
  const Real v1 = z + zeta, v2 = z + zeta + 2 * h;
  const Real d1 = std::hypot(R, v1), d2 = std::hypot(R, v2);
  return {1 / d1, -R / (d1 * d1 * d1), -v1 / (d1 * d1 * d1), 1 / d2, -R / (d2 * d2 * d2), -v2 / (d2 * d2 * d2)};
}

// Gauss-Legendre, 16 points on [0, 1] (A&S 25.4.30).
constexpr std::array<Real, 8> gl16_x = {0.0052995325041750, 0.0277124884633837, 0.0671843988060841, 0.1222977958224985,
                                        0.1910618777986781, 0.2709916111713863, 0.3591982246103705, 0.4524937450811813};
constexpr std::array<Real, 8> gl16_w = {0.0135762297058770, 0.0311267619693240, 0.0475792558412464, 0.0623144856277669,
                                        0.0747979944082884, 0.0845782596975013, 0.0913017075224618, 0.0947253052275343};

template <class F>
void gauss16(Real a, Real b, F&& f) {
  for (size_t i = 0; i < gl16_x.size(); ++i)
    for (Real x : {gl16_x[i], 1 - gl16_x[i]}) f(a + (b - a) * x, gl16_w[i] * (b - a));
}

}  // namespace

FiniteDepthWave finite_depth_wave_integral(Real R, Real z, Real zeta, Real nu, Real h) {
  if (z > 0 || zeta > 0 || z < -h || zeta < -h) throw NumericalError("finite_depth_wave_integral: points outside the water");
  const Depth dep{z, zeta, nu, h};
  const Real k0 = dispersion_roots(nu, h, 0).k0;
  const Integrand res = dep.residue(k0);
  const Real j0 = std::cyl_bessel_j(0.0, k0 * R), j1 = std::cyl_bessel_j(1.0, k0 * R);
  // PV Int_0^inf g J0 dk = Int_0^{2 k0} [g J0(kR) - res J0(k0 R) / (k - k0)] dk + Int_{2 k0}^inf g J0 dk.
  const Real V = z + zeta;
  const Real top = 2 * k0 + 40 / std::min(-V + 1e-3, 2 * h - std::abs(z - zeta));
  auto pv = [&](auto part, auto residue_part) {
    auto near = [&](Real k) {
      const Real d = k - k0;
      return std::abs(d) < 1e-9 * k0 ? 0.0 : part(k) - residue_part / d;
    };
    Real s = integrate(near, 0.0, k0, 1e-12, 1e-14) + integrate(near, k0, 2 * k0, 1e-12, 1e-14);
    const Real piece = R > 0 ? std::min(top, pi / R) : top;
    for (Real a = 2 * k0; a < top; a += piece) s += integrate(part, a, std::min(top, a + piece), 1e-12, 1e-15);
    return s;
  };
  const Real value = pv([&](Real k) { return dep.finite(k).value * std::cyl_bessel_j(0.0, k * R); }, res.value * j0);
  const Real d_dr = pv([&](Real k) { return -k * dep.finite(k).value * std::cyl_bessel_j(1.0, k * R); }, -k0 * res.value * j1);
  const Real d_dz = pv([&](Real k) { return dep.finite(k).d_dz * std::cyl_bessel_j(0.0, k * R); }, res.d_dz * j0);
  const Real d_dzeta = pv([&](Real k) { return dep.finite(k).d_dzeta * std::cyl_bessel_j(0.0, k * R); }, res.d_dzeta * j0);
  // W = G - 1/r - 1/r1 - 1/r2 = PV Int g J0 - 1/r1 - i pi res J0(k0 R).
  const Images im = images(R, z, zeta, h);
  FiniteDepthWave w;
  w.value = Complex(value - im.r1, -pi * res.value * j0);
  w.d_dr = Complex(d_dr - im.r1_r, pi * k0 * res.value * j1);
  w.d_dz = Complex(d_dz - im.r1_z, -pi * res.d_dz * j0);
  w.d_dzeta = Complex(d_dzeta - im.r1_z, -pi * res.d_dzeta * j0);
  return w;
}

FiniteDepthWave finite_depth_wave_series(Real R, Real z, Real zeta, Real nu, Real h, int terms) {
  if (!(R > 0)) throw NumericalError("finite_depth_wave_series: needs R > 0");
  const DispersionRoots roots = dispersion_roots(nu, h, terms);
  const Real k0 = roots.k0;
  const Integrand res = Depth{z, zeta, nu, h}.residue(k0);
  const Real j0 = std::cyl_bessel_j(0.0, k0 * R), j1 = std::cyl_bessel_j(1.0, k0 * R);
  const Real y0 = std::cyl_neumann(0.0, k0 * R), y1 = std::cyl_neumann(1.0, k0 * R);
  // Propagating mode: -pi res (Y0 + i J0); d/dR (Y0 + i J0) = -k0 (Y1 + i J1).
  Complex value = -pi * res.value * Complex(y0, j0), d_dr = pi * res.value * k0 * Complex(y1, j1);
  Complex d_dz = -pi * res.d_dz * Complex(y0, j0), d_dzeta = -pi * res.d_dzeta * Complex(y0, j0);
  for (Real m : roots.evanescent) {
    const Real c = 4 * (m * m + nu * nu) / (h * (m * m + nu * nu) - nu);
    const Real cz = std::cos(m * (z + h)), cs = std::cos(m * (zeta + h));
    const Real k0m = std::cyl_bessel_k(0.0, m * R), k1m = std::cyl_bessel_k(1.0, m * R);
    value += c * cz * cs * k0m;
    d_dr += -c * cz * cs * m * k1m;
    d_dz += -c * m * std::sin(m * (z + h)) * cs * k0m;
    d_dzeta += -c * cz * m * std::sin(m * (zeta + h)) * k0m;
  }
  // Take the Rankine parts off: W = G - 1/r - 1/r1 - 1/r2.
  const Real dz = z - zeta, r = std::hypot(R, dz);
  const Images im = images(R, z, zeta, h);
  value -= 1 / r + im.r1 + im.r2;
  d_dr -= -R / (r * r * r) + im.r1_r + im.r2_r;
  d_dz -= -dz / (r * r * r) + im.r1_z + im.r2_z;
  d_dzeta -= dz / (r * r * r) + im.r1_z + im.r2_z;
  return {value, d_dr, d_dz, d_dzeta};
}

namespace {

// nu F(nu R, nu V) of the infinite depth (wave_term.hpp) as a FiniteDepthWave:
// dF/dR = nu (2 I_X + 2 pi i e^V J1), dF/dz = dF/dzeta = nu (2 I_V - 2 pi i e^V J0).
FiniteDepthWave deep_wave(Real R, Real V, Real nu) {
  const WaveTerm d = wave_term(nu * R, std::min(0.0, nu * V));
  FiniteDepthWave w;
  w.value = nu * Complex(2 * d.value, -2 * pi * d.ev_j0);
  w.d_dr = nu * nu * Complex(2 * d.d_dx, 2 * pi * d.ev_j1);
  w.d_dz = w.d_dzeta = nu * nu * Complex(2 * d.d_dv, -2 * pi * d.ev_j0);
  return w;
}

}  // namespace

FiniteDepthWave finite_depth_correction(Real R, Real z, Real zeta, Real nu, Real h) {
  z = std::min(0.0, std::max(-h, z));
  zeta = std::min(0.0, std::max(-h, zeta));
  const Real V = z + zeta;
  if (R >= h / 2) {
    // John's series less the deep-water part; e^{-m_n R} with m_n > (n - 1/2) pi / h is below
    // 1e-10 after this many terms.
    const int terms = static_cast<int>(std::ceil(23.0 * h / (pi * R))) + 2;
    FiniteDepthWave w = finite_depth_wave_series(R, z, zeta, nu, h, terms);
    const FiniteDepthWave d = deep_wave(R, V, nu);
    w.value -= d.value, w.d_dr -= d.d_dr, w.d_dz -= d.d_dz, w.d_dzeta -= d.d_dzeta;
    return w;
  }
  // W - W_deep = PV Int (g_h - g_deep) J0 dk - i pi (res_h J0(k0 R) - 2 nu e^{nu V} J0(nu R)), with the
  // deep-water integrand g_deep = (k + nu) e^{kV} / (k - nu): the difference decays like
  // e^{-k (2h - |z - zeta|)}; poles at k0 (residue res_h) and nu (-2 nu e^{nu V}), subtracted on [0, 2p].
  const Depth dep{z, zeta, nu, h};
  const Real k0 = dispersion_roots(nu, h, 0).k0;
  const Integrand res = dep.residue(k0);
  const Real rd = 2 * nu * std::exp(nu * V);  // deep residue; its z and zeta derivatives are nu rd
  const Real j0k = std::cyl_bessel_j(0.0, k0 * R), j1k = std::cyl_bessel_j(1.0, k0 * R);
  const Real j0n = std::cyl_bessel_j(0.0, nu * R), j1n = std::cyl_bessel_j(1.0, nu * R);
  Real s = 0, s_r = 0, s_z = 0, s_zeta = 0;
  auto add = [&](Real k, Real w, bool near) {
    // (g_h - g_deep) with the e^{kV} parts combined: (k+nu) e^{kV} [1/Dd - 1/(k-nu)] + (k+nu)(b+c+d)/Dd.
    const Integrand fh = dep.finite(k, false);
    const Real dd = (k - nu) - (k + nu) * std::exp(-2 * k * h);
    const Real f_surface = (k + nu) * std::exp(k * V) * (1 / dd - 1 / (k - nu));
    const Real g = fh.value + f_surface, gz = fh.d_dz + k * f_surface, gzeta = fh.d_dzeta + k * f_surface;
    const Real j0 = std::cyl_bessel_j(0.0, k * R), j1 = std::cyl_bessel_j(1.0, k * R);
    Real v = g * j0, vr = -k * g * j1, vz = gz * j0, vzeta = gzeta * j0;
    if (near) {
      // PV Int_0^{2p} dk / (k - p) = 0.
      if (k < 2 * k0) {
        v -= res.value * j0k / (k - k0), vr -= -k0 * res.value * j1k / (k - k0);
        vz -= res.d_dz * j0k / (k - k0), vzeta -= res.d_dzeta * j0k / (k - k0);
      }
      if (k < 2 * nu) {
        v += rd * j0n / (k - nu), vr += -nu * rd * j1n / (k - nu);
        vz += nu * rd * j0n / (k - nu), vzeta += nu * rd * j0n / (k - nu);
      }
    }
    s += w * v, s_r += w * vr, s_z += w * vz, s_zeta += w * vzeta;
  };
  // Up to p = 2 max(k0, nu): breaks at the ends of the subtracted pole terms (2 nu, 2 k0) and at
  // 1, 2, 4, ... e-folds of the fastest-falling term from k = 0, where points deep under the
  // surface give sharp exponentials.
  const Real b1 = 2 * std::min(k0, nu), p = 2 * std::max(k0, nu);
  const Real fastest = std::max({-V, 2 * h + std::abs(z - zeta), V + 4 * h});
  std::vector<Real> breaks = {0.0, b1, p};
  for (Real k = 1 / fastest; k < p; k *= 2) breaks.push_back(k);
  std::sort(breaks.begin(), breaks.end());
  for (size_t i = 0; i + 1 < breaks.size(); ++i)
    if (breaks[i + 1] > breaks[i]) gauss16(breaks[i], breaks[i + 1], [&](Real k, Real w) { add(k, w, true); });
  // Beyond, the integrand falls like e^{-rate k}: pieces of 1, 2, 4, 8, 8, ... e-folds.
  const Real rate = 2 * h - std::abs(z - zeta);
  for (Real folds = 0, width = 1; folds < 38; folds += width, width = std::min(2 * width, 8.0))
    gauss16(p + folds / rate, p + std::min(38.0, folds + width) / rate, [&](Real k, Real w) { add(k, w, false); });
  FiniteDepthWave w;
  w.value = Complex(s, -pi * (res.value * j0k - rd * j0n));
  w.d_dr = Complex(s_r, pi * (k0 * res.value * j1k - nu * rd * j1n));
  w.d_dz = Complex(s_z, -pi * (res.d_dz * j0k - nu * rd * j0n));
  w.d_dzeta = Complex(s_zeta, -pi * (res.d_dzeta * j0k - nu * rd * j0n));
  return w;
}

FiniteDepthWave finite_depth_wave(Real R, Real z, Real zeta, Real nu, Real h) {
  FiniteDepthWave w = finite_depth_correction(R, z, zeta, nu, h);
  const FiniteDepthWave d = deep_wave(R, std::min(0.0, std::max(-2 * h, z + zeta)), nu);
  w.value += d.value, w.d_dr += d.d_dr, w.d_dz += d.d_dz, w.d_dzeta += d.d_dzeta;
  return w;
}

}  // namespace seaload
