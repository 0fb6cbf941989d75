#include "seaload/environment/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "seaload/core/csv.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

Real WaveSpectrum::upper_frequency() const { return 12.0 * peak_frequency_hint(); }

PeriodKind period_kind_from_string(const std::string& s) { return enum_from_string<PeriodKind>(s, "period"); }

SpectrumPtr make_spectrum(const SpectrumRequest& r) {
  const std::string name = enum_name(r.type);
  if (!(r.hs > 0)) throw InputError("the " + name + " spectrum needs a positive Hs (m)");
  if (!(r.period > 0)) throw InputError("the " + name + " spectrum needs a positive period (s)");
  const bool peak_only = r.type == SpectrumType::pierson_moskowitz || r.type == SpectrumType::torsethaugen;
  if (peak_only && r.period_kind != PeriodKind::peak) throw InputError("the " + name + " spectrum takes the peak period Tp");
  switch (r.type) {
    case SpectrumType::issc: return issc_spectrum(r.hs, r.period, r.period_kind);
    case SpectrumType::pierson_moskowitz: return pierson_moskowitz_spectrum(r.hs, r.period);
    case SpectrumType::jonswap: return jonswap_spectrum(r.hs, r.period, r.period_kind, r.gamma, r.normalisation);
    case SpectrumType::torsethaugen: return torsethaugen_spectrum(r.hs, r.period);
  }
  throw Error("unknown spectrum type");
}

Real spectral_moment(const WaveSpectrum& s, int n) {
  const Real wp = s.peak_frequency_hint(), top = s.upper_frequency();
  // Break points around the peak so the adaptive rule sees its shape from the start.
  const Real breaks[] = {0.0, 0.3 * wp, 0.6 * wp, 0.85 * wp, wp, 1.2 * wp, 1.6 * wp, 2.5 * wp, 4 * wp, top};
  Real total = 0;
  auto f = [&](Real w) { return w <= 0 ? 0.0 : std::pow(w, n) * s.density(w); };
  for (size_t i = 0; i + 1 < std::size(breaks); ++i)
    if (breaks[i + 1] > breaks[i]) total += integrate(f, breaks[i], std::min(breaks[i + 1], top), 1e-12);
  // Beyond `top`, S ~ C omega^-p: Int omega^n C omega^-p = C top^(n+1-p) / (p - n - 1), C = S(top) top^p.
  const Real p = s.tail_exponent();
  if (p > 0) {
    if (p <= n + 1) return std::numeric_limits<Real>::infinity();
    total += s.density(top) * std::pow(top, n + 1) / (p - n - 1);
  }
  return total;
}

SpectralMoments spectral_moments(const WaveSpectrum& s) {
  SpectralMoments m;
  m.m0 = spectral_moment(s, 0);
  m.m1 = spectral_moment(s, 1);
  m.m2 = spectral_moment(s, 2);
  m.hs = 4 * std::sqrt(m.m0);
  m.t1 = 2 * pi * m.m0 / m.m1;
  m.tz = 2 * pi * std::sqrt(m.m0 / m.m2);
  // Peak: the highest of a fine scan, refined by golden-section search.
  const Real top = s.upper_frequency();
  const int n = 4000;
  Real best_w = top / n, best = -1;
  for (int i = 1; i <= n; ++i) {
    const Real w = top * i / n, v = s.density(w);
    if (v > best) best = v, best_w = w;
  }
  Real a = best_w - top / n, b = best_w + top / n;
  const Real g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 60; ++it) {
    const Real c = b - g * (b - a), d = a + g * (b - a);
    if (s.density(c) > s.density(d)) b = d;
    else a = c;
  }
  m.tp = 2 * pi / (0.5 * (a + b));
  return m;
}

