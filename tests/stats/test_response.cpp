// Response spectra: a narrow resonance integrated on its RAO grid against the analytic m0, the
// encounter-frequency moments at speed, and bad RAO files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "seaload/stats/transfer_function.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

// Single-degree-of-freedom |H| = 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2), r = omega / omega_n.
Real sdof(Real w, Real wn, Real zeta) {
  const Real r = w / wn;
  return 1 / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * zeta * r, 2));
}

TransferFunction one_heading(const std::vector<Real>& w, const std::function<Real(Real)>& h, std::vector<Real> speeds = {0}) {
  std::vector<std::vector<std::vector<Real>>> a(speeds.size(), std::vector<std::vector<Real>>(1));
  for (auto& s : a)
    for (Real x : w) s[0].push_back(h(x));
  return TransferFunction("test", w, {180.0}, speeds, a);
}

}  // namespace

TEST(ResponseSpectrum, NarrowResonanceOnItsOwnGridMatchesTheAnalyticM0) {
  // White noise S0 excites |H|^2 of a lightly damped oscillator: m0 = S0 pi omega_n / (4 zeta)
  // (the integral of |H|^2 over 0..infinity). The RAO is given on a grid as a solver would write
  // it: 0.05 rad/s steps, 0.004 rad/s steps across the resonance (half-power width 2 zeta omega_n).
  const Real wn = 0.9, zeta = 0.02, S0 = 0.7;
  std::vector<Real> w;
  for (Real x = 0.01; x < 0.8; x += 0.05) w.push_back(x);
  for (Real x = 0.8; x < 1.0; x += 0.004) w.push_back(x);
  for (Real x = 1.0; x <= 12.0; x += 0.05) w.push_back(x);
  const TransferFunction tf = one_heading(w, [&](Real x) { return sdof(x, wn, zeta); });
  const auto white = tabulated_spectrum({0.0, 20.0}, {S0, S0}, "white");
  const ResponseMoments m = response_moments(tf, *white, 180, 0);
  const Real exact = S0 * pi * wn / (4 * zeta);
  EXPECT_NEAR(m.m0 / exact, 1.0, 0.005);
  // The same resonance on a uniform 0.05 rad/s grid (only ~1 point in the half-power band) is
  // poorly resolved: the check above is not passed by construction.
  std::vector<Real> coarse;
  for (Real x = 0.01; x <= 12.0; x += 0.05) coarse.push_back(x);
  const TransferFunction tc = one_heading(coarse, [&](Real x) { return sdof(x, wn, zeta); });
  EXPECT_GT(std::abs(response_moments(tc, *white, 180, 0).m0 / exact - 1), 0.01);
}

TEST(ResponseSpectrum, EncounterFrequencyMomentsInHeadSeas) {
  // RAO = 1: m0 is the wave's at any speed; in head seas omega_e = omega + omega^2 U / g.
  std::vector<Real> w;
  for (Real x = 0.05; x <= 8.0; x += 0.01) w.push_back(x);
  const TransferFunction tf = one_heading(w, [](Real) { return 1.0; }, {0.0, 15.0});
  const auto s = issc_spectrum(3.0, 9.0, PeriodKind::zero_crossing);
  const ResponseMoments still = response_moments(tf, *s, 180, 0), moving = response_moments(tf, *s, 180, 1);
  EXPECT_NEAR(moving.m0, still.m0, 1e-12);
  const Real U = 15 * 1852.0 / 3600;
  // Reference by the trapezoidal rule over the same band.
  Real m2 = 0, m0 = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const Real a = 0.05 + (8.0 - 0.05) * (i + 0.5) / n, d = (8.0 - 0.05) / n;
    const Real we = a + a * a * U / default_gravity;
    m0 += s->density(a) * d;
    m2 += we * we * s->density(a) * d;
  }
  EXPECT_NEAR(still.m0 / m0, 1.0, 1e-6);
  EXPECT_NEAR(moving.m2 / m2, 1.0, 1e-6);
  EXPECT_GT(moving.m2, 1.5 * still.m2);
}

TEST(ResponseSpectrum, RaoFileBadInput) {
  test::TempDir dir;
  const std::string head = "omega,heading_deg,speed_kn,amplitude,phase_deg\n";
  test::write_text(dir / "dup.csv", head + "0.5,180,0,1,0\n0.6,180,0,1,0\n0.5,180,0,2,0\n");
  test::expect_input_error([&] { read_transfer_function(dir / "dup.csv"); }, {"dup.csv:4", "duplicate grid point", "line 2"});
  test::write_text(dir / "gap.csv", head + "0.5,180,0,1,0\n0.6,180,0,1,0\n0.5,90,0,2,0\n");
  test::expect_input_error([&] { read_transfer_function(dir / "gap.csv"); }, {"gap.csv", "missing grid point", "0.6", "heading 90"});
  test::write_text(dir / "hdr.csv", "omega,amplitude\n0.5,1\n");
  test::expect_input_error([&] { read_transfer_function(dir / "hdr.csv"); }, {"hdr.csv:1", "expected the header"});
  test::write_text(dir / "neg.csv", head + "0.5,180,0,-1,0\n");
  test::expect_input_error([&] { read_transfer_function(dir / "neg.csv"); }, {"neg.csv:2", "amplitude must be >= 0"});
  test::write_text(dir / "ok.csv", head + "0.5,180,0,1,0\n0.6,180,0,3,10\n");
  const TransferFunction tf = read_transfer_function(dir / "ok.csv");
  EXPECT_NEAR(tf.amplitude(0.55, 180, 0), 2.0, 1e-12);  // monotone cubic through two points: linear
  EXPECT_EQ(tf.amplitude(0.7, 180, 0), 0.0);            // zero outside the grid
  EXPECT_EQ(tf.phase_deg_grid()[0][0][1], 10.0);        // phases kept with the grid
}
