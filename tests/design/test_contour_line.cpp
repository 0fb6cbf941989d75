// The contour-line method against the contour's own largest short-term crest computed directly:
// a response equal to the wave elevation (unit RAO) in an ISSC sea of (Hs, Tz) has m0 = Hs^2/16
// and N = D/Tz maxima, so its p-fractile extreme is Hs/4 sqrt(2 ln(N / -ln p)) (the asymptotic
// Gumbel form of the largest of N Rayleigh maxima).
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/design/contour_line.hpp"
#include "seaload/environment/contour.hpp"

using namespace seaload;

TEST(ContourLine, UnitRaoGivesTheContoursLargestCrest) {
  std::vector<Real> omega;
  for (int i = 0; i <= 400; ++i) omega.push_back(0.05 + 0.02 * i);  // to 8.05 rad/s
  const TransferFunction unit("elevation", omega, {90, 180}, {0},
                              TransferFunction::Grid(1, std::vector<std::vector<Real>>(2, std::vector<Real>(omega.size(), 1.0))));
  const JointModel model = predefined_joint_model("dnv-north-atlantic");
  const EnvironmentalContour contour = environmental_contour(model, 25, 3, ContourMethod::iform, 72);
  LongTermSetup setup;  // ISSC
  ShortTermDesignOptions o;
  o.duration_hours = 3;
  o.fractile = 0.9;
  int calls = 0;
  const auto values = contour_line_values(contour.points, model.period_kind, setup,
                                          [&](const WaveSpectrum&) {
#pragma omp atomic
                                            ++calls;
                                            return std::vector<TransferFunction>{unit};
                                          },
                                          o);
  EXPECT_EQ(calls, 72);
  ASSERT_EQ(values.size(), 1u);
  Real direct = 0, hs_at = 0, t_at = 0;
  for (const auto& [hs, tz] : contour.points) {
    const Real crest = hs / 4 * std::sqrt(2 * std::log(3 * 3600 / tz / -std::log(0.9)));
    if (crest > direct) direct = crest, hs_at = hs, t_at = tz;
  }
  EXPECT_NEAR(values[0].value / direct, 1.0, 5e-3);
  EXPECT_EQ(values[0].hs, hs_at);
  EXPECT_EQ(values[0].period, t_at);
  EXPECT_EQ(values[0].response, "elevation");
  EXPECT_EQ(values[0].speed_kn, 0);
}