namespace {

void require_positive(Real v, const char* what) {
  if (!(v > 0) || !std::isfinite(v)) {
    std::ostringstream s;
    s << what << " must be positive, found " << v;
    throw InputError(s.str());
  }
}

// S = A omega^-5 exp(-B omega^-4): the ISSC / Bretschneider / Pierson-Moskowitz form.
class TwoParameterSpectrum : public WaveSpectrum {
 public:
  TwoParameterSpectrum(Real A, Real B, std::string name) : A_(A), B_(B), name_(std::move(name)) {}
  Real density(Real w) const override {
    if (w <= 0) return 0.0;
    const Real w4 = (w * w) * (w * w);
    return A_ / (w4 * w) * std::exp(-B_ / w4);
  }
  std::string description() const override { return name_; }
  Real peak_frequency_hint() const override { return std::pow(0.8 * B_, 0.25); }  // omega_p^4 = 4B/5

 private:
  Real A_, B_;
  std::string name_;
};

// B from the period (m0 = A/4B, omega_p^4 = 4B/5, T1 = 2 pi B^-1/4 / Gamma(3/4), Tz = 2 pi (pi B)^-1/4).
Real two_parameter_b(Real period, PeriodKind kind) {
  switch (kind) {
    case PeriodKind::peak: return 1.25 * std::pow(2 * pi / period, 4);
    case PeriodKind::mean: return std::pow(2 * pi / (std::tgamma(0.75) * period), 4);
    default: return 16 * std::pow(pi, 3) / std::pow(period, 4);
  }
}

// Peak-enhanced form shared by JONSWAP and the Torsethaugen components: in the non-dimensional
// frequency fn = omega Tp / 2 pi, shape fn^-N exp(-(N/M) fn^-M) gamma^exp(-(fn-1)^2 / 2 sigma^2),
// sigma = 0.07 below the peak and 0.09 above (DNV-RP-C205 3.5.5; Torsethaugen 1996). The scale is
// set so the component's m0 is the given value.
class PeakedComponent {
 public:
  PeakedComponent(Real tp, Real gamma, Real N, Real M) : tp_(tp), gamma_(gamma), N_(N), M_(M) {}
  Real shape(Real w) const {
    if (w <= 0) return 0.0;
    const Real fn = w * tp_ / (2 * pi);
    const Real sigma = fn <= 1 ? 0.07 : 0.09;
    return std::pow(fn, -N_) * std::exp(-(N_ / M_) * std::pow(fn, -M_)) *
           std::pow(gamma_, std::exp(-(fn - 1) * (fn - 1) / (2 * sigma * sigma)));
  }
  Real peak() const { return 2 * pi / tp_; }
  Real high_frequency_exponent() const { return N_; }  // S ~ omega^-N far above the peak

 private:
  Real tp_, gamma_, N_, M_;
};

// A sum of peaked components, each scaled to its own m0 (so partial Hs combine exactly).
class PeakedSpectrum : public WaveSpectrum {
 public:
  struct Part {
    PeakedComponent shape;
    Real scale;
  };
  PeakedSpectrum(std::vector<Part> parts, std::string name, Real hint) : parts_(std::move(parts)), name_(std::move(name)), hint_(hint) {}
  Real density(Real w) const override {
    Real s = 0;
    for (const Part& p : parts_) s += p.scale * p.shape.shape(w);
    return s;
  }
  std::string description() const override { return name_; }
  Real peak_frequency_hint() const override { return hint_; }
  Real upper_frequency() const override {
    Real top = 0;
    for (const Part& p : parts_) top = std::max(top, 12.0 * p.shape.peak());
    return top;
  }
  Real tail_exponent() const override {
    Real p = 1e9;
    for (const Part& part : parts_) p = std::min(p, part.shape.high_frequency_exponent());
    return p;
  }

