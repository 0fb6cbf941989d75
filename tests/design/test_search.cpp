// The worst-case search against a dense brute-force grid on a function with several local maxima,
// its log, and its refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/design/search.hpp"

using namespace seaload;

namespace {

// Four bumps over heading (deg) x speed (kn); the highest (1.0 at 132 deg, 7.3 kn) is not the
// widest, and a broad one (0.8) sits at the box's edge.
Real bumps(const std::vector<Real>& x) {
  const Real h = x[0], u = x[1];
  auto bump = [&](Real a, Real h0, Real u0, Real sh, Real su) {
    return a * std::exp(-0.5 * (std::pow((h - h0) / sh, 2) + std::pow((u - u0) / su, 2)));
  };
  return bump(0.8, 180, 0, 40, 5) + bump(1.0, 132, 7.3, 9, 1.5) + bump(0.6, 60, 10, 15, 2) + bump(0.5, 20, 3, 10, 2);
}

}  // namespace

TEST(Search, ReachesTheBruteForceMaximumInFarFewerEvaluations) {
  // Brute force every 0.5 deg and 0.05 kn: 361 x 241 = 87 001 evaluations.
  Real brute = -1;
  std::vector<Real> at;
  for (int i = 0; i <= 360; ++i)
    for (int j = 0; j <= 240; ++j) {
      const std::vector<Real> x{0.5 * i, 0.05 * j};
      if (bumps(x) > brute) {
        brute = bumps(x);
        at = x;
      }
    }
  for (GlobalSearch global : {GlobalSearch::direct_l, GlobalSearch::crs2, GlobalSearch::mlsl}) {
    int calls = 0;
    SearchOptions o;
    o.global = global;
    const SearchResult r = maximise({{"heading_deg", 0, 180}, {"speed_kn", 0, 12}},
                                    [&](const std::vector<Real>& x) {
                                      ++calls;
                                      return bumps(x);
                                    },
                                    o);
    const std::string name = enum_name(global);
    // Within the grid's resolution: at least the grid's best, less what half a cell can hide.
    EXPECT_GE(r.value, brute - 1e-4) << name;
    EXPECT_NEAR(r.x[0], at[0], 0.5) << name;
    EXPECT_NEAR(r.x[1], at[1], 0.05) << name;
    EXPECT_LT(r.evaluations, 300) << name;
    EXPECT_LT(r.evaluations, 87001 / 100) << name;
    // The log: every evaluation, in order, with the value the function gave there.
    EXPECT_EQ(r.evaluations, calls) << name;
    ASSERT_EQ(r.log.size(), static_cast<size_t>(calls)) << name;
    Real best = -1;
    for (const SearchEvaluation& e : r.log) {
      EXPECT_EQ(e.value, bumps(e.x));
      best = std::max(best, e.value);
    }
    EXPECT_EQ(best, r.value) << name;
    EXPECT_EQ(r.log.back().phase, "polish") << name;
    EXPECT_FALSE(r.global_outcome.empty());
    EXPECT_FALSE(r.polish_outcome.empty());
  }
}

TEST(Search, AFixedVariableIsHeldAndBadRangesAreRefusedBeforeAnyEvaluation) {
  int calls = 0;
  auto f = [&](const std::vector<Real>& x) {
    ++calls;
    return bumps(x);
  };
  const SearchResult r = maximise({{"heading_deg", 0, 180}, {"speed_kn", 7.3, 7.3}}, f);
  for (const SearchEvaluation& e : r.log) EXPECT_EQ(e.x[1], 7.3);
  EXPECT_NEAR(r.x[0], 132, 0.5);
  calls = 0;
  EXPECT_THROW(maximise({{"heading_deg", 180, 0}}, f), InputError);
  EXPECT_THROW(maximise({{"heading_deg", 0, 0}}, f), InputError);
  EXPECT_THROW(maximise({{"heading_deg", 0, std::nan("")}}, f), InputError);
  SearchOptions o;
  o.global_evaluations = 0;
  EXPECT_THROW(maximise({{"heading_deg", 0, 180}}, f, o), InputError);
  EXPECT_EQ(calls, 0);
}
