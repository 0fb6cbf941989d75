// The translating-pulsating source's reference evaluator: its zero-speed limit against the
// zero-speed wave term, and the free-surface condition it must meet at speed.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/green/translating_pulsating.hpp"
#include "seaload/green/wave_term.hpp"

using namespace seaload;

namespace {

constexpr Real g = 9.81;

struct Point {
  Real X, Y, V;
};
const Point points[] = {{0.5, 0.3, -0.4}, {2.0, -1.0, -0.2}, {0.1, 0.0, -1.5}, {-3.0, 2.5, -0.6}};

}  // namespace

TEST(TranslatingPulsating, AtZeroSpeedItIsTheImageAndTheZeroSpeedWaveTerm) {
  // H(U = 0) = 2/r1 + K F(KR, KV), F = 2 I - 2 pi i e^V J0 (wave_term.hpp: G = 1/r + 1/r1 + K F).
  const Real omega = 3.0, K = omega * omega / g;
  for (const Point& p : points) {
    const TranslatingPulsatingTerm h = translating_pulsating_reference(p.X, p.Y, p.V, omega, 0.0, g);
    const Real R = std::hypot(p.X, p.Y), r1 = std::hypot(R, p.V);
    const WaveTerm w = wave_term_reference(K * R, K * p.V);
    const Complex value = 2 / r1 + K * Complex(2 * w.value, -2 * pi * w.ev_j0);
    const Complex d_dr = -2 * R / (r1 * r1 * r1) + K * K * Complex(2 * w.d_dx, 2 * pi * w.ev_j1);
    const Complex d_dz = -2 * p.V / (r1 * r1 * r1) + K * K * Complex(2 * w.d_dv, -2 * pi * w.ev_j0);
    const Real scale = std::abs(value) + std::abs(d_dr) + std::abs(d_dz);
    EXPECT_LT(std::abs(h.value - value), 1e-7 * scale) << p.X << " " << p.Y << " " << p.V;
    EXPECT_LT(std::abs(h.gradient[0] - d_dr * (p.X / R)), 1e-7 * scale) << p.X << " " << p.Y << " " << p.V;
    EXPECT_LT(std::abs(h.gradient[1] - d_dr * (p.Y / R)), 1e-7 * scale) << p.X << " " << p.Y << " " << p.V;
    EXPECT_LT(std::abs(h.gradient[2] - d_dz), 1e-7 * scale) << p.X << " " << p.Y << " " << p.V;
  }
}

TEST(TranslatingPulsating, MeetsTheFreeSurfaceConditionAtSpeed) {
  // On z = 0 (V = zeta): (i omega - U d/dx)^2 G + g dG/dz = 0 with G = 1/r - 1/r1 + H, where
  // 1/r - 1/r1 and its x-derivatives vanish and d/dz (1/r - 1/r1) = 2 zeta / r^3.
  const Real omega = 2.0;
  for (Real tau : {0.15, 0.3, 0.8})
    for (const Point& p : {points[0], points[3]}) {
      const Real U = tau * g / omega;
      const TranslatingPulsatingTerm h = translating_pulsating_reference(p.X, p.Y, p.V, omega, U, g);
      const Real r = std::sqrt(p.X * p.X + p.Y * p.Y + p.V * p.V);
      const Complex iw(0, omega);
      const Complex a = iw * iw * h.value, b = -2.0 * iw * U * h.gradient[0], c = U * U * h.d2_dx2,
                    d = g * (2 * p.V / (r * r * r) + h.gradient[2]);
      const Real scale = std::abs(a) + std::abs(b) + std::abs(c) + std::abs(d);
      EXPECT_LT(std::abs(a + b + c + d), 1e-6 * scale) << "tau " << tau << " at " << p.X << " " << p.Y << " " << p.V;
    }
}

TEST(TranslatingPulsating, TendsToTheZeroSpeedValueAsTheSpeedVanishes) {
  const Real omega = 3.0;
  for (const Point& p : points) {
    const TranslatingPulsatingTerm h0 = translating_pulsating_reference(p.X, p.Y, p.V, omega, 0.0, g);
    const TranslatingPulsatingTerm h = translating_pulsating_reference(p.X, p.Y, p.V, omega, 1e-4 * g / omega, g);
    EXPECT_LT(std::abs(h.value - h0.value), 2e-3 * std::abs(h0.value)) << p.X << " " << p.Y << " " << p.V;
    EXPECT_GT(std::abs(h.value - h0.value), 0.0);
  }
  EXPECT_THROW(translating_pulsating_reference(1, 0, -1, omega, 0.250000005 * g / omega, g), NumericalError);  // at 1/4
  EXPECT_THROW(translating_pulsating_reference(1, 0, 0, omega, 0, g), NumericalError);
}

