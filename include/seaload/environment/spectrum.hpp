// Wave spectra S(omega) (m^2 s/rad, omega in rad/s), one-sided, with their moments and periods.
//
// Parametric spectra (formulas and sources in spectrum.cpp): ISSC/ITTC two-parameter (Hs with T1,
// Tz or Tp), Pierson-Moskowitz (Hs, Tp), JONSWAP (DNV-RP-C205 3.5.5), Torsethaugen two-peak
// (Torsethaugen 1996), Ochi-Hubble six-parameter, and tabulated spectra from CSV files.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "seaload/core/names.hpp"
#include "seaload/core/types.hpp"

namespace seaload {

class WaveSpectrum {
 public:
  virtual ~WaveSpectrum() = default;
  virtual Real density(Real omega) const = 0;  // S(omega), m^2 s/rad
  virtual std::string description() const = 0;
  // Frequencies where the spectrum has its energy (for quadrature and plots), rad/s.
  virtual Real peak_frequency_hint() const = 0;
  // S decays like omega^-p beyond the integration range, p = tail_exponent() (adds the analytic
  // tail to the moments); 0 when S is zero there.
  virtual Real tail_exponent() const { return 5.0; }
  virtual Real upper_frequency() const;  // end of the quadrature range
};

using SpectrumPtr = std::shared_ptr<const WaveSpectrum>;

// Which period a two-parameter spectrum is given by.
enum class PeriodKind { peak, mean, zero_crossing };  // Tp, T1, Tz
template <>
struct EnumNames<PeriodKind> {
  static const std::vector<std::pair<PeriodKind, const char*>>& list() {
    static const std::vector<std::pair<PeriodKind, const char*>> v = {{PeriodKind::peak, "tp"}, {PeriodKind::mean, "t1"}, {PeriodKind::zero_crossing, "tz"}};
    return v;
  }
};
PeriodKind period_kind_from_string(const std::string& s);  // "tp", "t1", "tz"

SpectrumPtr issc_spectrum(Real hs, Real period, PeriodKind kind);
SpectrumPtr pierson_moskowitz_spectrum(Real hs, Real tp);

enum class JonswapNormalisation { exact, dnv };  // exact: m0 = Hs^2/16; dnv: factor 1 - 0.287 ln(gamma)
template <>
struct EnumNames<JonswapNormalisation> {
  static const std::vector<std::pair<JonswapNormalisation, const char*>>& list() {
    static const std::vector<std::pair<JonswapNormalisation, const char*>> v = {{JonswapNormalisation::exact, "exact"}, {JonswapNormalisation::dnv, "dnv"}};
    return v;
  }
};
// gamma <= 0: the DNV-RP-C205 default from Tp/sqrt(Hs). A period other than Tp is converted to
// the Tp that gives it for this gamma (solved numerically).
SpectrumPtr jonswap_spectrum(Real hs, Real period, PeriodKind kind, Real gamma = 3.3,
                             JonswapNormalisation normalisation = JonswapNormalisation::exact);
Real dnv_default_gamma(Real hs, Real tp);

// Torsethaugen two-peak spectrum: wind sea and swell components whose significant heights
// combine to Hs, each scaled to m0 = Hj^2/16.
struct TorsethaugenComponents {
  Real hs_wind, tp_wind, hs_swell, tp_swell;
};
TorsethaugenComponents torsethaugen_components(Real hs, Real tp);
SpectrumPtr torsethaugen_spectrum(Real hs, Real tp);

// Ochi-Hubble: two components, each (Hs_j, omega_m_j, lambda_j); Hs^2 = Hs1^2 + Hs2^2.
struct OchiHubbleComponent {
  Real hs, modal_frequency, lambda;
};
SpectrumPtr ochi_hubble_spectrum(const OchiHubbleComponent& first, const OchiHubbleComponent& second);

// Tabulated spectrum from a CSV file: '#' comments, a header naming the columns and units,
// either "omega_rad_s,S_m2s_rad" or "f_hz,S_m2_hz"; linear between points, zero outside.
SpectrumPtr read_tabulated_spectrum(const std::filesystem::path& file);
SpectrumPtr tabulated_spectrum(std::vector<Real> omega, std::vector<Real> density, std::string name);

// A parametric spectrum chosen by name, as study files and the command line give it.
enum class SpectrumType { issc, pierson_moskowitz, jonswap, torsethaugen };
template <>
struct EnumNames<SpectrumType> {
  static const std::vector<std::pair<SpectrumType, const char*>>& list() {
    static const std::vector<std::pair<SpectrumType, const char*>> v = {{SpectrumType::issc, "issc"}, {SpectrumType::pierson_moskowitz, "pierson-moskowitz"}, {SpectrumType::jonswap, "jonswap"}, {SpectrumType::torsethaugen, "torsethaugen"}};
    return v;
  }
};
struct SpectrumRequest {
  SpectrumType type = SpectrumType::issc;
  Real hs = 0, period = 0;  // m, s
  PeriodKind period_kind = PeriodKind::peak;
  Real gamma = 3.3;         // JONSWAP
  JonswapNormalisation normalisation = JonswapNormalisation::exact;
};
// InputError when Hs or the period is not positive, or the type does not take that period
// (Pierson-Moskowitz and Torsethaugen take Tp).
SpectrumPtr make_spectrum(const SpectrumRequest& request);

struct SpectralMoments {
  Real m0 = 0, m1 = 0, m2 = 0;  // m_n = Int omega^n S d omega
  Real hs = 0;                  // 4 sqrt(m0)
  Real tp = 0;                  // 2 pi / omega at the highest S
  Real t1 = 0;                  // 2 pi m0 / m1
  Real tz = 0;                  // 2 pi sqrt(m0 / m2)
};
SpectralMoments spectral_moments(const WaveSpectrum& s);

// Int omega^n S(omega) d omega over [0, infinity), with the analytic power-law tail; infinite when
// the tail decays too slowly for the moment.
Real spectral_moment(const WaveSpectrum& s, int n);

}  // namespace seaload
