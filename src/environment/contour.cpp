#include "seaload/environment/contour.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

ContourMethod contour_method_from_string(const std::string& s) { return enum_from_string<ContourMethod>(s, "contour method"); }

namespace {

using Point = std::pair<Real, Real>;

// Level f_c of the highest-density region holding 1 - alpha of the probability: the cells of a
// fine (h, ln t) grid below f_c hold alpha (grid clustered towards the Weibull location, where the
// density rises from zero).
Real density_level(const JointModel& m, Real alpha) {
  const int nh = 1600, nt = 1600;
  const Real h_top = m.hs_quantile_from_sf(1e-14), lt0 = std::log(0.3), lt1 = std::log(60.0);
  std::vector<std::pair<Real, Real>> cells;  // (density, probability)
  cells.reserve(static_cast<size_t>(nh) * nt);
  Real total = 0;
  for (int i = 0; i < nh; ++i) {
    const Real s = (i + 0.5) / nh, h = m.gamma + (h_top - m.gamma) * s * s, dh = (h_top - m.gamma) * 2 * s / nh;
    for (int j = 0; j < nt; ++j) {
      const Real lt = lt0 + (lt1 - lt0) * (j + 0.5) / nt, t = std::exp(lt), dt = t * (lt1 - lt0) / nt;
      const Real f = m.density(h, t);
      cells.emplace_back(f, f * dh * dt);
      total += f * dh * dt;
    }
  }
  std::sort(cells.begin(), cells.end());
  Real outside = std::max(0.0, 1.0 - total);  // beyond the grid: the far tails
  for (const auto& [f, p] : cells) {
    if (outside + p >= alpha) return f;
    outside += p;
  }
  return cells.back().first;
}

// Golden-section refinement of the largest value of g(theta) near theta0 (spacing d).
Real refine_max(const std::function<Real(Real)>& g, Real theta0, Real d) {
  Real a = theta0 - d, b = theta0 + d;
  const Real r = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 60; ++it) {
    const Real c = b - r * (b - a), e = a + r * (b - a);
    if (g(c) > g(e)) b = e;
    else a = c;
  }
  return 0.5 * (a + b);
}

}  // namespace

EnvironmentalContour environmental_contour(const JointModel& m, Real return_period_years, Real duration_hours,
                                           ContourMethod method, int n_points) {
  if (const std::string bad = m.check(); !bad.empty()) throw InputError("joint model: " + bad);
  if (!(duration_hours > 0)) throw InputError("the sea-state duration must be positive");
  if (!(return_period_years * hours_per_year > duration_hours))
    throw InputError("the return period must be longer than the sea-state duration");
  if (n_points < 8) throw InputError("a contour needs at least 8 points");
  EnvironmentalContour c;
  c.method = method;
  c.exceedance_probability = duration_hours / (return_period_years * hours_per_year);
  const Real p = c.exceedance_probability;
  std::function<Point(Real)> point;
  if (method != ContourMethod::highest_density) {
    // IFORM: beta = Phi^-1(1 - p) (Winterstein et al. 1993); ISORM: P(chi^2_2 > beta^2) = p, beta^2 = -2 ln p
    // (Chai & Leira 2018). Inverse Rosenblatt: h = F^-1(Phi(u1)), ln t = mu(h) + sigma(h) u2.
    c.beta = method == ContourMethod::iform ? -normal_quantile(p) : std::sqrt(-2 * std::log(p));
    point = [&m, beta = c.beta](Real th) {
      const Real u1 = beta * std::cos(th), u2 = beta * std::sin(th);
      const Real h = u1 > 0 ? m.hs_quantile_from_sf(normal_sf(u1)) : m.hs_quantile(normal_cdf(u1));
      return Point{h, std::exp(m.log_t_mean(h) + m.log_t_sd(h) * u2)};
    };
  } else {
    c.density_level = density_level(m, p);
    // The mode, then rays from it in scaled (h, ln t) coordinates to where f falls to the level.
    Real best = -1, hm = 0, ltm = 0;
    const Real h_top = m.hs_quantile_from_sf(1e-12);
    for (int i = 1; i < 400; ++i)
      for (int j = 1; j < 400; ++j) {
        const Real h = m.gamma + (h_top - m.gamma) * i / 400.0, lt = std::log(0.5) + std::log(60.0) * j / 400.0;
        const Real f = m.density(h, std::exp(lt));
        if (f > best) best = f, hm = h, ltm = lt;
      }
    const Real sh = h_top - m.gamma, slt = 1.0, level = c.density_level;
    point = [&m, hm, ltm, sh, slt, level](Real th) {
      auto at = [&](Real r) { return Point{hm + r * sh * std::cos(th), std::exp(ltm + r * slt * std::sin(th))}; };
      auto above = [&](Real r) {
        const Point q = at(r);
        return q.first > m.gamma && m.density(q.first, q.second) > level;
      };
      Real lo = 0, hi = 0.05;
      while (above(hi) && hi < 10) lo = hi, hi *= 1.5;
      for (int it = 0; it < 80; ++it) {
        const Real mid = 0.5 * (lo + hi);
        (above(mid) ? lo : hi) = mid;
      }
      return at(0.5 * (lo + hi));
    };
  }
  for (int k = 0; k < n_points; ++k) c.points.push_back(point(2 * pi * k / n_points));
  // Extremes from a dense sweep of the angle, refined.
  const int dense = 7200;
  Real th_h = 0, th_t = 0, best_h = -1, best_t = -1;
  for (int k = 0; k < dense; ++k) {
    const Real th = 2 * pi * k / dense;
    const Point q = point(th);
    if (q.first > best_h) best_h = q.first, th_h = th;
    if (q.second > best_t) best_t = q.second, th_t = th;
  }
  const Real step = 2 * pi / dense;
  const Point ph = point(refine_max([&](Real th) { return point(th).first; }, th_h, step));
  const Point pt = point(refine_max([&](Real th) { return point(th).second; }, th_t, step));
  c.max_hs = ph.first, c.t_at_max_hs = ph.second;
  c.max_t = pt.second, c.hs_at_max_t = pt.first;
  return c;
}

}  // namespace seaload