namespace {

// H with the radiation condition as a small damping, omega -> omega - i eps: the integrand has no
// pole on the real axis then and is integrated as it is (adaptive Gauss-Kronrod in k, Gauss in th).
Complex damped(const Point& p, Real omega, Real U, Real eps) {
  const Complex w(omega, -eps);
  auto direction = [&](Real th) {
    const Real c = std::cos(th), s = std::sin(th);
    auto integrand = [&](Real k) {
      return k * std::exp(k * p.V) * std::exp(Complex(0, k * (p.X * c + p.Y * s))) / (g * k - (w - k * U * c) * (w - k * U * c));
    };
    const Real top = 40 / -p.V;
    const Real re = integrate([&](Real k) { return integrand(k).real(); }, 0, top, 1e-10, 1e-12);
    const Real im = integrate([&](Real k) { return integrand(k).imag(); }, 0, top, 1e-10, 1e-12);
    return Complex(re, im);
  };
  // Beyond tau = 1/4 the integrand is sharp where the roots meet (cos th = -1/(4 tau)): the four
  // arcs between -pi, -th*, 0, th*, pi, each th = th* + (end - th*) u^2, midpoint rule in u.
  // Near 1/4 from below they nearly meet at th = pi: the arcs gather there instead.
  const Real tau = U * omega / g, edge = tau > 0.25 ? std::acos(-1 / (4 * tau)) : tau > 0.2 ? pi : pi / 2;
  Complex total = 0;
  const int n = 512;
  for (Real end : {-pi, 0.0, pi})
    for (Real from : {-edge, edge}) {
      if ((end < 0 && from > 0) || (end > 0 && from < 0)) continue;
      for (int i = 0; i < n; ++i) {
        const Real u = (i + 0.5) / n;
        total += direction(from + (end - from) * u * u) * (2 * std::abs(end - from) * u / n);
      }
    }
  return g / pi * total;
}

}  // namespace

TEST(TranslatingPulsating, ItsRadiationConditionIsTheLimitOfASmallDamping) {
  // Independent of the pole bookkeeping: omega - i eps at eps = 0.25 % and 0.125 % of omega, the
  // limit eps -> 0 by Richardson. Below tau = 1/4, close to it on both sides, and above it
  // (directions without a real root, the roots meeting at cos th = -1/(4 tau)). The check's own
  // spread (the limit from eps twice as large instead) is up to 1e-3 of |H| near 1/4: 2e-3 tested
  // (measured 5e-6 to 1.0e-3).
  const Real omega = 2.0;
  const std::pair<Real, Point> cases[] = {{0.15, points[0]}, {0.24, points[3]}, {0.26, points[0]}, {0.3, points[3]}, {0.8, points[0]}};
  for (const auto& [tau, p] : cases) {
    const Real U = tau * g / omega;
    const Complex h = translating_pulsating_reference(p.X, p.Y, p.V, omega, U, g).value;
    const Complex limit = 2.0 * damped(p, omega, U, 0.00125 * omega) - damped(p, omega, U, 0.0025 * omega);
    EXPECT_LT(std::abs(h - limit), 2e-3 * std::abs(h)) << "tau " << tau << " at " << p.X << " " << p.Y << " " << p.V;
  }
}

