// Long-term statistics: the wave elevation itself (RAO = 1, no spectrum needed) against a
// brute-force sum over the IACS North Atlantic table; monotonicity; the RAO pipeline.
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/stats/long_term.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

ScatterDiagram iacs() { return read_scatter_diagram(std::string(SEALOAD_TEST_DATA) + "/iacs_rec34_north_atlantic.csv"); }

// Wave elevation: m0 = Hs^2/16 and nu0 = 1/Tz in every sea state, exactly.
std::vector<LongTermCase> elevation_cases(const ScatterDiagram& d) {
  std::vector<LongTermCase> cases;
  for (int i = 0; i < d.counts.rows(); ++i)
    for (int j = 0; j < d.counts.cols(); ++j)
      if (d.counts(i, j) > 0) {
        const Real m0 = d.hs[i] * d.hs[i] / 16, wz = 2 * pi / d.period[j];
        cases.push_back({d.probability(i, j), m0, m0 * wz * wz, d.hs[i], d.period[j], 180, 0});
      }
  return cases;
}

}  // namespace

TEST(LongTerm, WaveElevationMatchesABruteForceSum) {
  const ScatterDiagram d = iacs();
  const LongTermStatistics lt(elevation_cases(d), d.duration_hours);
  // Q(x) = sum p/Tz exp(-8 x^2 / Hs^2) / sum p/Tz, summed here straight from the table.
  auto brute = [&](Real x) {
    Real num = 0, den = 0;
    for (int i = 0; i < d.counts.rows(); ++i)
      for (int j = 0; j < d.counts.cols(); ++j) {
        const Real w = d.counts(i, j) / d.period[j];
        num += w * std::exp(-8 * x * x / (d.hs[i] * d.hs[i]));
        den += w;
      }
    return num / den;
  };
  Real previous = 1;
  for (Real x = 0.5; x < 20; x += 0.5) {
    const Real q = lt.exceedance_per_cycle(x);
    EXPECT_NEAR(q / brute(x), 1.0, 1e-12) << "x " << x;
    EXPECT_LT(q, previous);  // monotone
    previous = q;
  }
  // Design values: Q(x) = q, increasing as q falls and with the return period.
  for (Real q : {1e-4, 1e-6, 1e-8}) EXPECT_NEAR(brute(lt.value_at_probability(q)) / q, 1.0, 1e-8);
  EXPECT_LT(lt.value_at_probability(1e-6), lt.value_at_probability(1e-8));
  EXPECT_LT(lt.value_for_return_period(1), lt.value_for_return_period(20));
  EXPECT_LT(lt.value_for_return_period(20), lt.value_for_return_period(100));
  EXPECT_LT(lt.sea_state_grouped_value(20), lt.sea_state_grouped_value(100));
  // The mean up-crossing rate is sum p / Tz; 20 years hold about 1e8 cycles (IACS Rec. 34: ~1e-8).
  Real rate = 0;
  for (int i = 0; i < d.counts.rows(); ++i)
    for (int j = 0; j < d.counts.cols(); ++j) rate += d.probability(i, j) / d.period[j];
  EXPECT_NEAR(lt.mean_upcrossing_rate() / rate, 1.0, 1e-12);
  EXPECT_NEAR(lt.cycles(20) / (rate * 20 * 365.25 * 86400), 1.0, 1e-12);
  EXPECT_NEAR(std::log10(lt.cycles(20)), 7.9, 0.1);  // IACS Rec. 34's "about 1e-8 per cycle in 20 years"
  // A Weibull fits the tail; the largest sea states dominate the 1e-8 value.
  const auto w = lt.weibull_fit();
  EXPECT_GT(w.shape, 0.7);
  EXPECT_LT(w.shape, 1.5);
  EXPECT_LT(w.max_log_error, 0.2);
  const Real x8 = lt.value_at_probability(1e-8);
  const auto top = lt.dominant_sea_states(x8, 3);
  ASSERT_EQ(top.size(), 3u);
  EXPECT_GE(top[0].fraction, top[1].fraction);
  Real all = 0;
  for (const auto& c : lt.dominant_sea_states(x8, 1000)) all += c.fraction;
  EXPECT_NEAR(all, 1.0, 1e-12);
  test::expect_input_error([&] { lt.value_for_return_period(1e-5); }, {"longer than the sea-state duration"});
  test::expect_input_error([&] { lt.value_at_probability(0); }, {"between 0 and 1"});
}

TEST(LongTerm, RaoPipelineGivesTheWaveMomentsForAUnitRao) {
  // RAO = 1 on a wide grid: the pipeline's m0 per sea state is Hs^2/16 to the spectrum energy
  // beyond the grid (below 1e-3 for the table's sea states with 0.02..30 rad/s).
  std::vector<Real> w;
  for (Real x = 0.02; x <= 30; x *= 1.02) w.push_back(x);
  std::vector<std::vector<std::vector<Real>>> a(1, std::vector<std::vector<Real>>(1, std::vector<Real>(w.size(), 1.0)));
  const TransferFunction tf("elevation", w, {180.0}, {0.0}, a);
  LongTermSetup setup;
  setup.headings = {{180, 1.0}};
  setup.speeds = {{0, 1.0}};
  const ScatterDiagram d = iacs();
  const auto cases = long_term_cases(tf, d, setup);
  int checked = 0;
  for (const auto& c : cases) {
    EXPECT_NEAR(c.m0 / (c.hs * c.hs / 16), 1.0, 1e-3) << "Hs " << c.hs << " Tz " << c.period;
    if (c.period >= 4.5) {
      EXPECT_NEAR(2 * pi * std::sqrt(c.m0 / c.m2) / c.period, 1.0, 0.01);
    }
    ++checked;
  }
  EXPECT_GT(checked, 150);
  test::expect_input_error(
      [&] {
        LongTermSetup bad = setup;
        bad.headings = {{180, 0.7}};
        long_term_cases(tf, d, bad);
      },
      {"heading probabilities must sum to 1"});
}
