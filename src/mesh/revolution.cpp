#include "mesh/revolution.hpp"

#include <cmath>
#include <cstdlib>

namespace seaload::detail {

int arc_segments(Real arc, Real h) { return arc <= 0 ? 0 : std::max(1, static_cast<int>(std::lround(arc / h))); }

std::vector<std::vector<int>> add_ring_surface(Mesh& m, const std::vector<Ring>& rings, const RingMap& map,
                                               std::vector<Face>& faces) {
  std::vector<std::vector<int>> nodes;
  std::vector<std::vector<Real>> u;  // position of each node along its ring, 0..1
  for (const Ring& r : rings) {
    std::vector<int> ids;
    std::vector<Real> us;
    const int n = r.radius > 0 ? std::max(1, r.segments) : 0;
    for (int k = 0; k <= n; ++k) {
      const Real t = n == 0 ? 0.0 : static_cast<Real>(k) / n;
      ids.push_back(static_cast<int>(m.vertices.size()));
      m.vertices.push_back(map(r.axial, r.radius, r.angle_begin + (r.angle_end - r.angle_begin) * t));
      us.push_back(t);
    }
    nodes.push_back(ids);
    u.push_back(us);
  }
  for (size_t s = 0; s + 1 < rings.size(); ++s) {
    const auto &A = nodes[s], &B = nodes[s + 1];
    const auto &ua = u[s], &ub = u[s + 1];
    const size_t na = A.size() - 1, nb = B.size() - 1;
    size_t i = 0, j = 0;
    while (i < na || j < nb) {
      // A quad only where both rings' nodes line up on both sides (a flat trapezoid on a body of revolution).
      if (i < na && j < nb && std::abs(ua[i] - ub[j]) < 1e-9 && std::abs(ua[i + 1] - ub[j + 1]) < 1e-9) {
        faces.push_back({A[i], A[i + 1], B[j + 1], B[j]});
        ++i, ++j;
      } else if (j >= nb || (i < na && (ua[i + 1] < ub[j + 1] - 1e-9 ||
                                        (std::abs(ua[i + 1] - ub[j + 1]) < 1e-9 && na >= nb)))) {
        // At a tie the ring with more nodes advances first: a rule that does not depend on the
        // sweep direction, so a mirror-symmetric body gets a mirror-symmetric triangulation.
        faces.push_back({A[i], A[i + 1], B[j], -1});
        ++i;
      } else {
        faces.push_back({A[i], B[j + 1], B[j], -1});
        ++j;
      }
    }
  }
  return nodes;
}

Real panel_size_for_count(int target, Real h_min, Real h_max, const std::function<int(Real)>& count) {
  Real lo = std::log(h_min), hi = std::log(h_max);  // count falls as h grows
  Real best_h = h_max;
  int best_err = -1;
  for (int it = 0; it < 40; ++it) {
    const Real mid = 0.5 * (lo + hi);
    const int n = count(std::exp(mid));
    const int err = std::abs(n - target);
    if (best_err < 0 || err < best_err) best_err = err, best_h = std::exp(mid);
    if (n == target) break;
    (n > target ? lo : hi) = mid;
  }
  return best_h;
}

}  // namespace seaload::detail
