// Joint long-term model of significant wave height and wave period (DNV-RP-C205 3.6.3):
//   Hs ~ 3-parameter Weibull, F(h) = 1 - exp(-((h - gamma) / alpha)^beta)
//   ln T | Hs ~ normal, mean a0 + a1 Hs^a2, standard deviation b0 + b1 exp(b2 Hs)
#pragma once
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "seaload/environment/scatter.hpp"

namespace seaload {

struct JointModel {
  std::string name;
  PeriodKind period_kind = PeriodKind::zero_crossing;
  Real alpha = 1, beta = 1, gamma = 0;  // Weibull scale (m), shape, location (m)
  Real a0 = 0, a1 = 0, a2 = 1;          // mean of ln T
  Real b0 = 0.1, b1 = 0, b2 = 0;        // standard deviation of ln T

  Real hs_cdf(Real h) const;
  Real hs_sf(Real h) const;   // 1 - F, accurate in the tail
  Real hs_pdf(Real h) const;
  Real hs_quantile(Real p) const;  // from the non-exceedance probability
  Real hs_quantile_from_sf(Real q) const;  // from the exceedance probability (tail-accurate)
  Real log_t_mean(Real h) const;
  Real log_t_sd(Real h) const;
  Real t_pdf_given_hs(Real t, Real h) const;
  Real density(Real h, Real t) const;  // f(h, t)
  // Returns an empty string when valid, else what is wrong.
  std::string check() const;
};

// "dnv-north-atlantic", "dnv-world-wide" (DNV-RP-C205 Table C-3, Hs-Tz), "vbg2012" (Vanem &
// Bitner-Gregersen 2012, North Atlantic hindcast, Hs-Tz).
JointModel predefined_joint_model(const std::string& name);
std::vector<std::string> predefined_joint_model_names();

// Model files (TOML) as `seaload fit` writes them and `seaload contour` reads them.
JointModel read_joint_model(const std::filesystem::path& file);
void write_joint_model(const JointModel& model, std::ostream& out, const std::string& comment);

struct JointModelFit {
  JointModel model;
  Real log_likelihood = 0;  // of the Hs marginal (binned or continuous)
  Real chi_square = 0;      // over the scatter cells with expected count >= 5 (binned fits)
  int chi_square_cells = 0;
  int conditional_classes = 0;  // Hs classes used for the ln T | Hs curves
  std::string summary() const;
};

// Maximum-likelihood fit to a scatter diagram's binned counts: the Weibull by binned likelihood
// of the Hs marginal, ln T | Hs per Hs class by binned likelihood, then the mean and deviation
// curves by least squares weighted by class counts.
JointModelFit fit_joint_model(const ScatterDiagram& scatter);

// The same from a series of (Hs, T) observations (continuous likelihood; the conditional
// statistics per 0.5 m Hs bin).
JointModelFit fit_joint_model(const std::vector<Real>& hs, const std::vector<Real>& period, PeriodKind kind);
// Reads "hs_m,tz_s" (or tp_s, t1_s) CSV series.
void read_sea_state_series(const std::filesystem::path& file, std::vector<Real>& hs, std::vector<Real>& period,
                           PeriodKind& kind);

}  // namespace seaload
