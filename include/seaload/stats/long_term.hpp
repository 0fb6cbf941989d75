// Long-term statistics of a response over a scatter diagram with heading and speed probabilities.
//
// Per-cycle exceedance (the "all cycles" long-term distribution):
//   Q(x) = sum_i p_i nu_i exp(-x^2 / 2 m0_i) / sum_i p_i nu_i,   nu_i = sqrt(m2_i / m0_i) / 2 pi
// and the sea-state-grouped form: the probability that the largest response in one sea state of
// duration D exceeds x, sum_i p_i (1 - exp(-nu_i D exp(-x^2 / 2 m0_i))).
#pragma once
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "seaload/environment/scatter.hpp"
#include "seaload/stats/transfer_function.hpp"

namespace seaload {

// One combination of sea state, heading and speed with its probability and response moments.
struct LongTermCase {
  Real probability = 0;
  Real m0 = 0, m2 = 0;
  Real hs = 0, period = 0, heading_deg = 0, speed_kn = 0;
  Real upcrossing_rate() const;  // nu = sqrt(m2/m0) / 2 pi, 1/s
};

struct WeightedValue {
  Real value = 0;        // heading in deg or speed in kn
  Real probability = 0;
};

enum class SpectrumFamily { issc, jonswap };
template <>
struct EnumNames<SpectrumFamily> {
  static const std::vector<std::pair<SpectrumFamily, const char*>>& list() {
    static const std::vector<std::pair<SpectrumFamily, const char*>> v = {{SpectrumFamily::issc, "issc"}, {SpectrumFamily::jonswap, "jonswap"}};
    return v;
  }
};
SpectrumFamily spectrum_family_from_string(const std::string& s);  // issc | jonswap

struct LongTermSetup {
  SpectrumFamily spectrum = SpectrumFamily::issc;
  Real jonswap_gamma = 3.3;  // <= 0: the DNV default
  std::vector<WeightedValue> headings;  // probabilities sum to 1
  std::vector<WeightedValue> speeds;
  std::vector<SpreadingDirection> spreading{{0.0, 1.0}};
  Real gravity = default_gravity;
};
// Reads a CSV of "VALUE,probability" rows under `header` ("heading_deg,probability" or
// "speed_kn,probability"); the probabilities must sum to 1. Errors name the file and line.
std::vector<WeightedValue> read_weighted_values(const std::filesystem::path& file, const std::string& header);

// The values given, equally likely (the speeds of a study without speed probabilities).
std::vector<WeightedValue> equally_likely(const std::vector<Real>& values);

// Headings equally likely: 0, 30, ..., 330 deg when the RAO's headings span the circle, otherwise
// the RAO's own headings (e.g. 0..180 deg for a vessel symmetric about its centreplane).
std::vector<WeightedValue> uniform_headings(const TransferFunction& tf);

// Every (sea state, heading, speed) combination with a non-zero probability; the wave spectrum of a
// sea state comes from its Hs and the scatter diagram's period.
std::vector<LongTermCase> long_term_cases(const TransferFunction& tf, const ScatterDiagram& scatter, const LongTermSetup& setup);

// The spectrum the long-term cases give a sea state of the scatter diagram (the setup's family).
SpectrumPtr sea_state_spectrum(const LongTermSetup& setup, Real hs, Real period, PeriodKind kind);
// The same for several responses at once: each sea state's spectrum is evaluated once for all
// responses that share a frequency grid.
std::vector<std::vector<LongTermCase>> long_term_cases(const std::vector<TransferFunction>& tfs, const ScatterDiagram& scatter,
                                                       const LongTermSetup& setup);

// RAOs that depend on the sea state (the drag linearized in each): every populated cell of the
// scatter diagram gets the transfer functions `in_sea_state` gives for its spectrum (as
// sea_state_spectrum makes it), one per response; the cases of each response, weighted by the
// cell's probability, as long_term_cases would give them for RAOs fixed at the cell's. The cells
// are evaluated in parallel: `in_sea_state` is called from several threads at once.
std::vector<std::vector<LongTermCase>> long_term_cases_per_sea_state(
    const ScatterDiagram& scatter, const LongTermSetup& setup,
    const std::function<std::vector<TransferFunction>(const WaveSpectrum& sea_state)>& in_sea_state);

struct Contribution {
  std::string what;  // "Hs 5.5 m, Tz 9.5 s" / "heading 180 deg" / "speed 10 kn"
  Real fraction = 0; // share of the exceedances of the design value
  // What the group is, as numbers (NaN for what it is not grouped by).
  Real hs = std::numeric_limits<Real>::quiet_NaN(), period = std::numeric_limits<Real>::quiet_NaN();
  Real heading_deg = std::numeric_limits<Real>::quiet_NaN(), speed_kn = std::numeric_limits<Real>::quiet_NaN();
};

class LongTermStatistics {
 public:
  LongTermStatistics(std::vector<LongTermCase> cases, Real duration_hours);
  Real exceedance_per_cycle(Real x) const;   // Q(x)
  Real mean_upcrossing_rate() const;         // sum p nu, 1/s
  Real cycles(Real years) const;             // response cycles in a number of years
  Real value_at_probability(Real q) const;   // x with Q(x) = q
  Real value_for_return_period(Real years) const;  // Q(x) = 1 / cycles(years)
  // Sea-state grouped: one sea state in the return period's number of sea states exceeds x.
  Real sea_state_exceedance(Real x) const;
  Real sea_state_grouped_value(Real years) const;
  // Two-parameter Weibull Q(x) = exp(-(x/scale)^shape) fitted to Q between 1e-2 and 1e-9.
  struct WeibullFit {
    Real shape = 0, scale = 0, max_log_error = 0;
  };
  WeibullFit weibull_fit() const;
  // Shares of the exceedances of x, by sea state (largest first, at most `top`), heading and speed.
  std::vector<Contribution> dominant_sea_states(Real x, int top = 5) const;
  std::vector<Contribution> by_heading(Real x) const;
  std::vector<Contribution> by_speed(Real x) const;
  std::vector<Contribution> by_heading_and_speed(Real x) const;  // the governing condition first
  const std::vector<LongTermCase>& cases() const { return cases_; }
  Real duration_hours() const { return duration_h_; }

 private:
  // The shares grouped by the contribution `group` makes of a case (its `what` the key).
  std::vector<Contribution> grouped(Real x, const std::function<Contribution(const LongTermCase&)>& group) const;
  std::vector<LongTermCase> cases_;
  Real duration_h_;
  Real rate_ = 0;
};

// The level of a design value: a probability of exceedance per cycle, or a return period
// (Q = 1 / cycles in that many years).
struct DesignLevel {
  std::optional<Real> probability;
  std::optional<Real> return_period_years;
};

struct DesignValue {
  LongTermStatistics statistics;
  Real probability = 0;  // per cycle
  Real value = 0;        // x with Q(x) = probability
};
// InputError when the level gives neither or both, or a return period not longer than a sea state.
DesignValue design_value(std::vector<LongTermCase> cases, Real duration_hours, const DesignLevel& level);

}  // namespace seaload
