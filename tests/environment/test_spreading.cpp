#include <gtest/gtest.h>

#include <cmath>

#include "seaload/core/numerics.hpp"
#include "seaload/environment/spreading.hpp"

using namespace seaload;

TEST(Spreading, DensityIntegratesToOneAndWeightsSumToOne) {
  for (SpreadingKind kind : {SpreadingKind::cos_2s, SpreadingKind::cos_n})
    for (Real e : {1.0, 2.0, 4.0, 10.0, 25.0}) {
      const Spreading s{kind, e};
      EXPECT_NEAR(integrate([&](Real t) { return s.density(t); }, -pi, pi, 1e-12), 1.0, 1e-9);
      for (int n : {1, 5, 12, 36}) {
        Real total = 0;
        for (const auto& d : discretise(s, n)) total += d.weight;
        EXPECT_NEAR(total, 1.0, 1e-14);
      }
    }
}

TEST(Spreading, MeanDirectionCosineOfCos2s) {
  // For D = C cos^2s(theta/2): E[cos theta] = s / (s + 1) (Longuet-Higgins, Cartwright & Smith 1963).
  for (Real s : {1.0, 4.0, 15.0}) {
    const auto dirs = discretise({SpreadingKind::cos_2s, s}, 720);
    Real mean = 0;
    for (const auto& d : dirs) mean += d.weight * std::cos(d.offset);
    EXPECT_NEAR(mean, s / (s + 1), 2e-5);
  }
  // Symmetric about the main direction.
  const auto dirs = discretise({SpreadingKind::cos_n, 2.0}, 9);
  for (size_t i = 0; i < dirs.size(); ++i) {
    EXPECT_NEAR(dirs[i].offset, -dirs[dirs.size() - 1 - i].offset, 1e-14);
    EXPECT_NEAR(dirs[i].weight, dirs[dirs.size() - 1 - i].weight, 1e-14);
  }
}
