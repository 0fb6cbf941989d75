// The translating-pulsating wave part tabulated over a box of panel pairs (see the header).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "green/lagrange_table.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/green/translating_pulsating.hpp"

namespace seaload {

TranslatingPulsatingTable::TranslatingPulsatingTable(const TranslatingPulsatingBox& box, Real omega, Real U, Real gravity, const Points& points)
    : box_(box) {
  if (!(box.v_max < 0) || !(box.v_min <= box.v_max) || !(box.x_min <= box.x_max) || !(box.y_max >= 0))
    throw InputError("translating-pulsating table: the box needs x_min <= x_max, y_max >= 0 and v_min <= v_max < 0, found x " +
                     std::to_string(box.x_min) + " to " + std::to_string(box.x_max) + ", y to " + std::to_string(box.y_max) +
                     ", v " + std::to_string(box.v_min) + " to " + std::to_string(box.v_max));
  // Fine nodes, |v_max| / 6 apart, where H varies on the shallowest pairs' depth; the radiated
  // waves, K = omega^2 / g, need K h <= 0.5 for their part (all the damping) to 1e-3, while
  // e^{K v_max} > 1e-3.
  Real fine = -box.v_max / 6;
  const Real K = omega * omega / gravity;
  if (-K * box.v_max < 7) fine = std::min(fine, std::max(0.5 / K, -box.v_max / 10));
  // Near the free surface (|v_max| << |v_min|) H's sharp part lies about X = 0 (its transverse
  // waves, ~sqrt(U^2 (|V| + |Y|) / g) wide) and Y = 0; elsewhere it varies on the waves' scale
  // (0.5 / K, 0.5 U^2 / g for the Kelvin waves) or a sixth of the box's mean depth: the steps grow
  // by 1.25 from the fine ones at X = 0, Y = 0 and V = v_max up to that.
  Real wave = 0.5 / K;
  if (U != 0 && -gravity / (U * U) * box.v_max < 7) wave = std::min(wave, 0.5 * U * U / gravity);
  const Real coarse = std::max(fine, std::min(wave, -(box.v_min + box.v_max) / 12));
  constexpr Real ratio = 1.25;
  const Real x0 = std::clamp(0.0, box.x_min, box.x_max);
  std::vector<Real> left = detail::graded_nodes(x0, box.x_min, fine, coarse, ratio), right = detail::graded_nodes(x0, box.x_max, fine, coarse, ratio);
  if (box.x_min == x0) left = {x0};
  if (box.x_max == x0) right = {x0};
  x_ = left;
  x_.insert(x_.end(), right.begin() + 1, right.end());
  if (static_cast<int>(x_.size()) < 4) x_ = detail::graded_nodes(box.x_min, box.x_min + 3 * fine, fine, fine, 1);
  // The Y axis with two mirror nodes below 0.
  const std::vector<Real> y = detail::graded_nodes(0, box.y_max, fine, coarse, ratio);
  y_ = {-y[2], -y[1]};
  y_.insert(y_.end(), y.begin(), y.end());
  v_ = detail::graded_nodes(box.v_max, box.v_min, fine, coarse, ratio);
  const int nx = static_cast<int>(x_.size()), ny = static_cast<int>(y_.size()), nv = static_cast<int>(v_.size());
  const auto index = [&](int ix, int iy, int iv) { return (static_cast<size_t>(ix) * ny + iy) * nv + iv; };
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  values_.assign(static_cast<size_t>(nx) * ny * nv, {Complex(nan, nan), Complex(nan, nan), Complex(nan, nan), Complex(nan, nan), Complex(nan, nan)});
  // The nodes to evaluate: all, or those of the stencils the points fall in; a node of the two
  // rows below Y = 0 stands for its mirror image.
  std::vector<char> needed(values_.size(), points ? 0 : 1);
  if (points) {
    covered_.assign(values_.size(), 0);
    std::array<std::array<Real, 4>, 3> w;
    points([&](Real X, Real Y, Real V) {
      const std::array<int, 3> first = stencil(X, std::abs(Y), V, w);
      covered_[index(first[0], first[1], first[2])] = 1;
    });
    for (int ix = 0; ix < nx; ++ix)
      for (int iy = 0; iy < ny; ++iy)
        for (int iv = 0; iv < nv; ++iv) {
          if (!covered_[index(ix, iy, iv)]) continue;
          for (int p = 0; p < 4; ++p)
            for (int q = 0; q < 4; ++q)
              for (int r = 0; r < 4; ++r) {
                const int y = iy + q < 2 ? 4 - (iy + q) : iy + q;
                needed[index(ix + p, y, iv + r)] = 1;
              }
        }
  }
  std::vector<size_t> evaluate;
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 2; iy < ny; ++iy)
      for (int iv = 0; iv < nv; ++iv)
        if (needed[index(ix, iy, iv)]) evaluate.push_back(index(ix, iy, iv));
  evaluated_ = static_cast<int>(evaluate.size());
  // Evaluated in parallel, after one outside the parallel loop has checked the domain (an
  // exception must not leave it); the two rows below 0 their mirror images.
  constexpr Real tolerance = 1e-6;
  translating_pulsating(x_[0], 0, v_.back(), omega, U, gravity, tolerance);
#pragma omp parallel for schedule(dynamic, 8)
  for (size_t n = 0; n < evaluate.size(); ++n) {
    const size_t k = evaluate[n];
    const int iv = static_cast<int>(k % nv), iy = static_cast<int>((k / nv) % ny), ix = static_cast<int>(k / (static_cast<size_t>(nv) * ny));
    const TranslatingPulsatingTerm t = translating_pulsating(x_[ix], y_[iy], v_[iv], omega, U, gravity, tolerance);
    values_[k] = {t.value, t.gradient(0), t.gradient(1), t.gradient(2), t.d2_dx2};
  }
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < 2; ++iy)
      for (int iv = 0; iv < nv; ++iv) {
        std::array<Complex, 5> v = values_[index(ix, 4 - iy, iv)];
        v[2] = -v[2];
        values_[index(ix, iy, iv)] = v;
      }
}

