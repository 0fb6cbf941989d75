// The translating-pulsating wave part tabulated over a box of panel pairs (see the header).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "green/lagrange_table.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/green/translating_pulsating.hpp"

namespace seaload {

namespace {

// The node spacing H needs at depth d = |V| (see the header), the box's shallowest pairs at d_top:
// fine about X = 0 and Y = 0, coarse where the steps have grown by 1.25 to the waves' scale.
struct Spacing {
  Real fine, coarse;
};
Spacing spacing_at(Real d, Real d_top, Real omega, Real U, Real gravity, Real mean_depth) {
  // Fine nodes d / 6 apart, where H varies on the pairs' depth. Away from X = 0 and Y = 0 (its
  // sharp part near the free surface: the transverse waves, ~sqrt(U^2 (|V| + |Y|) / g) wide, and
  // the short waves along the track) H varies on the waves' scale, 0.5 / K for the radiated waves
  // (K = omega^2 / g), 0.5 U^2 / g for the Kelvin waves, or a sixth of the box's mean depth.
  Real fine = d / 6, wave = std::min(mean_depth / 6, 0.5 * gravity / (omega * omega));
  // A wave system of wavenumber k needs k h <= 0.5 for its part to 1e-3 in the layers it reaches:
  // where e^{-k d_top} > 1e-3 (it reaches the pairs at all) and e^{-k (d - d_top)} is above 1e-3
  // of the shallowest's for the radiated waves (their part is all of the damping: a deep sphere's
  // at k r 2 was 0.8 % off without it) and 1e-2 for the Kelvin waves (1e-3 moved SWATH-B's
  // coefficients at 5.8 kn by < 0.2 % for 1.46 times the nodes); the fine nodes too, but not
  // below d_top / 10.
  auto resolve = [&](Real k, Real reach) {
    if (k * d_top < 7 && k * (d - d_top) < reach) {
      fine = std::min(fine, std::max(0.5 / k, d_top / 10));
      wave = std::min(wave, 0.5 / k);
    }
  };
  resolve(omega * omega / gravity, 7);
  if (U != 0) resolve(gravity / (U * U), 4.6);
  return {fine, std::max(fine, wave)};
}

}  // namespace

TranslatingPulsatingTable::TranslatingPulsatingTable(const TranslatingPulsatingBox& box, Real omega, Real U, Real gravity, const Points& points)
    : box_(box) {
  if (!(box.v_max < 0) || !(box.v_min <= box.v_max) || !(box.x_min <= box.x_max) || !(box.y_max >= 0))
    throw InputError("translating-pulsating table: the box needs x_min <= x_max, y_max >= 0 and v_min <= v_max < 0, found x " +
                     std::to_string(box.x_min) + " to " + std::to_string(box.x_max) + ", y to " + std::to_string(box.y_max) +
                     ", v " + std::to_string(box.v_min) + " to " + std::to_string(box.v_max));
  constexpr Real ratio = 1.25;
  const Real mean_depth = -(box.v_min + box.v_max) / 2;
  auto at = [&](Real v) { return spacing_at(-v, -box.v_max, omega, U, gravity, mean_depth); };
  // The V nodes from v_max down, each step 1.25 times the last up to the coarse spacing of its
  // depth, the last at or below v_min (at least four).
  std::vector<Real> down = {box.v_max};
  for (Real step = at(box.v_max).fine; down.back() > box.v_min * (1 + 1e-12) || down.size() < 4;) {
    down.push_back(down.back() - step);
    step = std::min(step * ratio, at(down.back()).coarse);
  }
  v_.assign(down.rbegin(), down.rend());
  // Each layer's X and Y nodes graded from X = 0 and Y = 0 by its own depth's spacing (deep
  // layers need far fewer than the shallowest), Y with two mirror nodes below 0.
  size_t offset = 0;
  for (Real v : v_) {
    const Spacing s = at(v);
    Layer layer;
    const Real x0 = std::clamp(0.0, box.x_min, box.x_max);
    std::vector<Real> left = detail::graded_nodes(x0, box.x_min, s.fine, s.coarse, ratio), right = detail::graded_nodes(x0, box.x_max, s.fine, s.coarse, ratio);
    if (box.x_min == x0) left = {x0};
    if (box.x_max == x0) right = {x0};
    layer.x = left;
    layer.x.insert(layer.x.end(), right.begin() + 1, right.end());
    if (layer.x.size() < 4) layer.x = detail::graded_nodes(box.x_min, box.x_min + 3 * s.fine, s.fine, s.fine, 1);
    const std::vector<Real> y = detail::graded_nodes(0, box.y_max, s.fine, s.coarse, ratio);
    layer.y = {-y[2], -y[1]};
    layer.y.insert(layer.y.end(), y.begin(), y.end());
    layer.offset = offset;
    offset += layer.x.size() * layer.y.size();
    layers_.push_back(std::move(layer));
  }
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  values_.assign(offset, {Complex(nan, nan), Complex(nan, nan), Complex(nan, nan), Complex(nan, nan), Complex(nan, nan)});
  // The nodes to evaluate: all, or those of the stencils the points fall in; a node of a layer's
  // two rows below Y = 0 stands for its mirror image.
  std::vector<char> needed(values_.size(), points ? 0 : 1);
  if (points) {
    covered_.assign(values_.size(), 0);
    std::array<Real, 4> wv, wx, wy;
    points([&](Real X, Real Y, Real V) {
      const int iv = detail::graded_stencil(v_, V, wv);
      for (int r = 0; r < 4; ++r) {
        const Layer& l = layers_[static_cast<size_t>(iv + r)];
        const int ix = detail::graded_stencil(l.x, X, wx), iy = detail::graded_stencil(l.y, std::abs(Y), wy);
        covered_[l.index(ix, iy)] = 1;
      }
    });
    for (const Layer& l : layers_)
      for (int ix = 0; ix < l.nx(); ++ix)
        for (int iy = 0; iy < l.ny(); ++iy) {
          if (!covered_[l.index(ix, iy)]) continue;
          for (int p = 0; p < 4; ++p)
            for (int q = 0; q < 4; ++q) needed[l.index(ix + p, iy + q < 2 ? 4 - (iy + q) : iy + q)] = 1;
        }
  }
  struct Node {
    size_t index;
    Real x, y, v;
  };
  std::vector<Node> evaluate;
  for (size_t iv = 0; iv < layers_.size(); ++iv) {
    const Layer& l = layers_[iv];
    for (int ix = 0; ix < l.nx(); ++ix)
      for (int iy = 2; iy < l.ny(); ++iy)
        if (needed[l.index(ix, iy)]) evaluate.push_back({l.index(ix, iy), l.x[static_cast<size_t>(ix)], l.y[static_cast<size_t>(iy)], v_[iv]});
  }
  evaluated_ = static_cast<int>(evaluate.size());
  // Evaluated in parallel, after one outside the parallel loop has checked the domain (an
  // exception must not leave it); the two rows below 0 their mirror images.
  constexpr Real tolerance = 1e-5;
  translating_pulsating(box.x_min, 0, v_.front(), omega, U, gravity, tolerance);
#pragma omp parallel for schedule(dynamic, 8)
  for (size_t n = 0; n < evaluate.size(); ++n) {
    const Node& node = evaluate[n];
    const TranslatingPulsatingTerm t = translating_pulsating(node.x, node.y, node.v, omega, U, gravity, tolerance);
    values_[node.index] = {t.value, t.gradient(0), t.gradient(1), t.gradient(2), t.d2_dx2};
  }
  for (const Layer& l : layers_)
    for (int ix = 0; ix < l.nx(); ++ix)
      for (int iy = 0; iy < 2; ++iy) {
        std::array<Complex, 5> v = values_[l.index(ix, 4 - iy)];
        v[2] = -v[2];
        values_[l.index(ix, iy)] = v;
      }
}

TranslatingPulsatingTerm TranslatingPulsatingTable::operator()(Real X, Real Y, Real V) const {
  const Real ay = std::abs(Y), slack = 1e-9 * (1 + std::abs(box_.v_min));
  if (X < box_.x_min - slack || X > box_.x_max + slack || ay > box_.y_max + slack || V < box_.v_min - slack || V > box_.v_max + slack)
    throw InputError("translating-pulsating table: the point (" + std::to_string(X) + ", " + std::to_string(Y) + ", " +
                     std::to_string(V) + ") lies outside the box it was built for");
  std::array<Real, 4> wv, wx, wy;
  const int iv = detail::graded_stencil(v_, V, wv);
  std::array<Complex, 5> sum{};
  for (int r = 0; r < 4; ++r) {
    const Layer& l = layers_[static_cast<size_t>(iv + r)];
    const int ix = detail::graded_stencil(l.x, X, wx), iy = detail::graded_stencil(l.y, ay, wy);
    if (!covered_.empty() && !covered_[l.index(ix, iy)])
      throw InputError("translating-pulsating table: the point (" + std::to_string(X) + ", " + std::to_string(Y) + ", " + std::to_string(V) +
                       ") is not among the points it was built for");
    for (int p = 0; p < 4; ++p)
      for (int q = 0; q < 4; ++q) {
        const std::array<Complex, 5>& v = values_[l.index(ix + p, iy + q)];
        const Real w = wv[r] * wx[p] * wy[q];
        for (int k = 0; k < 5; ++k) sum[k] += w * v[k];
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
