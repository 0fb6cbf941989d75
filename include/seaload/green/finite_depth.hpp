// The free-surface Green function in water of finite depth h (sea bed z = -h), time factor
// e^{+i omega t}:  G = 1/r + 1/r1 + 1/r2 + W,  r1 and r2 the distances to the images in the free
// surface and in the sea bed, W the
// rest. nu = omega^2 / g. Two independent forms:
//  - the integral (Wehausen & Laitone 1960, eq. 13.18; John 1950), conjugated for e^{+i omega t}:
//      G = 1/r + 1/r2 + 2 PV Int_0^inf (k + nu) e^{-kh} cosh k(z+h) cosh k(zeta+h) / (k sinh kh - nu cosh kh) J0(kR) dk
//          - i pi Res(k0) J0(k0 R),
//    r2 the distance to the image in the sea bed, k0 tanh(k0 h) = nu;
//  - John's eigenfunction series, for R not small against h,
//      G = -pi Res(k0) [Y0(k0 R) + i J0(k0 R)]
//          + 4 sum_n (m_n^2 + nu^2) / (h (m_n^2 + nu^2) - nu) cos m_n(z+h) cos m_n(zeta+h) K0(m_n R),
//    m_n tan(m_n h) = -nu.
#pragma once
#include <complex>
#include <vector>

#include <memory>

#include "seaload/core/types.hpp"

namespace seaload {

// k0 (k0 tanh k0 h = nu) and the first `count` evanescent roots m_n (m tan m h = -nu,
// (n - 1/2) pi / h < m_n < n pi / h), by safeguarded Newton iteration.
struct DispersionRoots {
  Real k0 = 0;
  std::vector<Real> evanescent;
};
DispersionRoots dispersion_roots(Real nu, Real h, int count);

struct FiniteDepthWave {
  Complex value{0};   // W = G - 1/r - 1/r1 - 1/r2 (the sea-bed image 1/r2 is a Rankine part too)
  Complex d_dr{0};    // dW/dR (R horizontal distance)
  Complex d_dz{0};    // dW/dz (field point)
  Complex d_dzeta{0}; // dW/dzeta (source point)
};

// Production evaluator: the infinite-depth wave term nu F (tabulated, wave_term.hpp) plus the
// smooth difference between the depths (finite_depth_correction). z, zeta in [-h, 0].
FiniteDepthWave finite_depth_wave(Real R, Real z, Real zeta, Real nu, Real h);
// W - nu F: by the integral of the difference of the two integrands (32 + 16 n Gauss points)
// for R < h/2, John's series less nu F beyond. Smooth wherever the points are off the sea bed.
FiniteDepthWave finite_depth_correction(Real R, Real z, Real zeta, Real nu, Real h);

// The same correction tabulated for one frequency and depth (R < h/2; John's series beyond, per
// call): the part depending on (R, z + zeta) and the part depending on (R, z - zeta), each on a
// 41 x 41 (21) grid, built in about 0.1 s. Within 1e-5 of finite_depth_correction (tests).
class FiniteDepthCorrection {
 public:
  FiniteDepthCorrection(Real nu, Real h);
  FiniteDepthWave operator()(Real R, Real z, Real zeta) const;
  Real wavenumber() const { return k0_; }

 private:
  struct Tables;
  Real nu_, h_, k0_;
  std::shared_ptr<const Tables> tables_;
};

// Reference: the integral form alone by adaptive quadrature (slow; for tests).
FiniteDepthWave finite_depth_wave_integral(Real R, Real z, Real zeta, Real nu, Real h);
// John's series alone (R > 0), n evanescent terms.
FiniteDepthWave finite_depth_wave_series(Real R, Real z, Real zeta, Real nu, Real h, int terms);

}  // namespace seaload
