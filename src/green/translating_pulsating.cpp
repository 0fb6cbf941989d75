#include "seaload/green/translating_pulsating.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "seaload/core/errors.hpp"

namespace seaload {

namespace {

using Terms = Eigen::Matrix<Complex, 5, 1>;  // value, d/dx, d/dy, d/dz, d2/dx2

// Gauss-Legendre, 16 points on [-1, 1] (A&S 25.4.30), the positive half.
constexpr std::array<Real, 8> gl16_x = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                        0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
constexpr std::array<Real, 8> gl16_w = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                        0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};

// Int_a^b f by 16-point Gauss-Legendre on `pieces` equal parts.
template <class F>
Terms gauss(Real a, Real b, int pieces, const F& f) {
  Terms sum = Terms::Zero();
  const Real h = (b - a) / pieces;
  for (int p = 0; p < pieces; ++p) {
    const Real mid = a + (p + 0.5) * h, half = 0.5 * h;
    for (size_t i = 0; i < gl16_x.size(); ++i) sum += gl16_w[i] * half * (f(mid - half * gl16_x[i]) + f(mid + half * gl16_x[i]));
  }
  return sum;
}

// The k integral of one direction: PV Int_0^inf f(k) / D(k) dk plus the poles' radiation terms,
// f = k e^{kV} e^{ik w} (1, ik c, ik s, k, (ik c)^2).
Terms k_integral(Real c, Real s_dir, Real X, Real Y, Real V, Real omega, Real U, Real g) {
  const Real w = X * c + Y * s_dir, s = U * c;
  auto f = [&](Real k) {
    const Complex e = k * std::exp(k * V) * std::exp(Complex(0, k * w));
    const Complex ikc(0, k * c), iks(0, k * s_dir);
    Terms t;
    t << e, e * ikc, e * iks, e * k, e * ikc * ikc;
    return t;
  };
  auto D = [&](Real k) { return g * k - (omega - k * s) * (omega - k * s); };
  const Real k_max = 40 / -V;
  // Real roots of s^2 k^2 - (g + 2 omega s) k + omega^2 = 0 (both positive when real).
  std::vector<Real> roots;
  const Real b = g + 2 * omega * s, disc = g * g + 4 * g * omega * s;
  if (disc >= 0) {
    const Real q = b + std::sqrt(disc);
    roots.push_back(2 * omega * omega / q);  // the small root, stable as s -> 0
    if (s != 0) roots.push_back(q / (2 * s * s));
  }
  std::vector<Real> poles;
  for (Real k : roots)
    if (k < k_max) poles.push_back(k);
  // D / (k - k_j) without cancellation: -s^2 (k - k_other), or g when D is linear.
  auto reduced = [&](size_t j, Real k) {
    if (roots.size() == 1) return g;
    return -s * s * (k - roots[1 - j]);
  };
  // Pieces of at most a quarter of the shortest scale (the decay 1/|V|, the oscillation 1/|w|).
  const Real scale = std::min(1 / -V, 1 / std::max(std::abs(w), 1e-12));
  auto plain = [&](Real a, Real bb) {
    if (bb <= a) return Terms::Zero().eval();
    const int pieces = std::max(1, static_cast<int>(std::ceil((bb - a) / (0.25 * scale))));
    return gauss(a, bb, pieces, [&](Real k) { return Terms(f(k) / D(k)); });
  };
  Terms sum = Terms::Zero();
  // The radiation condition: -i pi sign(sigma) Res at each root, Res = f(k_j) / D'(k_j).
  for (Real k : poles) {
    const Real sigma = omega - k * s, d_prime = g + 2 * s * sigma;
    sum += Complex(0, -pi) * (sigma > 0 ? 1.0 : -1.0) * f(k) / std::abs(d_prime);
  }
  auto pieces_for = [&](Real length) { return std::max(1, static_cast<int>(std::ceil(length / (0.25 * scale)))); };
  Real from = 0;
  if (disc < 0 && s != 0) {
    // No real root (1 + 4 tau cos th < 0): D = -s^2 ((k - kr)^2 + ki^2), sharp about kr when ki is
    // small. On the window [kr - h, kr + h]: f(kr) / D exactly (an arctangent), the rest
    // (f(k) - f(kr)) / D smooth but odd about kr, by mirror-image Gauss rules.
    const Real kr = b / (2 * s * s), ki = std::sqrt(-disc) / (2 * s * s);
    if (kr < k_max) {
      const Real h = std::min(kr, k_max - kr);
      sum += plain(0, kr - h);
      const Terms at = f(kr);
      auto rest = [&](Real kk) { return Terms((f(kk) - at) / D(kk)); };
      const int pieces = pieces_for(h) + static_cast<int>(std::ceil(h / (4 * ki)));
      sum += gauss(kr - h, kr, pieces, rest) + gauss(kr, kr + h, pieces, rest);
      sum += at * (-2 * std::atan(h / ki) / (s * s * ki));
      from = kr + h;
    }
  } else if (poles.size() == 2 && poles[1] - poles[0] < poles[0]) {
    // Close roots (tau cos th near -1/4): one window [m - h, m + h] about their midpoint, with
    // 1/D = (1/(k - k1) - 1/(k - k2)) / (-s^2 (k1 - k2)) and each principal value as the smooth
    // (f(k) - f(k_j)) / (k - k_j) plus f(k_j) ln((m + h - k_j) / (k_j - m + h)).
    const Real k1 = poles[0], k2 = poles[1], m = 0.5 * (k1 + k2), h = std::min(m, k_max - m);
    sum += plain(0, m - h);
    Terms pv[2];
    for (int j = 0; j < 2; ++j) {
      const Real kj = poles[j];
      const Terms at = f(kj);
      auto smooth = [&](Real kk) { return Terms((f(kk) - at) / (kk - kj)); };
      pv[j] = gauss(m - h, kj, pieces_for(kj - m + h), smooth) + gauss(kj, m + h, pieces_for(m + h - kj), smooth) +
              at * std::log((m + h - kj) / (kj - m + h));
    }
    sum += (pv[0] - pv[1]) / (-s * s * (k1 - k2));
    from = m + h;
  } else {
    for (size_t j = 0; j < poles.size(); ++j) {
      const Real k = poles[j];
      Real half = k;  // the window [k - half, k + half], clear of 0, the other pole and k_max
      if (j + 1 < poles.size()) half = std::min(half, 0.5 * (poles[j + 1] - k));
      if (j > 0) half = std::min(half, 0.5 * (k - poles[j - 1]));
      half = std::min(half, k_max - k);
      sum += plain(from, k - half);
      const Terms at_pole = f(k) / reduced(j, k);
      // Symmetric about the pole: PV Int 1/(k - k_j) = 0 there, the rest smooth.
      auto window = [&](Real kk) { return Terms((f(kk) / reduced(j, kk) - at_pole) / (kk - k)); };
      sum += gauss(k - half, k, pieces_for(half), window) + gauss(k, k + half, pieces_for(half), window);
      from = k + half;
    }
  }
  sum += plain(from, k_max);
  return sum;
}

}  // namespace

