// Wave spectra: m0 = Hs^2/16 by an independent quadrature, period relations, JONSWAP factors.
#include <gtest/gtest.h>

#include <cmath>

#include "seaload/environment/spectrum.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

// m_n by the trapezoidal rule on 400 000 log-spaced points from 0.01 to 3000 rad/s, plus an
// omega^-5 tail beyond (negligible there): independent of the library's adaptive quadrature.
Real brute_moment(const WaveSpectrum& s, int n) {
  const int N = 400000;
  const Real a = std::log(0.01), b = std::log(3000.0);
  Real sum = 0, prev = 0;
  for (int i = 0; i <= N; ++i) {
    const Real w = std::exp(a + (b - a) * i / N);
    const Real f = std::pow(w, n) * s.density(w) * w;  // d omega = omega d ln omega
    if (i > 0) sum += 0.5 * (f + prev) * (b - a) / N;
    prev = f;
  }
  return sum + s.density(3000.0) * std::pow(3000.0, n + 1) / (4.0 - n);
}

void expect_m0(const SpectrumPtr& s, Real hs) {
  EXPECT_NEAR(brute_moment(*s, 0) / (hs * hs / 16), 1.0, 1e-4) << s->description();
  EXPECT_NEAR(spectral_moments(*s).m0 / (hs * hs / 16), 1.0, 1e-4) << s->description();
}

}  // namespace

TEST(Spectrum, ZerothMomentIsHsSquaredOver16ForEverySpectrum) {
  for (Real hs : {0.5, 3.0, 9.0})
    for (Real t : {4.0, 8.0, 14.0}) {
      for (PeriodKind k : {PeriodKind::peak, PeriodKind::mean, PeriodKind::zero_crossing}) {
        expect_m0(issc_spectrum(hs, t, k), hs);
        expect_m0(jonswap_spectrum(hs, t, k, 3.3), hs);
      }
      expect_m0(pierson_moskowitz_spectrum(hs, t), hs);
      for (Real gamma : {1.0, 2.0, 5.0, 7.0}) expect_m0(jonswap_spectrum(hs, t, PeriodKind::peak, gamma), hs);
      expect_m0(jonswap_spectrum(hs, t, PeriodKind::peak, 0.0), hs);  // DNV default gamma
      expect_m0(torsethaugen_spectrum(hs, t), hs);
    }
  expect_m0(ochi_hubble_spectrum({3.0, 0.5, 2.0}, {2.0, 1.1, 1.0}), std::sqrt(13.0));
}

TEST(Spectrum, IsscPeriodRelations) {
  // Tp = 1.29572 T1 = 1.40771 Tz for the two-parameter spectrum (reference README).
  for (Real tz : {5.0, 9.0}) {
    const SpectralMoments m = spectral_moments(*issc_spectrum(2.0, tz, PeriodKind::zero_crossing));
    EXPECT_NEAR(m.tz, tz, 1e-6 * tz);
    EXPECT_NEAR(m.tp / m.t1, 1.29572, 1e-4);
    EXPECT_NEAR(m.tp / m.tz, 1.40771, 1e-4);
    const SpectralMoments by_t1 = spectral_moments(*issc_spectrum(2.0, m.t1, PeriodKind::mean));
    EXPECT_NEAR(by_t1.tz, tz, 1e-6 * tz);
  }
  // A = 172.79 Hs^2/T1^4, B = 691.17/T1^4: the density at one frequency.
  const Real hs = 3, t1 = 7, w = 0.8;
  EXPECT_NEAR(issc_spectrum(hs, t1, PeriodKind::mean)->density(w) /
                  (172.79 * hs * hs / std::pow(t1, 4) * std::pow(w, -5) * std::exp(-691.17 / std::pow(t1, 4) * std::pow(w, -4))),
              1.0, 2e-4);
}