 private:
  std::vector<Part> parts_;
  std::string name_;
  Real hint_;
};

// m0 of a component's shape alone (scale 1).
Real shape_m0(const PeakedComponent& c) {
  PeakedSpectrum unit({{c, 1.0}}, "", c.peak());
  return spectral_moment(unit, 0);
}

std::string fmt(const char* f, Real a, Real b, Real c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

}  // namespace

SpectrumPtr issc_spectrum(Real hs, Real period, PeriodKind kind) {
  require_positive(hs, "Hs");
  require_positive(period, "the wave period");
  const Real B = two_parameter_b(period, kind);
  const char* T = kind == PeriodKind::peak ? "Tp" : kind == PeriodKind::mean ? "T1" : "Tz";
  return std::make_shared<TwoParameterSpectrum>(hs * hs * B / 4, B, "ISSC, Hs " + fmt("%.3g", hs, 0) + " m, " + T + " " + fmt("%.3g s", period, 0));
}

SpectrumPtr pierson_moskowitz_spectrum(Real hs, Real tp) {
  require_positive(hs, "Hs");
  require_positive(tp, "Tp");
  // S_PM = 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega_p/omega)^4) (DNV-RP-C205 eq. 3.5.5.1).
  const Real B = two_parameter_b(tp, PeriodKind::peak);
  return std::make_shared<TwoParameterSpectrum>(hs * hs * B / 4, B, fmt("Pierson-Moskowitz, Hs %.3g m, Tp %.3g s", hs, tp));
}

Real dnv_default_gamma(Real hs, Real tp) {
  // DNV-RP-C205 3.5.5.5: gamma = 5 for Tp/sqrt(Hs) <= 3.6, exp(5.75 - 1.15 Tp/sqrt(Hs)) up to 5, then 1.
  const Real phi = tp / std::sqrt(hs);
  if (phi <= 3.6) return 5.0;
  if (phi >= 5.0) return 1.0;
  return std::exp(5.75 - 1.15 * phi);
}

SpectrumPtr jonswap_spectrum(Real hs, Real period, PeriodKind kind, Real gamma, JonswapNormalisation norm) {
  require_positive(hs, "Hs");
  require_positive(period, "the wave period");
  auto build = [&](Real tp) {
    const Real g = gamma > 0 ? gamma : dnv_default_gamma(hs, tp);
    if (g < 1 || g > 20) throw InputError(fmt("the JONSWAP peak enhancement gamma must be in [1, 20], found %.3g", g, 0));
    const PeakedComponent c(tp, g, 5.0, 4.0);  // N = 5, M = 4: the Pierson-Moskowitz shape
    // DNV factor: S_J = (1 - 0.287 ln gamma) S_PM gamma^..., S_PM = (5/16) Hs^2 omega_p^4 omega^-5 ...
    const Real wp = 2 * pi / tp;
    const Real pm_scale = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(wp, -5);  // fn^-5 form
    const Real scale = norm == JonswapNormalisation::exact ? hs * hs / 16 / shape_m0(c) : (1 - 0.287 * std::log(g)) * pm_scale;
    return std::make_shared<PeakedSpectrum>(std::vector<PeakedSpectrum::Part>{{c, scale}},
                                            fmt("JONSWAP, Hs %.3g m, Tp %.3g s, gamma %.3g", hs, tp, g), wp);
  };
  if (kind == PeriodKind::peak) return build(period);
  // Tp that gives the requested T1 or Tz for this spectrum shape.
  auto mismatch = [&](Real tp) {
    const SpectralMoments m = spectral_moments(*build(tp));
    return (kind == PeriodKind::mean ? m.t1 : m.tz) - period;
  };
  return build(find_root(mismatch, 0.9 * period, 1.8 * period, 1e-10));
}

TorsethaugenComponents torsethaugen_components(Real hs, Real tp) {
  require_positive(hs, "Hs");
  require_positive(tp, "Tp");
  // Torsethaugen (1996), "Model for a doubly peaked wave spectrum", SINTEF STF22 A96204:
  // the fully developed sea's peak period tf = 6.6 Hs^(1/3) divides wind-dominated (Tp < tf)
  // from swell-dominated (Tp >= tf) seas.
  const Real tf = 6.6 * std::cbrt(hs);
  TorsethaugenComponents c;
  if (tp < tf) {
    const Real tl = 2.0 * std::sqrt(hs);
    const Real eps = (tf - tp) / (tf - tl);
    const Real rpw = 0.3 * std::exp(-std::pow(eps / 0.5, 2)) + 0.7;
    c = {rpw * hs, tp, std::sqrt(1 - rpw * rpw) * hs, tf + 2.0};
  } else {
    const Real eps = (tp - tf) / (25.0 - tf);
    const Real rps = 0.4 * std::exp(-std::pow(eps / 0.3, 2)) + 0.6;
    const Real hw = std::sqrt(1 - rps * rps) * hs;
    // Wind-sea peak period from its steepness: Tpw = (G0 Hw^2 / (16 s4 0.4^N))^(1/(N-1)).
    const Real N = 0.5 * std::sqrt(hs) + 3.2, M = 4.0 * (1 - 0.7 * std::exp(-hs / 3.0));
    const Real g0 = 1.0 / ((1.0 / M) * std::tgamma((N - 1) / M) * std::pow(N / M, -(N - 1) / M));
    const Real s4 = 0.08 * (1 - std::exp(-hs / 3.0));
    c = {hw, std::pow(g0 * hw * hw / (16 * s4 * std::pow(0.4, N)), 1 / (N - 1)), rps * hs, tp};
  }
  return c;
}

SpectrumPtr torsethaugen_spectrum(Real hs, Real tp) {
  const TorsethaugenComponents c = torsethaugen_components(hs, tp);
  const Real tf = 6.6 * std::cbrt(hs), g = default_gravity;
  const Real N = 0.5 * std::sqrt(hs) + 3.2;
  const Real kgamma = 35.0 * (1 + 3.5 * std::exp(-hs));  // kg (1 + kg0 exp(-Hs/kg1))
  Real gamma_wind = 1, gamma_swell = 1, M_wind = 4.0;
  if (tp < tf) {
    gamma_wind = std::max(1.0, kgamma * std::pow(2 * pi / g * c.hs_wind / (tp * tp), 0.857));
  } else {
    const Real eps = (tp - tf) / (25.0 - tf);
    gamma_swell = std::max(1.0, kgamma * std::pow(2 * pi / g * hs / (tf * tf), 0.857) * (1 + 6.0 * eps));
    M_wind = 4.0 * (1 - 0.7 * std::exp(-hs / 3.0));
  }
  const PeakedComponent wind(c.tp_wind, gamma_wind, N, M_wind), swell(c.tp_swell, gamma_swell, N, 4.0);
  // Each component is scaled to m0 = Hj^2/16 exactly (the original's fitted A_gamma is within a few percent of it).
  std::vector<PeakedSpectrum::Part> parts = {{wind, c.hs_wind * c.hs_wind / 16 / shape_m0(wind)},
                                             {swell, c.hs_swell * c.hs_swell / 16 / shape_m0(swell)}};
  return std::make_shared<PeakedSpectrum>(parts, fmt("Torsethaugen, Hs %.3g m, Tp %.3g s", hs, tp), 2 * pi / tp);
}

namespace {
class OchiHubbleSpectrum : public WaveSpectrum {
 public:
  OchiHubbleSpectrum(OchiHubbleComponent a, OchiHubbleComponent b) : c_{a, b} {}
  // S = 1/4 sum_j ((4 lj + 1)/4 wmj^4)^lj / Gamma(lj) Hj^2 / w^(4 lj + 1) exp(-(4 lj + 1)/4 (wmj/w)^4)
  // (Ochi & Hubble 1976); each term integrates to Hj^2/16.
  Real density(Real w) const override {
    if (w <= 0) return 0.0;
    Real s = 0;
    for (const auto& c : c_) {
      const Real k = (4 * c.lambda + 1) / 4;
      s += 0.25 * std::pow(k * std::pow(c.modal_frequency, 4), c.lambda) / std::tgamma(c.lambda) * c.hs * c.hs /
           std::pow(w, 4 * c.lambda + 1) * std::exp(-k * std::pow(c.modal_frequency / w, 4));
    }
    return s;
  }
  std::string description() const override { return "Ochi-Hubble six-parameter"; }
  Real peak_frequency_hint() const override { return c_[0].modal_frequency; }
  Real upper_frequency() const override { return 15.0 * std::max(c_[0].modal_frequency, c_[1].modal_frequency); }
  Real tail_exponent() const override { return 4 * std::min(c_[0].lambda, c_[1].lambda) + 1; }  // omega^-(4 lambda + 1)