TEST(TranslatingPulsating, AsOmegaVanishesItIsTheSteadyKelvinSourceWithItsWakeDownstream) {
  // omega -> 0: the larger root k2 = k0 sec^2 th (k0 = g/U^2) has sigma = -k2 U cos th, so its
  // radiation terms pair th with th + pi into the real, odd R(X) = -2 Int_{-pi/2}^{pi/2} k2
  // e^{k2 V} sin(k2 X cos th) dth, while the principal values are even in (X, Y): H(X) - H(-X) =
  // 2 R(X) on the track. Far downstream near the surface this is the Kelvin wake, 2 R / k0 ->
  // -4 pi Y1(k0 |X|) (Wehausen & Laitone 1960, sec. 13).
  // Also near the surface (V = -0.02 / k0, R / |V| = 200, on the track and off it), where the
  // waves of k2 turn ~100 times about cos th = 0 before they die (measured: the odd part within
  // 3e-5 / 5e-5 of 2 R at tau 0.001, falling like tau^2, as deeper down).
  const Real U = 1.0, k0 = g / (U * U);
  const Real X = -4 / k0;
  for (const auto& [Y, V] : {std::pair{0.0, -0.5 / k0}, std::pair{0.0, -0.02 / k0}, std::pair{0.5 / k0, -0.02 / k0}}) {
    const Real R = -2 * integrate([&](Real th) {
      const Real k2 = k0 / (std::cos(th) * std::cos(th));
      return k2 * std::exp(k2 * V) * std::sin(k2 * (X * std::cos(th) + Y * std::sin(th)));
    }, -pi / 2, pi / 2, 1e-12);
    auto odd_part = [&](Real tau) {
      const Real omega = tau * g / U;
      return translating_pulsating(X, Y, V, omega, U, g).value - translating_pulsating(-X, Y, V, omega, U, g).value;
    };
    const Complex at_2 = odd_part(0.002), at_1 = odd_part(0.001);
    EXPECT_NEAR(at_1.real(), 2 * R, 1e-3 * std::abs(2 * R)) << V;
    EXPECT_NEAR(at_2.real(), 2 * R, 1e-3 * std::abs(2 * R)) << V;
    // The imaginary part (the roots of th and th + pi no longer alike) falls like tau.
    EXPECT_NEAR(at_2.imag() / at_1.imag(), 2.0, 0.1) << V;
  }
}

TEST(ExponentialIntegral, AgreesWithItsIntegralEverywhereOffTheCut) {
  // E1(z) = e^{-z} Int_0^inf e^{-t} / (z + t) dt (|arg z| < pi), across the series, the continued
  // fraction and the asymptotic ranges; and on the cut's upper side E1(-x + i0) = -Ei(x) - i pi.
  for (Complex z : {Complex(0.5, 0.5), Complex(-2, 1), Complex(3, -4), Complex(-6, 0.5), Complex(10, 10), Complex(-20, 5),
                    Complex(40, -3), Complex(-35, 2), Complex(-3.9, -0.1), Complex(5, 0)}) {
    auto integrand = [&](Real t) { return std::exp(-t) / (z + t); };
    const Complex integral(integrate([&](Real t) { return integrand(t).real(); }, 0, 60, 1e-13, 1e-300),
                           integrate([&](Real t) { return integrand(t).imag(); }, 0, 60, 1e-13, 1e-300));
    const Complex expected = std::exp(-z) * integral;
    EXPECT_LT(std::abs(exponential_integral_e1(z) - expected), 1e-10 * std::abs(expected)) << z;
  }
  for (Real x : {0.5, 3.0, 8.0, 40.0}) {
    const Complex e = exponential_integral_e1(Complex(-x, 0.0));
    EXPECT_NEAR(e.real(), -std::expint(x), 1e-11 * std::expint(x)) << x;
    // At x = 40 the -i pi is 1e-15 of |E1| (e^40 / 40): below the real part's last digit.
    if (x < 10) {
      EXPECT_NEAR(e.imag(), -pi, 1e-9) << x;
    }
  }
}

TEST(TranslatingPulsating, TheClosedFormInWavenumberAgreesWithTheReference) {
  // Value, gradient and d2/dx2 to 1e-6 of the largest, below, near and above tau = 1/4, at zero
  // speed and for a body going astern (the same directions: this checks the wavenumber integrals).
  const Real omega = 2.0;
  for (Real tau : {0.0, 0.24, 0.25 - 1e-6, 0.25 + 1e-6, 0.26, 0.8, -0.15, -0.25 - 1e-6})
    for (int i : {0, 1}) {
      if (i == 1 && std::abs(std::abs(tau) - 0.25) < 1e-3) continue;  // one point within 1e-6 of 1/4 (the slowest)
      const Point& p = points[i];
      const Real U = tau * g / omega;
      const TranslatingPulsatingTerm r = translating_pulsating_reference(p.X, p.Y, p.V, omega, U, g);
      const TranslatingPulsatingTerm f = translating_pulsating(p.X, p.Y, p.V, omega, U, g);
      const Real scale = std::abs(r.value) + r.gradient.norm() + std::abs(r.d2_dx2);
      EXPECT_LT(std::abs(f.value - r.value), 1e-6 * scale) << "tau " << tau << " at " << p.X << " " << p.Y << " " << p.V;
      EXPECT_LT((f.gradient - r.gradient).norm(), 1e-6 * scale) << "tau " << tau << " at " << p.X << " " << p.Y << " " << p.V;
      EXPECT_LT(std::abs(f.d2_dx2 - r.d2_dx2), 1e-6 * scale) << "tau " << tau << " at " << p.X << " " << p.Y << " " << p.V;
    }
}

