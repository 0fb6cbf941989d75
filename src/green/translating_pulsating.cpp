#include "seaload/green/translating_pulsating.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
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

// The integrand's numerator of direction (c, s_dir) at wavenumber k, zeta = V + i (X c + Y s_dir):
// k e^{k zeta} (1, ik c, ik s_dir, k, (ik c)^2), for the value, gradient and d2/dx2; given
// exponential = e^{k zeta}.
Terms numerator(Real k, Complex exponential, Real c, Real s_dir) {
  const Complex e = k * exponential, ikc(0, k * c), iks(0, k * s_dir);
  Terms t;
  t << e, e * ikc, e * iks, e * k, e * ikc * ikc;
  return t;
}

// The real roots of D = g k - (omega - k s)^2, s = U cos th: of s^2 k^2 - (g + 2 omega s) k +
// omega^2 = 0, both positive when real, the small one first (stable as s -> 0); one, omega^2/g,
// when s = 0; none when g + 4 omega s < 0.
// (No heap: it is called for every direction of every evaluation.)
struct Roots {
  std::array<Real, 2> k{};
  int count = 0;
  size_t size() const { return static_cast<size_t>(count); }
  bool empty() const { return count == 0; }
  Real operator[](size_t i) const { return k[i]; }
  const Real* begin() const { return k.data(); }
  const Real* end() const { return k.data() + count; }
};
Roots real_roots(Real omega, Real s, Real g) {
  const Real disc = g * g + 4 * g * omega * s;
  if (disc < 0) return {};
  const Real q = g + 2 * omega * s + std::sqrt(disc);
  if (s == 0) return {{2 * omega * omega / q, 0}, 1};
  return {{2 * omega * omega / q, q / (2 * s * s)}, 2};
}

// z^n, n >= 0 small, by multiplication (std::pow of a complex goes through its logarithm).
Complex power(Complex z, int n) {
  Complex out = 1;
  for (int i = 0; i < n; ++i) out *= z;
  return out;
}

// The radiation condition's share of a real root k: -i pi sign(sigma) f(k) / |D'(k)|, sigma =
// omega - k s the root's frequency in the fluid's frame, D' = g + 2 s sigma; exponential = e^{k zeta}.
Terms radiation_term(Real k, Complex exponential, Real c, Real s_dir, Real omega, Real s, Real g) {
  const Real sigma = omega - k * s, d_prime = g + 2 * s * sigma;
  return Complex(0, -pi) * (sigma > 0 ? 1.0 : -1.0) * numerator(k, exponential, c, s_dir) / std::abs(d_prime);
}