 private:
  OchiHubbleComponent c_[2];
};
}  // namespace

SpectrumPtr ochi_hubble_spectrum(const OchiHubbleComponent& a, const OchiHubbleComponent& b) {
  for (const auto* c : {&a, &b}) {
    require_positive(c->hs, "Ochi-Hubble Hs_j");
    require_positive(c->modal_frequency, "Ochi-Hubble modal frequency");
    require_positive(c->lambda, "Ochi-Hubble lambda");
  }
  return std::make_shared<OchiHubbleSpectrum>(a, b);
}

namespace {
class TabulatedSpectrum : public WaveSpectrum {
 public:
  TabulatedSpectrum(std::vector<Real> w, std::vector<Real> s, std::string name) : w_(std::move(w)), s_(std::move(s)), name_(std::move(name)) {}
  Real density(Real w) const override {
    if (w < w_.front() || w > w_.back()) return 0.0;
    const size_t i = std::min<size_t>(std::upper_bound(w_.begin(), w_.end(), w) - w_.begin(), w_.size() - 1);
    if (i == 0) return s_[0];
    const Real f = (w - w_[i - 1]) / (w_[i] - w_[i - 1]);
    return s_[i - 1] + f * (s_[i] - s_[i - 1]);
  }
  std::string description() const override { return name_; }
  Real peak_frequency_hint() const override { return w_[std::max_element(s_.begin(), s_.end()) - s_.begin()]; }
  Real upper_frequency() const override { return w_.back(); }
  Real tail_exponent() const override { return 0.0; }  // zero beyond the last point