std::array<int, 3> TranslatingPulsatingTable::stencil(Real X, Real ay, Real V, std::array<std::array<Real, 4>, 3>& w) const {
  return {detail::graded_stencil(x_, X, w[0]), detail::graded_stencil(y_, ay, w[1]), detail::graded_stencil(v_, V, w[2])};
}

TranslatingPulsatingTerm TranslatingPulsatingTable::operator()(Real X, Real Y, Real V) const {
  const Real ay = std::abs(Y), slack = 1e-9 * (1 + std::abs(box_.v_min));
  if (X < box_.x_min - slack || X > box_.x_max + slack || ay > box_.y_max + slack || V < box_.v_min - slack || V > box_.v_max + slack)
    throw InputError("translating-pulsating table: the point (" + std::to_string(X) + ", " + std::to_string(Y) + ", " +
                     std::to_string(V) + ") lies outside the box it was built for");
  std::array<std::array<Real, 4>, 3> w;
  const auto [ix, iy, iv] = stencil(X, ay, V, w);
  const auto &wx = w[0], &wy = w[1], &wv = w[2];
  const int ny = static_cast<int>(y_.size()), nv = static_cast<int>(v_.size());
  if (!covered_.empty() && !covered_[(static_cast<size_t>(ix) * ny + iy) * nv + iv])
    throw InputError("translating-pulsating table: the point (" + std::to_string(X) + ", " + std::to_string(Y) + ", " + std::to_string(V) +
                     ") is not among the points it was built for");
  std::array<Complex, 5> sum{};
  for (int p = 0; p < 4; ++p)
    for (int q = 0; q < 4; ++q) {
      const Real w = wx[p] * wy[q];
      const size_t row = (static_cast<size_t>(ix + p) * ny + iy + q) * nv + iv;
      for (int r = 0; r < 4; ++r) {
        const std::array<Complex, 5>& v = values_[row + r];
        const Real wr = w * wv[r];
        for (int k = 0; k < 5; ++k) sum[k] += wr * v[k];
      }
    }
  TranslatingPulsatingTerm out;
  const Real sign = Y < 0 ? -1.0 : 1.0;
  out.value = sum[0];
  out.gradient << sum[1], sign * sum[2], sum[3];
  out.d2_dx2 = sum[4];
  return out;
}

}  // namespace seaload
