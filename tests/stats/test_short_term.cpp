#include <gtest/gtest.h>

#include <cmath>

#include "seaload/core/numerics.hpp"
#include "seaload/stats/short_term.hpp"

using namespace seaload;

TEST(ShortTerm, ClosedForms) {
  const Real m0 = 2.25;  // sigma = 1.5
  EXPECT_NEAR(rayleigh_exceedance(2 * 1.5, m0), std::exp(-2.0), 1e-15);  // P(A > 2 sigma) = e^-2
  ResponseMoments m{m0, 0, m0 * 0.25, m0 * 0.25 * 0.25 / 0.81};  // omega_z = 0.5 rad/s, eps^2 = 1 - 0.81
  const ShortTermStatistics s = short_term_statistics(m, 3 * 3600);
  EXPECT_NEAR(s.rms, 1.5, 1e-15);
  EXPECT_NEAR(s.significant_amplitude, 3.0, 1e-15);
  EXPECT_NEAR(s.significant_double_amplitude, 6.0, 1e-15);
  EXPECT_NEAR(s.tz, 4 * pi, 1e-12);
  EXPECT_NEAR(s.bandwidth, std::sqrt(0.19), 1e-12);
  const Real N = 3 * 3600 / (4 * pi);
  EXPECT_NEAR(s.cycles, N, 1e-9);
  EXPECT_NEAR(s.most_probable_maximum, 1.5 * std::sqrt(2 * std::log(N)), 1e-12);  // MPM = sigma sqrt(2 ln N)
  EXPECT_GT(s.expected_maximum, s.most_probable_maximum);
  // The largest of N Rayleigh maxima stays below sqrt(2 m0 ln N) with probability 1/e.
  EXPECT_NEAR(maximum_fractile(m0, N, std::exp(-1.0)), s.most_probable_maximum, 1e-12);
  // The p-fractile satisfies exp(-N exp(-x^2 / 2 m0)) = p.
  const Real x90 = maximum_fractile(m0, N, 0.9);
  EXPECT_NEAR(std::exp(-N * std::exp(-x90 * x90 / (2 * m0))), 0.9, 1e-12);
}

TEST(ShortTerm, RiceDistributionLimits) {
  const Real m0 = 4.0;
  for (Real x : {0.5, 2.0, 5.0}) {
    EXPECT_NEAR(rice_exceedance(x, m0, 1e-9), rayleigh_exceedance(x, m0), 1e-12);  // narrow band: Rayleigh
    EXPECT_NEAR(rice_exceedance(x, m0, 1.0), normal_sf(x / 2.0), 1e-12);           // broad band: Gaussian maxima
  }
  // In between it lies between the two, and it is a probability of maxima: 1 at -infinity.
  EXPECT_NEAR(rice_exceedance(-50, m0, 0.5), 1.0, 1e-12);
  const Real mid = rice_exceedance(3.0, m0, 0.6);
  EXPECT_LT(mid, rayleigh_exceedance(3.0, m0));
  EXPECT_GT(mid, normal_sf(1.5));
}
