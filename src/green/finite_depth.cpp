#include "seaload/green/finite_depth.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "green/lagrange_table.hpp"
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
Real dd(Real k, Real nu, Real h) { return (k - nu) - (k + nu) * std::exp(-2 * k * h); }
Real dd_prime(Real k, Real nu, Real h) { return 1 - std::exp(-2 * k * h) + 2 * h * (k + nu) * std::exp(-2 * k * h); }

struct Depth {
  Real z, zeta, nu, h;
  // (k + nu) T / denominator with T's four exponentials, and the z, zeta derivatives.
  Integrand over(Real k, Real denominator) const {
    const Real V = z + zeta;
    const Real a = std::exp(k * V), b = std::exp(k * (z - zeta - 2 * h)), c = std::exp(k * (zeta - z - 2 * h)),
               d = std::exp(-k * (V + 4 * h));
    const Real f = (k + nu) / denominator;
    return {f * (a + b + c + d), f * k * (a + b - c - d), f * k * (a - b + c - d)};
  }
  Integrand finite(Real k) const { return over(k, dd(k, nu, h)); }
  // Residue of (k + nu) T / Dd at k0.
  Integrand residue(Real k0) const { return over(k0, dd_prime(k0, nu, h)); }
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

namespace {

// The depth correction for R < h/2 in two parts, by what they depend on (u = z - zeta):
//   surface part S(R, V): PV Int [(k+nu) e^{kV} (1/Dd - 1/(k-nu)) + (k+nu) e^{-k(V+4h)} / Dd] J0 dk
//                         - i pi (res_S J0(k0 R) - 2 nu e^{nu V} J0(nu R)),
//   separation part U(R, u): PV Int (k+nu) 2 e^{-2kh} cosh(ku) / Dd J0 dk - i pi res_U J0(k0 R),
// W - nu F = S + U (the deep-water integrand g_deep = (k+nu) e^{kV} / (k-nu) taken off, with its
// pole at nu; the finite-depth pole at k0 has residues res_S, res_U). Each part: value, d/dR and
// d/dV (resp. d/du).
struct Part {
  Complex value{0}, d_dr{0}, d_dx{0};
};

template <class Integrand>
Part integrate_part(Real R, Real nu, Real k0, Real slow, Real fast, const Integrand& g, Real res, Real res_x, Real deep,
                    Real deep_x) {
  const Real j0k = std::cyl_bessel_j(0.0, k0 * R), j1k = std::cyl_bessel_j(1.0, k0 * R);
  const Real j0n = std::cyl_bessel_j(0.0, nu * R), j1n = std::cyl_bessel_j(1.0, nu * R);
  Real s = 0, s_r = 0, s_x = 0;
  auto add = [&](Real k, Real w, bool near) {
    const auto [v0, vx0] = g(k);
    const Real j0 = std::cyl_bessel_j(0.0, k * R), j1 = std::cyl_bessel_j(1.0, k * R);
    Real v = v0 * j0, vr = -k * v0 * j1, vx = vx0 * j0;
    if (near) {
      // The poles' singular parts, subtracted on [0, 2 pole]: PV Int_0^{2p} dk / (k - p) = 0.
      if (k < 2 * k0) v -= res * j0k / (k - k0), vr += k0 * res * j1k / (k - k0), vx -= res_x * j0k / (k - k0);
      if (k < 2 * nu) v -= deep * j0n / (k - nu), vr += nu * deep * j1n / (k - nu), vx -= deep_x * j0n / (k - nu);
    }
    s += w * v, s_r += w * vr, s_x += w * vx;
  };
  // Up to p = 2 max(k0, nu): breaks at the ends of the subtracted terms and at 1, 2, 4, ...
  // e-folds of the fastest-falling exponential from k = 0; beyond p, pieces of 1, 2, 4, 8, 8, ...
  // e-folds of the slowest, to 38.
  const Real b1 = 2 * std::min(k0, nu), p = 2 * std::max(k0, nu);
  std::vector<Real> breaks = {0.0, b1, p};
  for (Real k = 1 / fast; k < p; k *= 2) breaks.push_back(k);
  std::sort(breaks.begin(), breaks.end());
  for (size_t i = 0; i + 1 < breaks.size(); ++i)
    if (breaks[i + 1] > breaks[i]) gauss16(breaks[i], breaks[i + 1], [&](Real k, Real w) { add(k, w, true); });
  for (Real folds = 0, width = 1; folds < 38; folds += width, width = std::min(2 * width, 8.0))
    gauss16(p + folds / slow, p + std::min(38.0, folds + width) / slow, [&](Real k, Real w) { add(k, w, false); });
  Part out;
  out.value = Complex(s, -pi * (res * j0k + deep * j0n));
  out.d_dr = Complex(s_r, pi * (k0 * res * j1k + nu * deep * j1n));
  out.d_dx = Complex(s_x, -pi * (res_x * j0k + deep_x * j0n));
  return out;
}

Part surface_part(Real R, Real V, Real nu, Real h, Real k0) {
  auto g = [&](Real k) {
    const Real f = (k + nu) * std::exp(k * V) * (1 / dd(k, nu, h) - 1 / (k - nu)), d = (k + nu) * std::exp(-k * (V + 4 * h)) / dd(k, nu, h);
    return std::pair{f + d, k * (f - d)};
  };
  const Real a0 = std::exp(k0 * V), d0 = std::exp(-k0 * (V + 4 * h)), c = (k0 + nu) / dd_prime(k0, nu, h);
  const Real rd = 2 * nu * std::exp(nu * V);  // residue of g_deep at nu, taken off: -rd
  return integrate_part(R, nu, k0, std::min(2 * h - V, V + 4 * h), std::max(2 * h - V, V + 4 * h), g, c * (a0 + d0),
                        c * k0 * (a0 - d0), -rd, -nu * rd);
}

Part separation_part(Real R, Real u, Real nu, Real h, Real k0) {
  auto g = [&](Real k) {
    const Real e = 2 * (k + nu) * std::exp(-2 * k * h) / dd(k, nu, h);
    return std::pair{e * std::cosh(k * u), e * k * std::sinh(k * u)};
  };
  const Real e0 = 2 * (k0 + nu) * std::exp(-2 * k0 * h) / dd_prime(k0, nu, h);
  return integrate_part(R, nu, k0, 2 * h - std::abs(u), 2 * h + std::abs(u), g, e0 * std::cosh(k0 * u), e0 * k0 * std::sinh(k0 * u),
                        0.0, 0.0);
}

FiniteDepthWave combine(const Part& s, const Part& u) {
  return {s.value + u.value, s.d_dr + u.d_dr, s.d_dx + u.d_dx, s.d_dx - u.d_dx};
}

// John's series less nu F, for R >= h/2: e^{-m_n R} with m_n > (n - 1/2) pi / h is below 1e-10
// after this many terms.
FiniteDepthWave series_correction(Real R, Real z, Real zeta, Real nu, Real h) {
  const int terms = static_cast<int>(std::ceil(23.0 * h / (pi * R))) + 2;
  FiniteDepthWave w = finite_depth_wave_series(R, z, zeta, nu, h, terms);
  const FiniteDepthWave d = deep_wave(R, z + zeta, nu);
  w.value -= d.value, w.d_dr -= d.d_dr, w.d_dz -= d.d_dz, w.d_dzeta -= d.d_dzeta;
  return w;
}

}  // namespace

FiniteDepthWave finite_depth_correction(Real R, Real z, Real zeta, Real nu, Real h) {
  z = std::min(0.0, std::max(-h, z));
  zeta = std::min(0.0, std::max(-h, zeta));
  if (R >= h / 2) return series_correction(R, z, zeta, nu, h);
  const Real k0 = dispersion_roots(nu, h, 0).k0;
  return combine(surface_part(R, z + zeta, nu, h, k0), separation_part(R, z - zeta, nu, h, k0));
}

struct FiniteDepthCorrection::Tables {
  detail::LagrangeTable<Complex, 3> surface, separation;
};

FiniteDepthCorrection::FiniteDepthCorrection(Real nu, Real h) : nu_(nu), h_(h), k0_(dispersion_roots(nu, h, 0).k0) {
  auto t = std::make_shared<Tables>();
  auto& surface_ = t->surface;
  auto& separation_ = t->separation;
  // Smooth on the scale of h: 41 nodes over R < 0.55 h, V in [-2h, 0], u in [0, h] (even in u).
  surface_.a = separation_.a = {0.0, 0.55 * h / 40, 41};
  surface_.b = {-2 * h, 2 * h / 40, 41};
  separation_.b = {0.0, h / 20, 21};
  surface_.resize();
  separation_.resize();
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < surface_.a.n; ++i) {
    const Real R = surface_.a.node(i);
    for (int j = 0; j < surface_.b.n; ++j) {
      const Part p = surface_part(R, std::min(0.0, surface_.b.node(j)), nu, h, k0_);
      surface_.at(i, j) = {p.value, p.d_dr, p.d_dx};
    }
    for (int j = 0; j < separation_.b.n; ++j) {
      const Part p = separation_part(R, std::min(h, separation_.b.node(j)), nu, h, k0_);
      separation_.at(i, j) = {p.value, p.d_dr, p.d_dx};
    }
  }
  tables_ = t;
}

FiniteDepthWave FiniteDepthCorrection::operator()(Real R, Real z, Real zeta) const {
  z = std::min(0.0, std::max(-h_, z));
  zeta = std::min(0.0, std::max(-h_, zeta));
  if (R >= h_ / 2) return series_correction(R, z, zeta, nu_, h_);
  const auto s = tables_->surface.interpolate(R, z + zeta);
  const Real u = z - zeta;
  auto v = tables_->separation.interpolate(R, std::abs(u));
  if (u < 0) v[2] = -v[2];  // U is even in u, its u-derivative odd
  return combine({s[0], s[1], s[2]}, {v[0], v[1], v[2]});
}

FiniteDepthWave finite_depth_wave(Real R, Real z, Real zeta, Real nu, Real h) {
  FiniteDepthWave w = finite_depth_correction(R, z, zeta, nu, h);
  const FiniteDepthWave d = deep_wave(R, std::min(0.0, std::max(-2 * h, z + zeta)), nu);
  w.value += d.value, w.d_dr += d.d_dr, w.d_dz += d.d_dz, w.d_dzeta += d.d_dzeta;
  return w;
}

}  // namespace seaload