TEST(TranslatingPulsating, NearAQuarterItGrowsLikeTheLogOfTheDistanceFromIt) {
  // Where tau = U omega / g -> 1/4 the two roots of each direction meet against the motion and
  // H = A ln(1 / |1 - 4 tau|) + B, B jumping across 1/4 but A the same on both sides: the change
  // per decade of |tau - 1/4| (A ln 10) converges to one value from below and from above.
  // Measured at (1, 0.5, -0.5), omega 3: (1.923 + 3.296i) per decade from 1e-5 to 1e-8 below, and
  // above (1.920 + 3.290i), (1.922 + 3.295i), (1.923 + 3.295i); eight times the directions' Gauss
  // parts change H by <= 2.2e-7 at 1e-6 from 1/4, 5.2e-6 at 1e-8. Tested: the decade 1e-6 -> 1e-7 on both
  // sides within 0.2 % of each other and of the decade 1e-7 -> 1e-8. A body going astern is the
  // mirror image, H(X, Y, V; -U) = H(-X, Y, V; U).
  const Real omega = 3.0;
  for (const Point& p : {Point{1.0, 0.5, -0.5}, points[1]}) {
    auto H = [&](Real tau) { return translating_pulsating(p.X, p.Y, p.V, omega, tau * g / omega, g).value; };
    for (Real side : {-1.0, 1.0}) {
      const Complex decade6 = H(0.25 + side * 1e-7) - H(0.25 + side * 1e-6), decade7 = H(0.25 + side * 1e-8 * 1.0000001) - H(0.25 + side * 1e-7);
      const Complex other = H(0.25 - side * 1e-7) - H(0.25 - side * 1e-6);
      EXPECT_LT(std::abs(decade7 - decade6), 2e-3 * std::abs(decade6)) << side << " at " << p.X;
      EXPECT_LT(std::abs(other - decade6), 2e-3 * std::abs(decade6)) << side << " at " << p.X;
    }
    for (Real tau : {0.25 + 1e-6, 0.25 - 1e-4}) {
      const TranslatingPulsatingTerm ahead = translating_pulsating(-p.X, p.Y, p.V, omega, tau * g / omega, g),
                                     astern = translating_pulsating(p.X, p.Y, p.V, omega, -tau * g / omega, g);
      EXPECT_LT(std::abs(astern.value - ahead.value), 1e-9 * std::abs(ahead.value)) << tau;
      EXPECT_LT(std::abs(astern.gradient[0] + ahead.gradient[0]), 1e-9 * ahead.gradient.norm()) << tau;
    }
  }
}

TEST(TranslatingPulsating, TheTableOfABoxInterpolatesTheClosedForm) {
  // The box of a submerged sphere's panel pairs (radius 1, centre 2 deep: V from -6 to -2) at the
  // Froude number U / sqrt(g r) = 0.4 of Wu & Eatock Taylor's sphere, k_e r 0.6 and 3 (tau 0.31,
  // 0.69): value and gradient at points between the nodes within 2e-3 of the largest over them
  // (measured 4.8e-4 / 1.5e-3 at k_e r 0.6, 1.2e-4 / 2.5e-4 at 3: the tricubic error of nodes
  // |V| / 6 apart in each layer, 0.5 / K where the radiated waves reach; the solver's coefficients
  // move by < 1e-4 with nodes |v_max| / 10 apart, and by < 1e-4 from those of one spacing
  // throughout).
  const TranslatingPulsatingBox box{-2.0, 2.0, 2.0, -6.0, -2.0};
  const Real U = 0.4 * std::sqrt(g);
  for (Real ker : {0.6, 3.0}) {
    const Real omega = std::sqrt(ker * g);
    const TranslatingPulsatingTable table(box, omega, U, g);
    std::vector<std::pair<TranslatingPulsatingTerm, TranslatingPulsatingTerm>> pairs;
    Real largest = 0;
    for (int i = 0; i < 12; ++i) {
      const Real X = -1.93 + 0.33 * i, Y = (i % 2 ? -1.0 : 1.0) * std::fmod(0.17 + 0.41 * i, 2.0), V = -2.05 - std::fmod(0.61 * i, 3.9);
      pairs.emplace_back(table(X, Y, V), translating_pulsating(X, Y, V, omega, U, g));
      largest = std::max(largest, std::abs(pairs.back().second.value) + pairs.back().second.gradient.norm());
    }
    for (const auto& [t, f] : pairs) {
      EXPECT_LT(std::abs(t.value - f.value), 2e-3 * largest) << ker;
      EXPECT_LT((t.gradient - f.gradient).norm(), 2e-3 * largest) << ker;
    }
  }
  EXPECT_THROW(TranslatingPulsatingTable(TranslatingPulsatingBox{-1, 1, 1, -2, 0}, 2.0, 1.0, g), InputError);
  EXPECT_THROW(TranslatingPulsatingTable(box, 2.0, 0.5, g)(2.5, 0, -3), InputError);
  EXPECT_THROW(TranslatingPulsatingTable(box, 2.0, 0.25 * g / 2.0, g), NumericalError);  // tau = 1/4
}