// The k integral of one direction by quadrature: PV Int_0^inf f(k) / D(k) dk plus the poles'
// radiation terms, f the numerator.
Terms k_integral(Real c, Real s_dir, Real X, Real Y, Real V, Real omega, Real U, Real g) {
  const Real w = X * c + Y * s_dir, s = U * c;
  const Complex zeta(V, w);
  auto f = [&](Real k) { return numerator(k, std::exp(k * zeta), c, s_dir); };
  auto D = [&](Real k) { return g * k - (omega - k * s) * (omega - k * s); };
  const Real k_max = 40 / -V;
  const Roots roots = real_roots(omega, s, g);
  const Real b = g + 2 * omega * s, disc = g * g + 4 * g * omega * s;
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
  auto pieces_for = [&](Real length) { return std::max(1, static_cast<int>(std::ceil(length / (0.25 * scale)))); };
  auto plain = [&](Real a, Real bb) {
    if (bb <= a) return Terms::Zero().eval();
    return gauss(a, bb, pieces_for(bb - a), [&](Real k) { return Terms(f(k) / D(k)); });
  };
  Terms sum = Terms::Zero();
  for (Real k : poles) sum += radiation_term(k, std::exp(k * zeta), c, s_dir, omega, s, g);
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

// Gauss-Kronrod 7-15 on [-1, 1] (Piessens et al. 1983, QUADPACK qk15): the Kronrod nodes from the
// end, the centre last; the Gauss nodes are every second one.
constexpr std::array<Real, 8> gk15_x = {0.991455371120812639, 0.949107912342758525, 0.864864423359769073, 0.741531185599394440,
                                        0.586087235467691130, 0.405845151377397167, 0.207784955007898468, 0.0};
constexpr std::array<Real, 8> gk15_w = {0.022935322010529225, 0.063092092629978553, 0.104790010322250184, 0.140653259715525919,
                                        0.169004726639267903, 0.190350578064785410, 0.204432940075298892, 0.209482141084727828};
constexpr std::array<Real, 4> g7_w = {0.129484966168869693, 0.279705391489276668, 0.381830050505118945, 0.417959183673469388};

// A part of the direction range in its own variable u: th(u) and dth/du (a map that takes a
// 1/sqrt end away, or the identity).
struct DirectionMap {
  Real u0, u1;
  std::function<std::pair<Real, Real>(Real)> theta;
  bool roots_meet_at_u0 = false, roots_meet_at_u1 = false;
};

using Parts = Eigen::Matrix<Real, 10, 1>;  // |Re| and |Im| of the five components
Parts parts(const Terms& f) {
  Parts p;
  p << f.real().cwiseAbs(), f.imag().cwiseAbs();
  return p;
}

// Int_{-pi}^{pi} per_direction(th) dth, adaptively: Gauss-Kronrod 7-15 on intervals bisected,
// the worst first, until the error estimate of every component's real and imaginary part is below
// `tolerance` of that part's integral of its modulus (the parts apart: the imaginary part, all of
// the damping, is far the smaller at low frequency).
// The parts (maps) are split, one first interval between each two, where the integrand changes
// on a scale far below the interval's (four first intervals each instead: the same to 1e-8, 2.5
// times the cost):
// `sharp` directions, each th taken mod 2 pi (where the phase X cos th + Y sin th vanishes the
// integrand peaks over |V| / R; where cos th = 0 the second root's waves turn fastest).
template <class F>
Terms adaptive_direction_integral(const std::vector<DirectionMap>& maps, const std::vector<Real>& sharp, Real tolerance, const F& per_direction) {
  struct Interval {
    int map;
    Real a, b;
    Terms kronrod;
    Parts error, magnitude;  // the estimate's |Re| and |Im|, the integral of |Re f| and |Im f|
  };
  auto rule = [&](int map, Real a, Real b) {
    Interval out{map, a, b, Terms::Zero(), Parts::Zero(), Parts::Zero()};
    const Real mid = 0.5 * (a + b), half = 0.5 * (b - a);
    Terms gauss_sum = Terms::Zero();
    auto at = [&](Real u) {
      const auto [th, dth] = maps[map].theta(u);
      return Terms(per_direction(th) * std::abs(dth));  // every map is monotone
    };
    for (int i = 0; i < 8; ++i) {
      const std::array<Terms, 2> f = i == 7 ? std::array<Terms, 2>{at(mid), Terms::Zero()}
                                            : std::array<Terms, 2>{at(mid - half * gk15_x[i]), at(mid + half * gk15_x[i])};
      out.kronrod += gk15_w[i] * half * (f[0] + f[1]);
      if (i % 2 == 1) gauss_sum += g7_w[i / 2] * half * (f[0] + f[1]);
      out.magnitude += gk15_w[i] * half * (parts(f[0]) + parts(f[1]));
    }
    out.error = parts(out.kronrod - gauss_sum);
    return out;
  };
  std::vector<Interval> intervals;
  for (int m = 0; m < static_cast<int>(maps.size()); ++m) {
    const DirectionMap& d = maps[m];
    // The sharp directions inside this part, by bisection on its monotone th(u).
    std::vector<Real> cuts = {d.u0, d.u1};
    const Real t0 = d.theta(d.u0).first, t1 = d.theta(d.u1).first, lo = std::min(t0, t1), hi = std::max(t0, t1);
    for (Real s : sharp)
      for (Real shift : {-2 * pi, 0.0, 2 * pi}) {
        const Real target = s + shift;
        if (!(target > lo + 1e-12 && target < hi - 1e-12)) continue;
        Real a = d.u0, b = d.u1;
        for (int it = 0; it < 60; ++it) {
          const Real c = 0.5 * (a + b);
          ((d.theta(c).first < target) == (t0 < t1) ? a : b) = c;
        }
        cuts.push_back(0.5 * (a + b));
      }
    std::sort(cuts.begin(), cuts.end());
    for (size_t i = 0; i + 1 < cuts.size(); ++i)
      if (cuts[i + 1] > cuts[i]) intervals.push_back(rule(m, cuts[i], cuts[i + 1]));
  }
  // Bisect the interval of largest error relative to the integrand's size until all are small
  // (20000 intervals at most: ~1 s; a few hundred at R / |V| up to 100).
  constexpr int most_intervals = 20000;
  Parts scale = Parts::Zero();
  for (const Interval& i : intervals) scale += i.magnitude;
  for (int c = 0; c < scale.size(); ++c) scale(c) = std::max(scale(c), 1e-300);
  auto badness = [&](const Interval& i) { return (i.error.array() / scale.array()).maxCoeff(); };
  auto worse = [&](const Interval& x, const Interval& y) { return badness(x) < badness(y); };
  std::make_heap(intervals.begin(), intervals.end(), worse);
  Parts error = Parts::Zero();
  for (const Interval& i : intervals) error += i.error;
  std::vector<Interval> done;
  while (static_cast<int>(intervals.size()) < most_intervals && (error.array() > tolerance * scale.array()).any()) {
    std::pop_heap(intervals.begin(), intervals.end(), worse);
    const Interval top = intervals.back();
    intervals.pop_back();
    error -= top.error;
    // Near where the roots meet th holds few digits of th - th* (the roots' difference, which the
    // radiation terms divide by): no interval there narrower than 1e-2 of its part, none
    // anywhere narrower than 1e-9, none bisected whose estimate is at the rounding of its
    // integrand (1e-12 of its modulus' integral: d2/dx2's partial fractions cancel to about
    // that); such ones are taken as they are.
    const DirectionMap& d = maps[top.map];
    const bool at_meeting = (top.a == d.u0 && d.roots_meet_at_u0) || (top.b == d.u1 && d.roots_meet_at_u1);
    const bool rounding = (top.error.array() <= 1e-12 * top.magnitude.array()).all();
    if (rounding || top.b - top.a < (at_meeting ? 1e-2 : 1e-9) * (d.u1 - d.u0)) {
      done.push_back(top);
      continue;
    }
    const Real mid = 0.5 * (top.a + top.b);
    for (const Interval& half : {rule(top.map, top.a, mid), rule(top.map, mid, top.b)}) {
      error += half.error;
      intervals.push_back(half);
      std::push_heap(intervals.begin(), intervals.end(), worse);
    }
  }
  Terms total = Terms::Zero();
  for (const Interval& i : intervals) total += i.kronrod;
  for (const Interval& i : done) total += i.kronrod;
  return total;
}

// The direction range's parts and maps. Below tau = 0.2 plain; beyond 1/4 the directions
// with 1 + 4 tau cos th < 0 have no real root, and at the edge th* the two roots meet and the
// integrand goes like 1/sqrt|th - th*|: th = th* -+ (length) u^2 on each side. Near 1/4 (0.2 to
// 0.3) the roots meet, or nearly, close to the direction against the motion, phi = 0 from it,
// where 1 + 4 tau cos th = 1 - 4 tau cos phi ~ (1 - 4 tau) + 2 tau phi^2: maps that cancel its
// 1/sqrt (the integral grows like ln(1/|1 - 4 tau|) as tau -> 1/4).
std::vector<DirectionMap> direction_maps(Real tau, Real U) {
  using Map = std::pair<Real, Real>;
  const Real t = std::abs(tau);
  auto plain = [](Real a, Real b) { return DirectionMap{a, b, [](Real th) { return Map(th, 1.0); }}; };
  if (t < 0.2) return {plain(-pi, pi)};
  const Real back = U > 0 ? pi : 0.0;  // the direction against the motion (th taken mod 2 pi)
  if (t < 0.25) {
    // Roots nearly meeting at phi = 0: phi = a sinh(v), a = sqrt((1 - 4 tau) / (2 tau)), makes
    // 1 / sqrt((1 - 4 tau) + 2 tau phi^2) smooth; on 0.6 rad each side of it.
    const Real a = std::sqrt((1 - 4 * t) / (2 * t)), span = 0.6, top = std::asinh(span / a);
    return {DirectionMap{-top, top, [=](Real v) { return Map(back + a * std::sinh(v), a * std::cosh(v)); }},
            plain(back + span, back + 2 * pi - span)};
  }
  if (t < 0.3) {
    // Roots meeting at phi* (cos phi* = 1 / (4 tau)), none for |phi| < phi*: phi = phi* sin(u)
    // inside, phi = phi* cosh(v) outside out to phi* + 0.6, make 1/sqrt|phi^2 - phi*^2| smooth.
    const Real edge = std::acos(1 / (4 * t)), span = edge + 0.6, top = std::acosh(span / edge);
    return {DirectionMap{-0.5 * pi, 0.5 * pi, [=](Real u) { return Map(back + edge * std::sin(u), edge * std::cos(u)); }, true, true},
            DirectionMap{0, top, [=](Real v) { return Map(back + edge * std::cosh(v), edge * std::sinh(v)); }, true, false},
            DirectionMap{-top, 0, [=](Real v) { return Map(back - edge * std::cosh(v), -edge * std::sinh(v)); }, false, true},
            plain(back + span, back + 2 * pi - span)};
  }
  const Real edge = std::acos(-1 / (4 * t));
  const Real critical = U > 0 ? edge : pi - edge;  // U < 0 mirrors the directions
  // th = end + (other - end) u^2, u from 0 to 1, at each side of each edge.
  auto from_edge = [](Real end, Real other) {
    return DirectionMap{0, 1, [=](Real u) { return Map(end + (other - end) * u * u, 2 * (other - end) * u); }, true, false};
  };
  return {from_edge(-critical, -pi), from_edge(-critical, 0), from_edge(critical, 0), from_edge(critical, pi)};
}

// Directions about cos th = 0 a Gauss-Kronrod interval apiece where the second root's waves turn
// fast: there k2 = (g + 2 omega s + sqrt(g^2 + 4 g omega s)) / (2 s^2), s = U cos th, grows like
// g / (U cos th)^2 and its phase k2 (X cos th + Y sin th) turns ~R / |V| times before e^{k2 V}
// has died (Chen & Wu 2001: shorter and shorter waves along the track near the free surface).
// Seen only in a few nodes of an interval, those turns cancel in both rules alike and the
// estimate misses them (1e-4 of H at R / |V| ~ 250): cuts two turns apart, from where e^{k2 V}
// is the tolerance (k2 |V| = 21 at 1e-9; there 40 was tried and changed H by 2.5e-8 of itself)
// out to where the turns are slow on the scale of the distance from cos th = 0.
std::vector<Real> short_wave_cuts(Real X, Real Y, Real V, Real omega, Real U, Real g, Real tolerance) {
  std::vector<Real> cuts;
  if (U == 0) return cuts;
  auto phase = [&](Real th) {
    const Roots k = real_roots(omega, U * std::cos(th), g);
    return k.size() < 2 ? 0.0 : k[1] * (X * std::cos(th) + Y * std::sin(th));
  };
  const Real decayed = std::log(1 / tolerance);  // k2 |V| there
  const Real start = std::asin(std::min(1.0, std::sqrt(g * -V / decayed) / std::abs(U)));
  constexpr int most = 4000;  // per side: R / |V| up to ~1000
  for (Real centre : {0.5 * pi, -0.5 * pi})
    for (Real side : {1.0, -1.0}) {
      Real d = start;
      for (int n = 0; n < most && d < 0.5; ++n) {
        const Real th = centre + side * d, h = 1e-4 * d;
        const Real rate = std::abs(phase(th + h) - phase(th - h)) / (2 * h);
        const Real step = 4 * pi / std::max(rate, 1e-300);
        if (step > d) break;
        cuts.push_back(th);
        d += step;
      }
    }
  return cuts;
}

void check_domain(Real V, Real omega, Real U, Real gravity, const char* name) {
  const Real tau = U * omega / gravity;
  if (!(V < 0) || !(omega > 0) || !(std::abs(tau) <= 2) || std::abs(std::abs(tau) - 0.25) < 1e-8)
    throw NumericalError(std::string(name) + ": needs V < 0, omega > 0 and |U omega / g| <= 2 but not within 1e-8 of 1/4 (where it grows like ln(1/|1 - 4 tau|)), found V = " +
                         std::to_string(V) + ", tau = " + std::to_string(tau));
}

// e^{z} E1(z), principal branch, without overflow for large |z|: the power series for |z| <= 4
// and, near the cut (Re z < -|Im z|, where the continued fraction converges slowly), to |z| = 30; the
// continued fraction in between; the asymptotic series beyond 30 (A&S 5.1.11, 5.1.22, 5.1.51).
// (The series multiplies by e^z; the other forms need none.)
Complex scaled_e1(Complex z) {
  if (z == Complex(0)) throw NumericalError("exponential_integral_e1: E1(0) is infinite");
  // 1 / n, so that the loops multiply (a division costs several multiplications).
  static const std::array<Real, 200> reciprocal = [] {
    std::array<Real, 200> r{};
    for (size_t n = 1; n < r.size(); ++n) r[n] = 1.0 / static_cast<Real>(n);
    return r;
  }();
  const Real r2 = std::norm(z);
  if (r2 <= 16 || (z.real() < -std::abs(z.imag()) && r2 <= 900)) {
    // E1(z) = -gamma - ln z - sum_{n>=1} (-z)^n / (n n!).
    constexpr Real euler_gamma = 0.57721566490153286;
    Complex term = 1, sum = 0;
    for (size_t n = 1; n < reciprocal.size(); ++n) {
      term *= -z * reciprocal[n];
      const Complex add = term * reciprocal[n];
      sum += add;
      if (std::norm(add) < 1e-34 * std::norm(sum)) break;
    }
    return std::exp(z) * (-euler_gamma - std::log(z) - sum);
  }
  if (r2 > 900) {
    // 1/z sum (-1)^n n! / z^n, to the smallest term.
    const Complex minus_inverse = -1.0 / z;
    Complex term = 1, sum = 1;
    for (int n = 1; n < 40; ++n) {
      const Complex next = term * (static_cast<Real>(n) * minus_inverse);
      if (std::norm(next) > std::norm(term)) break;
      term = next;
      sum += term;
      if (std::norm(term) < 1e-34) break;
    }
    return -sum * minus_inverse;
  }
  // The even continued fraction 1 / (z + 1 - 1^2 / (z + 3 - 2^2 / (z + 5 - ...))) by its
  // convergents A_n / B_n: A_n = b_n A_{n-1} + a_n A_{n-2} (and B), a_1 = 1, b_1 = z + 1,
  // a_{n+1} = -n^2, b_{n+1} = z + 2n + 1; rescaled and tested every fourth step (one division
  // there instead of two in every step of Lentz's method).
  Complex a_prev = 1, a_now = 0, b_prev = 0, b_now = 1, last = 0;
  for (int n = 1; n < 500; ++n) {
    const Real a = n == 1 ? 1.0 : -static_cast<Real>(n - 1) * (n - 1);
    const Complex b = z + static_cast<Real>(2 * n - 1);
    const Complex a_next = b * a_now + a * a_prev, b_next = b * b_now + a * b_prev;
    a_prev = a_now;
    a_now = a_next;
    b_prev = b_now;
    b_now = b_next;
    if (n % 4 == 0) {
      const Real scale = 1 / (std::abs(b_now.real()) + std::abs(b_now.imag()));
      a_prev *= scale;
      a_now *= scale;
      b_prev *= scale;
      b_now *= scale;
      const Complex h = a_now / b_now;
      if (std::norm(h - last) < 1e-28 * std::norm(h)) return h;  // 1e-14: rounding keeps them from agreeing closer
      last = h;
    }
  }
  return a_now / b_now;
}

// The closed form of one direction's wavenumber integral (see the header) in two parts, the
// smooth one and the waves. A root k_j's J(k_j) = e^{w} E1(w) + r_j e^{w}, w = k_j zeta, takes
// the residue r_j = i pi (sign(Im w) + sign(Im k_j)) that the path's turn onto the ray
// arg k = arg(1 / -zeta) sweeps (i pi sign(X cos th + Y sin th) of a real root: the principal
// value's half; 2 pi i or nothing of a complex one with Re k_j > 0, inside the sector between the
// real axis and the ray or not; nothing when Re k_j <= 0): its i pi sign(Im w) makes up for E1's
// cut. The smooth part takes the exponential integrals and the moments (no oscillation in th,
// ~1 / (k_j zeta)), the waves every term in e^{w}; these turn many times in th where R / |V| is
// large, and cost no exponential integral. Either part jumps where a root's w crosses the negative
// real axis and where Re k_j vanishes; their sum does not.

// r_j / (i pi).
Real residue(Complex k, Complex w) {
  if (!(k.real() > 0)) return 0;
  return (w.imag() >= 0 ? 1.0 : -1.0) + (k.imag() > 0 ? 1.0 : k.imag() < 0 ? -1.0 : 0.0);
}

// The smooth part: with D = -s^2 (k - k1)(k - k2), s = U cos th, the partial fractions of k^n / D
// leave J(k_j) (its smooth part e^w E1(w)) and the moments Int_0^inf k^j e^{k zeta} dk =
// j! / (-zeta)^{j+1}.
Terms smooth_part(Real c, Real s_dir, Real X, Real Y, Real V, Real omega, Real U, Real g) {
  const Real w = X * c + Y * s_dir, s = U * c;
  const Complex zeta(V, w == 0 ? 0.0 : w);
  auto moment = [&](int j) {
    Complex m = 1.0 / -zeta;
    for (int i = 1; i <= j; ++i) m *= static_cast<Real>(i) / -zeta;
    return m;
  };
  auto J = [&](Complex k) { return scaled_e1(k * zeta); };
  // P_n = Int_0^inf k^n e^{k zeta} / D dk, n = 1, 2, 3 (the smooth part of).
  Complex p[3];
  const Roots roots = real_roots(omega, s, g);
  if (s == 0) {
    // D = g (k - K): k^n / (k - K) = k^{n-1} + K k^{n-2} + ... + K^{n-1} + K^n / (k - K).
    const Real K = roots[0];
    const Complex JK = J(K);
    for (int n = 1; n <= 3; ++n) {
      Complex sum = power(K, n) * JK;
      for (int j = 0; j < n; ++j) sum += power(K, n - 1 - j) * moment(j);
      p[n - 1] = sum / g;
    }
  } else {
    Complex k1, k2;
    if (!roots.empty()) {
      k1 = roots[0];
      k2 = roots[1];
    } else {  // complex pair: 1 + 4 tau cos th < 0
      const Real b = g + 2 * omega * s, disc = g * g + 4 * g * omega * s;
      const Real kr = b / (2 * s * s), ki = std::sqrt(-disc) / (2 * s * s);
      k1 = Complex(kr, -ki);
      k2 = Complex(kr, ki);
    }
    const Complex J1 = J(k1);
    // Int_0^inf k^N e^{k zeta} / (k - k1) dk = sum_{j<N} k1^{N-1-j} moment(j) + k1^N J1.
    auto over_k1 = [&](int N) {
      Complex out = power(k1, N) * J1;
      for (int j = 0; j < N; ++j) out += power(k1, N - 1 - j) * moment(j);
      return out;
    };
    if (!roots.empty() && k2.real() * -V > 1e3) {
      // The second root far beyond the decay: 1 / (k - k2) = -(1/k2) sum (k/k2)^m, so
      // 1/D = (1 / (s^2 k2)) sum_m (k/k2)^m / (k - k1), four terms to 1e-12.
      for (int n = 1; n <= 3; ++n) {
        Complex sum_m = 0, factor = 1;
        for (int m = 0; m < 4; ++m, factor /= k2) sum_m += factor * over_k1(n + m);
        p[n - 1] = sum_m / (s * s * k2);
      }
    } else {
      // k^n / ((k - k1)(k - k2)) = Q_n + (k1^n / (k - k1) - k2^n / (k - k2)) / (k1 - k2).
      const Complex J2 = J(k2);
      auto fractions = [&](int n) { return (power(k1, n) * J1 - power(k2, n) * J2) / (k1 - k2); };
      const Real scale = -1 / (s * s);
      p[0] = scale * fractions(1);
      p[1] = scale * (moment(0) + fractions(2));
      p[2] = scale * (moment(1) + (k1 + k2) * moment(0) + fractions(3));
    }
  }
  Terms sum;
  sum << p[0], Complex(0, c) * p[1], Complex(0, s_dir) * p[1], p[1], -c * c * p[2];
  return sum;
}

// The waves: of each root k_j, a_j f(k_j), f the numerator (k e^{k zeta} times 1, ik c, ik sin th,
// k, (ik c)^2) and a_j = r_j / D'(k_j) plus, for a real root, the radiation condition's
// -i pi sign(sigma_j) / |D'(k_j)|; D' = g + 2 s sigma_j = -s^2 (k_j - k_other). A real root's a_j
// vanishes on one side of X cos th + Y sin th = 0 (a wave only downstream of it), a complex one's
// outside the sector, and their exponentials are not made there.
Terms wave_part(Real c, Real s_dir, Real X, Real Y, Real V, Real omega, Real U, Real g) {
  const Real w = X * c + Y * s_dir, s = U * c;
  const Complex zeta(V, w);
  Terms sum = Terms::Zero();
  const Real disc = g * g + 4 * g * omega * s;
  if (disc >= 0) {
    for (Real k : real_roots(omega, s, g)) {
      if (k * -V > 745) continue;  // e^{k V} underflows
      const Real sigma = omega - k * s, d_prime = g + 2 * s * sigma;
      const Real weight = residue(k, k * zeta) * (d_prime > 0 ? 1.0 : -1.0) - (sigma > 0 ? 1.0 : -1.0);
      if (weight == 0) continue;
      sum += Complex(0, pi * weight / std::abs(d_prime)) * numerator(k, std::exp(k * zeta), c, s_dir);
    }
    return sum;
  }
  const Real kr = (g + 2 * omega * s) / (2 * s * s), ki = std::sqrt(-disc) / (2 * s * s);
  for (const Complex k : {Complex(kr, -ki), Complex(kr, ki)}) {
    const Complex kz = k * zeta;
    const Real weight = residue(k, kz);
    if (weight == 0) continue;
    const Complex d_prime = -s * s * (k - std::conj(k));
    const Complex e = k * std::exp(kz), ikc = Complex(0, 1) * k * c, iks = Complex(0, 1) * k * s_dir;
    Terms f;
    f << e, e * ikc, e * iks, e * k, e * ikc * ikc;
    sum += Complex(0, pi * weight) / d_prime * f;
  }
  return sum;
}

void check_tolerance(Real tolerance, const char* name) {
  if (!(tolerance >= 1e-13 && tolerance <= 1e-3))
    throw InputError(std::string(name) + ": the tolerance must lie in [1e-13, 1e-3], found " + std::to_string(tolerance));
}

// H from the direction integral of (value, gradient, d2/dx2).
TranslatingPulsatingTerm from_direction_integral(const Terms& h, Real gravity) {
  TranslatingPulsatingTerm out;
  out.value = gravity / pi * h[0];
  out.gradient << gravity / pi * h[1], gravity / pi * h[2], gravity / pi * h[3];
  out.d2_dx2 = gravity / pi * h[4];
  return out;
}

// Where X cos th + Y sin th = 0 (the integrand peaks over |V| / R there) and where cos th = 0.
std::vector<Real> phase_directions(Real X, Real Y) {
  const Real along = std::atan2(Y, X);
  return {along + 0.5 * pi, along - 0.5 * pi, 0.5 * pi, -0.5 * pi};
}

// The directions without real roots (1 + 4 tau cos th < 0) where a complex root's w = k_j zeta
// crosses the negative real axis, Im w = kr w_x -+ ki V = 0 (w_x = X cos th + Y sin th): there
// either part jumps. Found by sign changes over 128 points of each map's own variable (close to
// where the roots meet, where a small R puts them, th does not resolve them), then bisection.
std::vector<Real> complex_root_crossings(const std::vector<DirectionMap>& maps, Real X, Real Y, Real V, Real omega, Real U, Real g) {
  std::vector<Real> out;
  if (U == 0 || std::abs(U * omega / g) < 0.25) return out;
  // Im w of the roots kr - i ki and kr + i ki at th; 0 where the roots are real or kr <= 0.
  auto im_w = [&](Real th) -> std::array<Real, 2> {
    const Real c = std::cos(th), s = U * c, disc = g * g + 4 * g * omega * s;
    if (disc >= 0 || s == 0) return {0, 0};
    const Real kr = (g + 2 * omega * s) / (2 * s * s), ki = std::sqrt(-disc) / (2 * s * s);
    if (!(kr > 0)) return {0, 0};
    const Real along = kr * (X * c + Y * std::sin(th));
    return {along - ki * V, along + ki * V};
  };
  constexpr int samples = 128;
  for (const DirectionMap& map : maps) {
    auto f = [&](Real u) { return im_w(map.theta(u).first); };
    auto at = [&](int n) { return map.u0 + (map.u1 - map.u0) * n / samples; };
    std::array<Real, 2> before = f(at(0));
    for (int n = 0; n < samples; ++n) {
      const std::array<Real, 2> after = f(at(n + 1));
      for (int j = 0; j < 2; ++j) {
        if (!(before[j] * after[j] < 0)) continue;
        Real a = at(n), b = at(n + 1), fa = before[j];
        for (int it = 0; it < 50; ++it) {
          const Real m = 0.5 * (a + b), fm = f(m)[j];
          if (fm * fa > 0) {
            a = m;
            fa = fm;
          } else {
            b = m;
          }
        }
        out.push_back(map.theta(0.5 * (a + b)).first);
      }
      before = after;
    }
  }
  return out;
}

// Where the complex roots' real part vanishes, cos th = -1 / (2 tau) (tau > 1/2): there the
// residue stops (none for Re k_j <= 0) and either part jumps, their sum does not.
std::vector<Real> vanishing_real_part(Real omega, Real U, Real g) {
  const Real tau = U * omega / g;
  if (std::abs(tau) <= 0.5) return {};
  const Real th = std::acos(-1 / (2 * tau));
  return {th, -th};
}

// The smooth part's peaks where X cos th + Y sin th = 0, |V| / R wide, cut at |V| / R times 1, 4,
// 16, ... (to 0.5) either side: a third to two fifths fewer of its evaluations than bisecting
// towards them (the waves' turns there keep their own cuts).
std::vector<Real> graded_about_peaks(Real X, Real Y, Real V) {
  std::vector<Real> out;
  const Real along = std::atan2(Y, X), width = -V / std::max(std::hypot(X, Y), 1e-300);
  for (Real d = width; d < 0.5; d *= 4)
    for (Real peak : {along + 0.5 * pi, along - 0.5 * pi})
      for (Real side : {-1.0, 1.0}) out.push_back(peak + side * d);
  return out;
}

// Both parts' sharp directions: where X cos th + Y sin th = 0 (the smooth part peaks over |V| / R
// there), where cos th = 0, where a complex root's w crosses E1's cut and where the complex roots'
// real part vanishes; the waves turn fastest about cos th = 0 (the short-wave cuts).
std::vector<Real> part_cuts(const std::vector<DirectionMap>& maps, Real X, Real Y, Real V, Real omega, Real U, Real gravity) {
  std::vector<Real> sharp = phase_directions(X, Y);
  for (const std::vector<Real>& more : {complex_root_crossings(maps, X, Y, V, omega, U, gravity), vanishing_real_part(omega, U, gravity)})
    sharp.insert(sharp.end(), more.begin(), more.end());
  return sharp;
}

}  // namespace