TEST(Spectrum, JonswapDnvFactorWithinTwoPercentAndPeriodsAsAsked) {
  for (Real gamma = 1.0; gamma <= 7.0; gamma += 0.5) {
    const auto s = jonswap_spectrum(4.0, 10.0, PeriodKind::peak, gamma, JonswapNormalisation::dnv);
    EXPECT_NEAR(brute_moment(*s, 0) / 1.0, 1.0, 0.02) << "gamma " << gamma;
    EXPECT_NEAR(spectral_moments(*s).tp, 10.0, 1e-4);
  }
  const SpectralMoments m = spectral_moments(*jonswap_spectrum(4.0, 8.0, PeriodKind::zero_crossing, 3.3));
  EXPECT_NEAR(m.tz, 8.0, 1e-6);
  // gamma = 1 is the Pierson-Moskowitz spectrum.
  const auto j1 = jonswap_spectrum(2.0, 9.0, PeriodKind::peak, 1.0), pm = pierson_moskowitz_spectrum(2.0, 9.0);
  for (Real w : {0.4, 0.7, 1.2}) EXPECT_NEAR(j1->density(w) / pm->density(w), 1.0, 1e-6);
  // DNV-RP-C205 default gamma from Tp / sqrt(Hs).
  EXPECT_EQ(dnv_default_gamma(4.0, 6.0), 5.0);
  EXPECT_EQ(dnv_default_gamma(1.0, 5.5), 1.0);
  EXPECT_NEAR(dnv_default_gamma(1.0, 4.2), std::exp(5.75 - 1.15 * 4.2), 1e-12);
}

TEST(Spectrum, TorsethaugenAndOchiHubblePartsCombineToHs) {
  for (Real tp : {4.0, 7.0, 10.0, 16.0}) {
    const TorsethaugenComponents c = torsethaugen_components(5.0, tp);
    EXPECT_NEAR(c.hs_wind * c.hs_wind + c.hs_swell * c.hs_swell, 25.0, 1e-9);
    // The primary peak is at the given Tp: the wind sea below tf = 6.6 Hs^(1/3), the swell above.
    EXPECT_NEAR(tp < 6.6 * std::cbrt(5.0) ? c.tp_wind : c.tp_swell, tp, 1e-12);
  }
  const auto oh = ochi_hubble_spectrum({3.0, 0.5, 2.0}, {4.0, 1.0, 1.5});
  EXPECT_NEAR(spectral_moments(*oh).hs, 5.0, 1e-4);
  // Each Ochi-Hubble part alone integrates to its own Hs^2/16.
  EXPECT_NEAR(spectral_moments(*ochi_hubble_spectrum({3.0, 0.5, 2.0}, {1e-9, 1.0, 1.5})).m0, 9.0 / 16, 1e-4);
}

TEST(Spectrum, TabulatedFromFileAndBadInput) {
  test::TempDir dir;
  // A triangle in f (Hz): area 0.5 * 0.2 Hz * 2 m^2/Hz = 0.2 m^2.
  test::write_text(dir / "s.csv", "# measured\nf_hz,S_m2_hz\n0.05,0\n0.15,2\n0.25,0\n");
  const auto s = read_tabulated_spectrum(dir / "s.csv");
  EXPECT_NEAR(spectral_moments(*s).m0, 0.2, 1e-9);
  EXPECT_NEAR(spectral_moments(*s).tp, 1 / 0.15, 1e-3);
  test::write_text(dir / "a.csv", "omega,S\n0.1,1\n");
  test::expect_input_error([&] { read_tabulated_spectrum(dir / "a.csv"); }, {"a.csv:1", "header"});
  test::write_text(dir / "b.csv", "omega_rad_s,S_m2s_rad\n0.1,1\n0.2,x\n");
  test::expect_input_error([&] { read_tabulated_spectrum(dir / "b.csv"); }, {"b.csv:3", "expected two numbers", "0.2,x"});
  test::write_text(dir / "c.csv", "omega_rad_s,S_m2s_rad\n0.3,1\n0.2,1\n");
  test::expect_input_error([&] { read_tabulated_spectrum(dir / "c.csv"); }, {"c.csv:3", "increase"});
  test::expect_input_error([] { issc_spectrum(-1, 8, PeriodKind::peak); }, {"Hs must be positive"});
  test::expect_input_error([] { jonswap_spectrum(2, 0, PeriodKind::peak); }, {"period must be positive"});
}
