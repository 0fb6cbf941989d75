// Operability against hand-computed limits. A response equal to the wave elevation times c (RAO
// c, phase irrelevant) in an ISSC sea of (Hs, Tz) at zero speed has m0 = c^2 Hs^2 / 16 and
// m2 = m0 (2 pi / Tz)^2 (the definition of Tz), so its RMS is c Hs / 4: the limiting Hs of an
// RMS limit L is 4 L / c; of exceedance probability P of a level a, 4 a / (c sqrt(-2 ln P)); of
// Ochi's slamming probability P with clearance a and threshold velocity v,
// Hs^2 = 16 / c^2 (a^2 + v^2 (Tz / 2 pi)^2) / (-2 ln P).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "seaload/core/errors.hpp"
#include "seaload/design/operability.hpp"
#include "seaload/environment/spectrum.hpp"

using namespace seaload;

namespace {

TransferFunction constant_rao(const std::string& name, Real c) {
  std::vector<Real> omega;
  // To 60 rad/s: the ISSC tail beyond holds 1e-4 of m2 (S ~ omega^-5), at 12 rad/s it was 3e-3.
  for (int i = 0; i <= 200; ++i) omega.push_back(0.05 + 0.02 * i);
  for (int i = 1; i <= 280; ++i) omega.push_back(4.05 + 0.2 * i);
  return TransferFunction(name, omega, {180}, {0}, TransferFunction::Grid(1, {std::vector<Real>(omega.size(), c)}));
}

ResponseMoments moments_in(const TransferFunction& tf, Real hs, Real tz) {
  SpectrumRequest r;
  r.type = SpectrumType::issc;
  r.hs = hs;
  r.period = tz;
  r.period_kind = PeriodKind::zero_crossing;
  return response_moments(tf, *make_spectrum(r), 180, 0);
}

}  // namespace

TEST(Operability, LimitingHsOfEachStatisticAgainstTheHandComputedOne) {
  const Real c = 0.8, tz = 8.0;
  const TransferFunction tf = constant_rao("x", c);
  const ResponseMoments m = moments_in(tf, 3.0, tz);
  EXPECT_NEAR(m.m0, c * c * 9 / 16, 2e-4 * m.m0);
  OperabilityCriterion rms{"rms", "x", CriterionStatistic::rms, 0.5, 0, 0, ""};
  EXPECT_NEAR(criterion_limiting_hs(rms, m, 3.0, 9.81), 4 * 0.5 / c, 1e-3);
  OperabilityCriterion sig{"sig", "x", CriterionStatistic::significant, 0.5, 0, 0, ""};
  EXPECT_NEAR(criterion_limiting_hs(sig, m, 3.0, 9.81), 2 * 0.5 / c, 1e-3);
  OperabilityCriterion wet{"wet", "x", CriterionStatistic::exceedance_probability, 0.05, 2.0, 0, ""};
  EXPECT_NEAR(criterion_limiting_hs(wet, m, 3.0, 9.81), 4 * 2.0 / (c * std::sqrt(-2 * std::log(0.05))), 2e-3);
  const Real v = ochi_threshold_velocity(73.2, 9.81);
  EXPECT_NEAR(v, 0.093 * std::sqrt(9.81 * 73.2), 1e-12);
  OperabilityCriterion slam{"slam", "x", CriterionStatistic::slamming_probability, 0.03, 2.0, v, ""};
  const Real by_hand = 4 / c * std::sqrt((4.0 + v * v * std::pow(tz / (2 * pi), 2)) / (-2 * std::log(0.03)));
  EXPECT_NEAR(criterion_limiting_hs(slam, m, 3.0, 9.81), by_hand, 2e-3 * by_hand);
  // At that Hs the statistic equals the limit.
  EXPECT_NEAR(criterion_value(slam, moments_in(tf, by_hand, tz), 9.81), 0.03, 2e-4);
  EXPECT_NEAR(criterion_value(wet, moments_in(tf, 3.0, tz), 9.81), std::exp(-4.0 / (2 * c * c * 9 / 16)), 1e-4);
}

TEST(Operability, MotionSicknessIncidenceAfterOHanlonAndMcCauley) {
  // The model's own numbers: at omega = 1 rad/s, mu = -0.819, so a mean |a| of g 10^-0.819 =
  // 0.1517 g makes half the people sick in 2 hours, and 10^(-0.819 - 0.4 x 1.2816) g a tenth.
  EXPECT_NEAR(motion_sickness_incidence(9.81 * std::pow(10.0, -0.819), 1.0, 9.81), 50.0, 1e-9);
  EXPECT_NEAR(motion_sickness_incidence(9.81 * std::pow(10.0, -0.819 - 0.4 * 1.2815515655446004), 1.0, 9.81), 10.0, 1e-9);
  // Away from 1 rad/s people tolerate more: mu = -0.819 + 2.32 (log10 2)^2 at 2 rad/s.
  EXPECT_NEAR(motion_sickness_incidence(9.81 * std::pow(10.0, -0.819 + 2.32 * std::pow(std::log10(2.0), 2)), 2.0, 9.81), 50.0, 1e-9);
  // A vertical acceleration of RAO c in an ISSC sea: sigma = c Hs / 4, its frequency
  // sqrt(m2/m0) = 2 pi / Tz; for MSI 20 %: Hs = 4 g 10^(mu + 0.4 z) / (0.798 c), z = Phi^-1(0.2).
  const Real c = 0.3, tz = 2 * pi;  // omega = 1 rad/s
  const TransferFunction tf = constant_rao("a", c);
  const OperabilityCriterion msi{"msi", "a", CriterionStatistic::motion_sickness_incidence, 20.0, 0, 0, ""};
  const Real by_hand = 4 * 9.81 * std::pow(10.0, -0.819 + 0.4 * -0.8416212335729143) / (std::sqrt(2 / pi) * c);
  EXPECT_NEAR(criterion_limiting_hs(msi, moments_in(tf, 2.0, tz), 2.0, 9.81), by_hand, 2e-3 * by_hand);
  EXPECT_NEAR(criterion_value(msi, moments_in(tf, by_hand, tz), 9.81), 20.0, 0.05);
}

