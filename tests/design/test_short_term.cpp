// The short-term design table against closed forms: a response equal to the wave elevation (unit
// RAO) in an ISSC sea has m0 = Hs^2/16, so its significant amplitude is Hs/2, its zero-crossing
// period the spectrum's Tz, its most probable maximum sqrt(2 m0 ln N) and its p-fractile extreme
// sqrt(2 m0 ln(N / -ln p)) with N = D / Tz.
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/design/short_term.hpp"
#include "test_util.hpp"

using namespace seaload;

TEST(ShortTermDesign, UnitRaoInAnIsscSeaGivesTheWavesOwnStatistics) {
  std::vector<Real> omega;
  for (int i = 0; i <= 400; ++i) omega.push_back(0.05 + 0.02 * i);  // to 8.05 rad/s
  const TransferFunction unit("elevation", omega, {0, 90, 180}, {0}, TransferFunction::Grid(1, std::vector<std::vector<Real>>(3, std::vector<Real>(omega.size(), 1.0))));
  const Real hs = 4, tz = 8;
  const SpectrumPtr sea = issc_spectrum(hs, tz, PeriodKind::zero_crossing);
  ShortTermDesignOptions o;
  o.duration_hours = 3;
  o.fractile = 0.9;
  const auto rows = short_term_design_rows({unit}, *sea, "ISSC Hs 4 Tz 8", o);
  ASSERT_EQ(rows.size(), 3u);  // every heading
  const Real m0 = hs * hs / 16, N = 3 * 3600 / tz;
  for (const auto& r : rows) {
    EXPECT_NEAR(r.statistics.significant_amplitude / (hs / 2), 1.0, 2e-3);
    EXPECT_NEAR(r.statistics.rms / std::sqrt(m0), 1.0, 2e-3);
    EXPECT_NEAR(r.statistics.tz / tz, 1.0, 5e-3);  // the grid ends at 8 rad/s: m2 of the omega^-5 tail beyond it is left out
    EXPECT_NEAR(r.statistics.most_probable_maximum / std::sqrt(2 * m0 * std::log(N)), 1.0, 3e-3);
    EXPECT_NEAR(r.fractile_extreme / std::sqrt(2 * m0 * std::log(N / -std::log(0.9))), 1.0, 3e-3);
    EXPECT_GT(r.fractile_extreme, r.statistics.most_probable_maximum);  // p = 0.9 lies above the mode (p = 1/e)
  }
  test::expect_input_error([&] { short_term_design_rows({unit}, *sea, "x", {3, 1.5}); }, {"fractile"});
  // A response that is round-off at one heading (a symmetric hull's roll in head seas) has no row there.
  TransferFunction::Grid roll(1, std::vector<std::vector<Real>>(3, std::vector<Real>(omega.size(), 0.1)));
  roll[0][2].assign(omega.size(), 1e-17);
  const auto roll_rows = short_term_design_rows({TransferFunction("roll", omega, {0, 90, 180}, {0}, roll)}, *sea, "x", o);
  ASSERT_EQ(roll_rows.size(), 2u);
  EXPECT_EQ(roll_rows[1].heading_deg, 90);
}
