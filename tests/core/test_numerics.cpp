#include <gtest/gtest.h>

#include <cmath>

#include "seaload/core/numerics.hpp"

using namespace seaload;

TEST(Numerics, QuadratureRootsAndNormalLaw) {
  EXPECT_NEAR(integrate([](Real x) { return std::sin(x); }, 0, pi), 2.0, 1e-12);
  EXPECT_NEAR(integrate([](Real x) { return std::sqrt(x); }, 0, 1), 2.0 / 3, 1e-9);  // endpoint singularity
  EXPECT_NEAR(find_root([](Real x) { return x * x - 2; }, 0, 2), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(normal_cdf(1.959963984540054), 0.975, 1e-12);
  for (Real p : {1e-12, 1e-6, 0.01, 0.3, 0.5, 0.8, 0.999, 1 - 1e-9}) {
    const Real x = normal_quantile(p);
    EXPECT_NEAR((p < 0.5 ? normal_cdf(x) : normal_sf(x)) / (p < 0.5 ? p : 1 - p), 1.0, 1e-9) << p;
  }
  EXPECT_NEAR(normal_quantile(1.0 / 73050), -4.19424, 1e-4);
}