TEST(Operability, TheGoverningCriterionSetsTheLimitAndTheCapHolds) {
  const Real tz = 7.0;
  const TransferFunction a = constant_rao("a", 0.5), b = constant_rao("b", 2.0);
  const std::vector<OperabilityCriterion> criteria = {{"a rms", "a", CriterionStatistic::rms, 1.0, 0, 0, ""},
                                                      {"b rms", "b", CriterionStatistic::rms, 1.5, 0, 0, ""}};
  auto moments = [&](Real hs) { return std::vector<ResponseMoments>{moments_in(a, hs, tz), moments_in(b, hs, tz)}; };
  const LimitingWaveHeight l = limiting_wave_height(criteria, moments, 15.0, 9.81);
  EXPECT_EQ(l.governing, 1);  // 4 x 1.5 / 2 = 3 m against 4 x 1 / 0.5 = 8 m
  EXPECT_NEAR(l.hs, 3.0, 3e-3);
  EXPECT_FALSE(l.capped);
  EXPECT_LE(l.evaluations, 3);  // fixed RAOs: exact after one step, confirmed by the next
  const LimitingWaveHeight capped = limiting_wave_height(criteria, moments, 2.0, 9.81);
  EXPECT_TRUE(capped.capped);
  EXPECT_EQ(capped.hs, 2.0);
  EXPECT_EQ(capped.governing, -1);
}

TEST(Operability, SeaStateDependentRaosIterateToTheFixedPoint) {
  // RMS = Hs / 4 x c(Hs) with c = 1 / (1 + Hs / 4), as drag linearized in the sea state damps
  // more in a higher sea: the limit L solves Hs / (4 + Hs) = L, Hs = 4 L / (1 - L).
  const Real tz = 9.0, L = 0.4;
  const std::vector<OperabilityCriterion> criteria = {{"rms", "x", CriterionStatistic::rms, L, 0, 0, ""}};
  auto moments = [&](Real hs) { return std::vector<ResponseMoments>{moments_in(constant_rao("x", 1 / (1 + hs / 4)), hs, tz)}; };
  const LimitingWaveHeight l = limiting_wave_height(criteria, moments, 20.0, 9.81, 1e-6);
  EXPECT_NEAR(l.hs, 4 * L / (1 - L), 2e-3);
  EXPECT_GT(l.evaluations, 3);
}

TEST(Operability, FractionOfTheScatterDiagramCountsPartCells) {
  ScatterDiagram sd;
  sd.hs = {1, 3, 5};  // classes 0-2, 2-4, 4-6 m
  sd.period = {6, 8};
  sd.counts.resize(3, 2);
  sd.counts << 10, 20, 30, 20, 10, 10;  // total 100
  // Limit 3 m at 6 s: the first class whole, half the second; 6 m at 8 s: all.
  EXPECT_NEAR(operability_fraction(sd, {3.0, 6.0}), (10 + 15 + 20 + 20 + 10) / 100.0, 1e-12);
  const std::vector<Real> lost = lost_occurrence_by_period(sd, {3.0, 6.0});
  EXPECT_NEAR(lost[0], 0.25, 1e-12);
  EXPECT_NEAR(lost[1], 0.0, 1e-12);
  EXPECT_THROW(operability_fraction(sd, {3.0}), InputError);
}

TEST(Operability, CriteriaTableLimitsInSi) {
  const CriteriaTable t = read_criteria_table(SEALOAD_TEST_SOURCE "/../criteria/nordforsk1987.csv");
  // Merchant ships at 73.2 m: below 100 m, the short-ship values.
  EXPECT_NEAR(criteria_table_limit(t, "merchant ships", "vertical_acc_fp_rms_g", 73.2, 9.81), 0.275 * 9.81, 1e-12);
  EXPECT_NEAR(criteria_table_limit(t, "merchant ships", "slamming_probability", 200, 9.81), 0.03 + (0.01 - 0.03) * 100 / 200, 1e-12);
  EXPECT_NEAR(criteria_table_limit(t, "merchant ships", "roll_rms_deg", 73.2, 9.81), 6.0 * pi / 180, 1e-12);
  EXPECT_NEAR(criteria_table_limit(t, "naval vessels", "lateral_acc_bridge_rms_g", 73.2, 9.81), 0.10 * 9.81, 1e-12);
  EXPECT_THROW(criteria_table_limit(t, "tankers", "roll_rms_deg", 73.2, 9.81), InputError);
  EXPECT_THROW(criteria_table_limit(t, "cruise liner", "slamming_probability", 73.2, 9.81), InputError);  // empty cell
  EXPECT_THROW(criteria_table_limit(t, "merchant ships", "pitch_rms_deg", 73.2, 9.81), InputError);
  const auto bad = std::filesystem::temp_directory_path() / "seaload_bad_criteria.csv";
  std::ofstream(bad) << "table,category,roll_rms_deg\nship_type,x,six\n";
  try {
    read_criteria_table(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("six"), std::string::npos) << e.what();
  }
  std::filesystem::remove(bad);
}
