// A function of two variables tabulated on a uniform grid, interpolated by 4 x 4-point Lagrange
// polynomials (cubic; the stencil moves inwards at the edges). M quantities of type T per node.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload::detail {

// Uniform nodes lo + k step, k = 0..n-1, and the 4-point Lagrange stencil around a coordinate.
struct Axis {
  Real lo = 0, step = 1;
  int n = 0;
  // First node of the stencil and the four weights.
  int stencil(Real x, std::array<Real, 4>& w) const {
    const Real s = (x - lo) / step;
    int first = static_cast<int>(std::floor(s)) - 1;
    first = std::max(0, std::min(n - 4, first));
    const Real t = s - first;
    w[0] = -(t - 1) * (t - 2) * (t - 3) / 6;
    w[1] = t * (t - 2) * (t - 3) / 2;
    w[2] = -t * (t - 1) * (t - 3) / 2;
    w[3] = t * (t - 1) * (t - 2) / 6;
    return first;
  }
  Real node(int k) const { return lo + k * step; }
};

template <class T, int M>
struct LagrangeTable {
  using Quantities = std::array<T, M>;
  Axis a, b;
  std::vector<Quantities> nodes;  // index ia * b.n + ib
  void resize() { nodes.assign(static_cast<size_t>(a.n) * b.n, Quantities{}); }
  Quantities& at(int ia, int ib) { return nodes[static_cast<size_t>(ia) * b.n + ib]; }
  Quantities interpolate(Real x, Real y) const {
    std::array<Real, 4> wa, wb;
    const int ia = a.stencil(x, wa), ib = b.stencil(y, wb);
    Quantities out{};
    for (int p = 0; p < 4; ++p)
      for (int q = 0; q < 4; ++q) {
        const Quantities& v = nodes[static_cast<size_t>(ia + p) * b.n + ib + q];
        const Real w = wa[p] * wb[q];
        for (int k = 0; k < M; ++k) out[k] += w * v[k];
      }
    return out;
  }
};

}  // namespace seaload::detail