TranslatingPulsatingTerm translating_pulsating_reference(Real X, Real Y, Real V, Real omega, Real U, Real gravity) {
  const Real tau = U * omega / gravity;
  if (!(V < 0) || !(omega > 0) || !(std::abs(tau) <= 0.22 || (std::abs(tau) >= 0.27 && std::abs(tau) <= 2)))
    throw NumericalError("translating_pulsating_reference: needs V < 0, omega > 0 and |U omega / g| <= 0.22 or in [0.27, 2], found V = " +
                         std::to_string(V) + ", tau = " + std::to_string(tau));
  auto direction = [&](Real th) { return Terms(k_integral(std::cos(th), std::sin(th), X, Y, V, omega, U, gravity)); };
  Terms total = Terms::Zero();
  if (std::abs(tau) < 0.25) {
    // Smooth in th: 16-point Gauss on 64 parts of [-pi, pi].
    total = gauss(-pi, pi, 64, direction);
  } else {
    // Beyond tau = 1/4 the directions with 1 + 4 tau cos th < 0 have no real root; at the edge
    // th* the two roots meet and the integrand goes like 1/sqrt|th - th*|: th = th* -+ (length) u^2
    // on each side takes it away.
    const Real edge = std::acos(-1 / (4 * std::abs(tau)));
    const Real critical = U > 0 ? edge : pi - edge;  // U < 0 mirrors the directions
    const std::vector<Real> breaks = {-pi, -critical, 0, critical, pi};
    for (size_t i = 0; i + 1 < breaks.size(); ++i) {
      const Real a = breaks[i], b = breaks[i + 1];
      const bool at_a = std::abs(std::abs(a) - critical) < 1e-14, at_b = std::abs(std::abs(b) - critical) < 1e-14;
      // The singular end at u = 0: th = end + (other - end) u^2, dth = 2 (other - end) u du.
      const Real end = at_a ? a : b, other = at_a ? b : a;
      if (!at_a && !at_b) {
        total += gauss(a, b, 16, direction);
        continue;
      }
      const Terms part = gauss(0, 1, 32, [&](Real u) { return Terms(direction(end + (other - end) * u * u) * (2 * (other - end) * u)); });
      total += at_a ? part : Terms(-part);
    }
  }
  const Terms h = gravity / pi * total;
  TranslatingPulsatingTerm out;
  out.value = h[0];
  out.gradient << h[1], h[2], h[3];
  out.d2_dx2 = h[4];
  return out;
}

}  // namespace seaload