TEST(TranslatingPulsating, TheTableOfAShallowBoxGradesItsNodesTowardsTheSurface) {
  // A surface-piercing body's pairs reach up to the top panels' depth (here |V| from 0.05 to 0.5,
  // X and Y to 0.3; Fr = U / sqrt(g r) 0.4 and k r 1 for r = 0.25): fine nodes |v_max| / 6 apart
  // at X = 0, Y = 0 and V = v_max, growing by 1.25 to the waves' scale (0.5 U^2 / g here), each
  // layer's from its own depth's: 8800 nodes (18200 with the shallowest layer's spacing in all)
  // where uniform ones would need 1.6e5. Value and gradient at points between them within 1e-2 of
  // the largest (measured 5.5e-5 / 7.3e-3: the gradient's worst in the wake close to the surface,
  // where the Kelvin waves are shortest).
  const TranslatingPulsatingBox box{-0.3, 0.3, 0.3, -0.5, -0.05};
  const Real r = 0.25, U = 0.4 * std::sqrt(g * r), omega = std::sqrt(g / r);
  const TranslatingPulsatingTable table(box, omega, U, g);
  std::vector<std::pair<TranslatingPulsatingTerm, TranslatingPulsatingTerm>> pairs;
  Real largest = 0;
  for (int i = 0; i < 24; ++i) {
    const Real X = -0.29 + 0.025 * i, Y = (i % 2 ? -1.0 : 1.0) * std::fmod(0.004 + 0.087 * i, 0.3), V = -0.05 - std::fmod(0.0019 * i * i, 0.45);
    pairs.emplace_back(table(X, Y, V), translating_pulsating(X, Y, V, omega, U, g));
    largest = std::max(largest, std::abs(pairs.back().second.value) + pairs.back().second.gradient.norm());
  }
  Real worst_value = 0, worst_gradient = 0;
  for (const auto& [t, f] : pairs) {
    worst_value = std::max(worst_value, std::abs(t.value - f.value) / largest);
    worst_gradient = std::max(worst_gradient, (t.gradient - f.gradient).norm() / largest);
  }
  EXPECT_LT(worst_value, 1e-2);
  EXPECT_LT(worst_gradient, 1e-2);
  EXPECT_LT(table.nodes(), 12000);
}

TEST(TranslatingPulsating, ATableOfThePointsAskedForEvaluatesOnlyTheNodesTheyUse) {
  // The shallow box above with the points of a few panel pairs near X = 0 given: the same values
  // as the whole table's there (the same nodes and weights), far fewer nodes evaluated, and a
  // point elsewhere in the box refused.
  const TranslatingPulsatingBox box{-0.3, 0.3, 0.3, -0.5, -0.05};
  const Real r = 0.25, U = 0.4 * std::sqrt(g * r), omega = std::sqrt(g / r);
  std::vector<Vec3> points;
  for (int i = 0; i < 20; ++i) points.emplace_back(-0.05 + 0.005 * i, (i % 2 ? -1.0 : 1.0) * 0.003 * i, -0.06 - 0.01 * i);
  const TranslatingPulsatingTable whole(box, omega, U, g);
  const TranslatingPulsatingTable sparse(box, omega, U, g, [&](const auto& visit) {
    for (const Vec3& p : points) visit(p.x(), p.y(), p.z());
  });
  for (const Vec3& p : points) {
    const TranslatingPulsatingTerm a = whole(p.x(), p.y(), p.z()), b = sparse(p.x(), p.y(), p.z());
    EXPECT_LT(std::abs(a.value - b.value), 1e-12 * std::abs(a.value));
    EXPECT_LT((a.gradient - b.gradient).norm(), 1e-12 * a.gradient.norm());
  }
  EXPECT_LT(sparse.nodes(), whole.nodes() / 10);
  EXPECT_THROW(sparse(0.25, 0.2, -0.4), InputError);
}
