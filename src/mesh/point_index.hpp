// Finds points within a tolerance of each other through a hash grid of cell size = tolerance.
#pragma once
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload::detail {

class PointIndex {
 public:
  explicit PointIndex(Real tolerance) : tol_(tolerance) {}

  // Index of a stored point within the tolerance of p, or -1.
  int find(const Vec3& p) const {
    const auto c = cell(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == grid_.end()) continue;
          for (int i : it->second)
            if ((points_[i] - p).norm() <= tol_) return i;
        }
    return -1;
  }
  int insert(const Vec3& p) {
    const int i = static_cast<int>(points_.size());
    points_.push_back(p);
    const auto c = cell(p);
    grid_[key(c[0], c[1], c[2])].push_back(i);
    return i;
  }

 private:
  std::array<int64_t, 3> cell(const Vec3& p) const {
    return {static_cast<int64_t>(std::floor(p.x() / tol_)), static_cast<int64_t>(std::floor(p.y() / tol_)),
            static_cast<int64_t>(std::floor(p.z() / tol_))};
  }
  static uint64_t key(int64_t i, int64_t j, int64_t k) {
    return (static_cast<uint64_t>(i) * 73856093u) ^ (static_cast<uint64_t>(j) * 19349663u) ^
           (static_cast<uint64_t>(k) * 83492791u);
  }
  Real tol_;
  std::vector<Vec3> points_;
  std::unordered_map<uint64_t, std::vector<int>> grid_;
};

}  // namespace seaload::detail
