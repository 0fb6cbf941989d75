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
  Real from = 0;
  for (size_t j = 0; j < poles.size(); ++j) {
    const Real k = poles[j];
    Real half = k;  // the window [k - half, k + half], clear of 0, the other pole and k_max
    if (j + 1 < poles.size()) half = std::min(half, 0.5 * (poles[j + 1] - k));
    if (j > 0) half = std::min(half, 0.5 * (k - poles[j - 1]));
    half = std::min(half, k_max - k);
    sum += plain(from, k - half);
    const Terms at_pole = f(k) / reduced(j, k);
    const int pieces = std::max(1, static_cast<int>(std::ceil(half / (0.25 * scale))));
    // Symmetric about the pole: PV Int 1/(k - k_j) = 0 there, the rest smooth.
    auto window = [&](Real kk) { return Terms((f(kk) / reduced(j, kk) - at_pole) / (kk - k)); };
    sum += gauss(k - half, k, pieces, window) + gauss(k, k + half, pieces, window);
    // The radiation condition: -i pi sign(sigma) Res, Res = f(k_j) / D'(k_j).
    const Real sigma = omega - k * s, d_prime = g + 2 * s * sigma;
    sum += Complex(0, -pi) * (sigma > 0 ? 1.0 : -1.0) * f(k) / std::abs(d_prime);
    from = k + half;
  }
  sum += plain(from, k_max);
  return sum;
}

}  // namespace

TranslatingPulsatingTerm translating_pulsating_reference(Real X, Real Y, Real V, Real omega, Real U, Real gravity) {
  const Real tau = U * omega / gravity;
  if (!(V < 0) || !(omega > 0) || !(std::abs(tau) <= 0.22))
    throw NumericalError("translating_pulsating_reference: needs V < 0, omega > 0 and |U omega / g| <= 0.22, found V = " +
                         std::to_string(V) + ", tau = " + std::to_string(tau));
  // The direction integral: smooth for tau < 1/4; 16-point Gauss on 64 parts of [-pi, pi].
  const Terms total = gauss(-pi, pi, 64, [&](Real th) {
    return Terms(k_integral(std::cos(th), std::sin(th), X, Y, V, omega, U, gravity));
  });
  const Terms h = gravity / pi * total;
  TranslatingPulsatingTerm out;
  out.value = h[0];
  out.gradient << h[1], h[2], h[3];
  out.d2_dx2 = h[4];
  return out;
}

}  // namespace seaload
