// The equivalent design wave: at the RAO's peak, its amplitude times the RAO there is the design
// value; a deep-water wavelength 2 pi g / omega^2; steepness flagged above 1/7.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seaload/core/errors.hpp"
#include "seaload/design/design_wave.hpp"

using namespace seaload;

TEST(DesignWave, AtTheRaoPeakItsAmplitudeGivesTheDesignValue) {
  std::vector<Real> omega, rao;
  for (int i = 0; i < 50; ++i) {
    omega.push_back(0.2 + 0.02 * i);
    rao.push_back(1 / std::hypot(1 - std::pow(omega.back() / 0.7, 2), 0.2 * omega.back() / 0.7));  // peaks near 0.7 rad/s
  }
  const Real inf = std::numeric_limits<Real>::infinity();
  const DesignWave w = equivalent_design_wave(omega, rao, 12.0, 9.81, inf);
  // The grid's largest |H|: 5 at 0.70 against 4.95 at 0.68 (the peak itself at 0.7 sqrt(0.98) = 0.693).
  EXPECT_NEAR(w.omega, 0.70, 1e-12);
  EXPECT_NEAR(w.amplitude_m * rao[w.frequency_index], 12.0, 1e-12);
  EXPECT_NEAR(w.wavelength_m, 2 * pi * 9.81 / (0.70 * 0.70), 1e-9);
  EXPECT_NEAR(w.period_s, 2 * pi / 0.70, 1e-12);
  EXPECT_NEAR(w.steepness, 2 * w.amplitude_m / w.wavelength_m, 1e-15);
  EXPECT_FALSE(w.breaks);
  // A wave of 2 x 9 m on 125.8 m is steeper than 1/7: a design value of 5 x 9 flags it.
  EXPECT_TRUE(equivalent_design_wave(omega, rao, 45.0, 9.81, inf).breaks);
  EXPECT_FALSE(equivalent_design_wave(omega, rao, 40.0, 9.81, inf).breaks);
  // Finite depth: the shorter wave of the dispersion relation at the same frequency.
  EXPECT_LT(equivalent_design_wave(omega, rao, 12.0, 9.81, 20.0).wavelength_m, w.wavelength_m);
  EXPECT_THROW(equivalent_design_wave(omega, std::vector<Real>(omega.size(), 0.0), 1.0, 9.81, inf), InputError);
  EXPECT_THROW(equivalent_design_wave(omega, rao, 0.0, 9.81, inf), InputError);
}