Complex exponential_integral_e1(Complex z) { return std::exp(-z) * scaled_e1(z); }

TranslatingPulsatingTerm translating_pulsating_reference(Real X, Real Y, Real V, Real omega, Real U, Real gravity) {
  constexpr const char* name = "translating_pulsating_reference";
  check_domain(V, omega, U, gravity, name);
  constexpr Real tolerance = 1e-9;
  std::vector<Real> sharp = phase_directions(X, Y);
  const std::vector<Real> waves = short_wave_cuts(X, Y, V, omega, U, gravity, tolerance);
  sharp.insert(sharp.end(), waves.begin(), waves.end());
  return from_direction_integral(adaptive_direction_integral(direction_maps(U * omega / gravity, U), sharp, tolerance, [&](Real th) {
    return k_integral(std::cos(th), std::sin(th), X, Y, V, omega, U, gravity);
  }), gravity);
}

// The two parts integrated apart (the smooth one's directions cost an exponential integral each,
// the waves' many only exponentials: SWATH-B's table nodes 1.5 and 1.8 times faster at 11.6 and
// 5.8 kn than by the sum's own integral), with the same cuts; the smooth part's also graded about
// its peaks, the waves' about the short waves' turns. (The waves of the two real roots apart
// were 6 % faster, but near tau = 1/4, where the roots meet, each alone is singular where their
// sum is not: H lost its mirror symmetry in U to 1.6e-5.)
TranslatingPulsatingTerm translating_pulsating(Real X, Real Y, Real V, Real omega, Real U, Real gravity, Real tolerance) {
  constexpr const char* name = "translating_pulsating";
  check_domain(V, omega, U, gravity, name);
  check_tolerance(tolerance, name);
  const std::vector<DirectionMap> maps = direction_maps(U * omega / gravity, U);
  auto integral = [&](const auto& part, const std::vector<Real>& cuts) {
    return adaptive_direction_integral(maps, cuts, tolerance, [&](Real th) { return part(std::cos(th), std::sin(th), X, Y, V, omega, U, gravity); });
  };
  std::vector<Real> cuts = part_cuts(maps, X, Y, V, omega, U, gravity), graded = cuts;
  const std::vector<Real> peaks = graded_about_peaks(X, Y, V);
  graded.insert(graded.end(), peaks.begin(), peaks.end());
  const Terms smooth = integral(smooth_part, graded);
  const std::vector<Real> waves = short_wave_cuts(X, Y, V, omega, U, gravity, tolerance);
  cuts.insert(cuts.end(), waves.begin(), waves.end());
  return from_direction_integral(smooth + integral(wave_part, cuts), gravity);
}

}  // namespace seaload