 private:
  std::vector<Real> w_, s_;
  std::string name_;
};
}  // namespace

SpectrumPtr tabulated_spectrum(std::vector<Real> omega, std::vector<Real> density, std::string name) {
  if (omega.size() < 2 || omega.size() != density.size()) throw InputError("a tabulated spectrum needs at least two (omega, S) points");
  for (size_t i = 0; i < omega.size(); ++i) {
    if (i > 0 && !(omega[i] > omega[i - 1])) throw InputError("tabulated spectrum: frequencies must increase");
    if (!(density[i] >= 0)) throw InputError("tabulated spectrum: S must be >= 0");
  }
  return std::make_shared<TabulatedSpectrum>(std::move(omega), std::move(density), std::move(name));
}

SpectrumPtr read_tabulated_spectrum(const std::filesystem::path& file) {
  const TwoColumnTable table = read_two_column_csv(file, {"omega_rad_s,S_m2s_rad", "f_hz,S_m2_hz"});
  const bool hertz = table.header == "f_hz,S_m2_hz";
  std::vector<Real> w, s;
  for (size_t k = 0; k < table.first.size(); ++k) {
    const SourceLocation at{table.file, table.lines[k], 0};
    if (table.second[k] < 0) throw InputError("spectral density must be >= 0", at);
    const Real omega = hertz ? 2 * pi * table.first[k] : table.first[k];
    if (!w.empty() && !(omega > w.back())) throw InputError("frequencies must increase", at);
    w.push_back(omega);
    s.push_back(hertz ? table.second[k] / (2 * pi) : table.second[k]);  // S(omega) = S(f) / 2 pi
  }
  return tabulated_spectrum(std::move(w), std::move(s), "tabulated (" + file.filename().string() + ")");
}

}  // namespace seaload
