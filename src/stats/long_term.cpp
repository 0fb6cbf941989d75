#include "seaload/stats/long_term.hpp"

#include <mutex>
#include <exception>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "seaload/core/csv.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

namespace {
constexpr Real seconds_per_year = hours_per_year * 3600;

std::string number(Real v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

Real LongTermCase::upcrossing_rate() const { return std::sqrt(m2 / m0) / (2 * pi); }

SpectrumFamily spectrum_family_from_string(const std::string& s) { return enum_from_string<SpectrumFamily>(s, "spectrum"); }

std::vector<WeightedValue> read_weighted_values(const std::filesystem::path& file, const std::string& header) {
  const TwoColumnTable table = read_two_column_csv(file, {header});
  std::vector<WeightedValue> out;
  Real total = 0;
  for (size_t k = 0; k < table.first.size(); ++k) {
    if (table.second[k] < 0) throw InputError("a probability must be >= 0", {table.file, table.lines[k]});
    out.push_back({table.first[k], table.second[k]});
    total += table.second[k];
  }
  if (std::abs(total - 1) > 1e-6) throw InputError("the probabilities sum to " + number(total) + ", not 1", {table.file});
  return out;
}

std::vector<WeightedValue> uniform_headings(const TransferFunction& tf) {
  std::vector<WeightedValue> h;
  if (tf.covers_all_headings())
    for (int i = 0; i < 12; ++i) h.push_back({30.0 * i, 1.0 / 12});
  else
    for (Real b : tf.heading_deg()) h.push_back({b, 1.0 / tf.heading_deg().size()});
  return h;
}

SpectrumPtr sea_state_spectrum(const LongTermSetup& setup, Real hs, Real period, PeriodKind kind) {
  return setup.spectrum == SpectrumFamily::issc ? issc_spectrum(hs, period, kind) : jonswap_spectrum(hs, period, kind, setup.jonswap_gamma);
}

std::vector<std::vector<LongTermCase>> long_term_cases(const std::vector<TransferFunction>& tfs, const ScatterDiagram& sd,
                                                       const LongTermSetup& setup) {
  auto total = [](const std::vector<WeightedValue>& v) {
    Real t = 0;
    for (const auto& x : v) {
      if (x.probability < 0) throw InputError("probabilities must be >= 0");
      t += x.probability;
    }
    return t;
  };
  if (std::abs(total(setup.headings) - 1) > 1e-6) throw InputError("heading probabilities must sum to 1");
  if (std::abs(total(setup.speeds) - 1) > 1e-6) throw InputError("speed probabilities must sum to 1");
  // Sea-state spectra, built once.
  struct SeaState {
    Real p, hs, t;
    SpectrumPtr spectrum;
  };
  std::vector<SeaState> states;
  for (int i = 0; i < sd.counts.rows(); ++i)
    for (int j = 0; j < sd.counts.cols(); ++j) {
      const Real p = sd.probability(i, j);
      if (p == 0) continue;
      states.push_back({p, sd.hs[i], sd.period[j], sea_state_spectrum(setup, sd.hs[i], sd.period[j], sd.period_kind)});
    }
  std::vector<std::vector<LongTermCase>> out(tfs.size());
  const std::vector<Real>* grid = nullptr;
  std::unique_ptr<ResponseQuadrature> q;
  Eigen::MatrixXd S;  // spectrum at the nodes (rows) for each sea state (columns), for the current grid
  for (size_t r = 0; r < tfs.size(); ++r) {
    const TransferFunction& tf = tfs[r];
    if (!grid || *grid != tf.omega()) {
      grid = &tf.omega();
      q = std::make_unique<ResponseQuadrature>(tf.omega());
      S.resize(static_cast<Eigen::Index>(q->omega.size()), static_cast<Eigen::Index>(states.size()));
      for (size_t k = 0; k < states.size(); ++k) {
        const auto v = spectrum_at_nodes(*states[k].spectrum, *q);
        S.col(static_cast<Eigen::Index>(k)) = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
      }
    }
    // Rows 2c and 2c+1 weigh the nodes for m0 and m2 of (speed, heading) combination c: one
    // matrix product gives every moment of every sea state.
    std::vector<std::pair<const WeightedValue*, const WeightedValue*>> combos;
    for (const auto& s : setup.speeds)
      for (const auto& h : setup.headings)
        if (s.probability * h.probability > 0) combos.emplace_back(&s, &h);
    Eigen::MatrixXd K(2 * static_cast<Eigen::Index>(combos.size()), S.rows());
    for (size_t c = 0; c < combos.size(); ++c) {
      const ResponseKernel kernel(tf, *q, combos[c].second->value, tf.speed_index(combos[c].first->value), setup.spreading,
                                  setup.gravity);
      K.row(2 * static_cast<Eigen::Index>(c)) = kernel.moment_weights(0).transpose();
      K.row(2 * static_cast<Eigen::Index>(c) + 1) = kernel.moment_weights(2).transpose();
    }
    const Eigen::MatrixXd M = K * S;
    for (size_t c = 0; c < combos.size(); ++c)
      for (size_t k = 0; k < states.size(); ++k) {
        const Real m0 = M(2 * static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(k));
        const Real m2 = M(2 * static_cast<Eigen::Index>(c) + 1, static_cast<Eigen::Index>(k));
        if (!(m0 > 0) || !(m2 > 0)) continue;  // no response in this combination
        out[r].push_back({states[k].p * combos[c].first->probability * combos[c].second->probability, m0, m2, states[k].hs,
                          states[k].t, combos[c].second->value, combos[c].first->value});
      }
  }
  return out;
}

std::vector<LongTermCase> long_term_cases(const TransferFunction& tf, const ScatterDiagram& sd, const LongTermSetup& setup) {
  return long_term_cases(std::vector<TransferFunction>{tf}, sd, setup).front();
}

std::vector<WeightedValue> equally_likely(const std::vector<Real>& values) {
  std::vector<WeightedValue> out;
  for (Real v : values) out.push_back({v, 1.0 / values.size()});
  return out;
}

std::vector<std::vector<LongTermCase>> long_term_cases_per_sea_state(
    const ScatterDiagram& sd, const LongTermSetup& setup,
    const std::function<std::vector<TransferFunction>(const WaveSpectrum& sea_state)>& in_sea_state) {
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < sd.counts.rows(); ++i)
    for (int j = 0; j < sd.counts.cols(); ++j)
      if (sd.counts(i, j) > 0) cells.push_back({i, j});
  // Each cell alone, then weighted by its probability: [cell][response] (the cells in parallel).
  std::vector<std::vector<std::vector<LongTermCase>>> per_cell(cells.size());
  std::exception_ptr failure;
  std::mutex failure_lock;
#pragma omp parallel for schedule(dynamic, 1)
  for (long c = 0; c < static_cast<long>(cells.size()); ++c) {
    try {
      const auto [i, j] = cells[c];
      const std::vector<TransferFunction> tfs = in_sea_state(*sea_state_spectrum(setup, sd.hs[i], sd.period[j], sd.period_kind));
      ScatterDiagram cell = sd;
      cell.hs = {sd.hs[i]};
      cell.period = {sd.period[j]};
      cell.counts = Eigen::MatrixXd::Ones(1, 1);
      per_cell[c].resize(tfs.size());
      for (size_t k = 0; k < tfs.size(); ++k) {
        LongTermSetup one = setup;
        if (one.headings.empty()) one.headings = uniform_headings(tfs[k]);
        for (LongTermCase lc : long_term_cases(tfs[k], cell, one)) {
          lc.probability *= sd.probability(i, j);
          per_cell[c][k].push_back(lc);
        }
      }
    } catch (...) {
      const std::lock_guard<std::mutex> guard(failure_lock);
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  std::vector<std::vector<LongTermCase>> out;
  for (auto& by_response : per_cell) {
    out.resize(std::max(out.size(), by_response.size()));
    for (size_t k = 0; k < by_response.size(); ++k) out[k].insert(out[k].end(), by_response[k].begin(), by_response[k].end());
  }
  return out;
}

DesignValue design_value(std::vector<LongTermCase> cases, Real duration_hours, const DesignLevel& level) {
  if (level.probability.has_value() == level.return_period_years.has_value())
    throw InputError("a design value needs either a probability per cycle or a return period");
  if (level.return_period_years && !(*level.return_period_years * hours_per_year > duration_hours))
    throw InputError("the return period must be longer than the sea-state duration (" + number(duration_hours) + " h)");
  DesignValue d{LongTermStatistics(std::move(cases), duration_hours), 0, 0};
  d.probability = level.probability ? *level.probability : 1 / d.statistics.cycles(*level.return_period_years);
  d.value = d.statistics.value_at_probability(d.probability);
  return d;
}

LongTermStatistics::LongTermStatistics(std::vector<LongTermCase> cases, Real duration_hours)
    : cases_(std::move(cases)), duration_h_(duration_hours) {
  if (cases_.empty()) throw InputError("no sea state gives a response: nothing to do long-term statistics on");
  if (!(duration_hours > 0)) throw InputError("the sea-state duration must be positive");
  Real p = 0;
  for (const auto& c : cases_) {
    rate_ += c.probability * c.upcrossing_rate();
    p += c.probability;
  }
  rate_ /= p;  // cases may omit combinations without response: rates per unit of the remaining time
}

Real LongTermStatistics::exceedance_per_cycle(Real x) const {
  Real num = 0, den = 0;
  for (const auto& c : cases_) {
    const Real w = c.probability * c.upcrossing_rate();
    num += w * std::exp(-x * x / (2 * c.m0));
    den += w;
  }
  return num / den;
}

Real LongTermStatistics::mean_upcrossing_rate() const { return rate_; }
Real LongTermStatistics::cycles(Real years) const { return rate_ * years * seconds_per_year; }

Real LongTermStatistics::value_at_probability(Real q) const {
  if (!(q > 0 && q < 1)) throw InputError("the exceedance probability must be between 0 and 1, found " + number(q));
  Real hi = 0;
  for (const auto& c : cases_) hi = std::max(hi, std::sqrt(c.m0));
  hi *= std::sqrt(-2 * std::log(q)) + 1;  // Q(hi) <= exp(-hi^2 / 2 max m0) < q
  // In y = x^2, ln Q is close to linear (exactly so for one sea state): the root finder converges fast.
  const Real y = find_root([&](Real yy) { return std::log(exceedance_per_cycle(std::sqrt(yy))) - std::log(q); }, 0.0, hi * hi, 1e-13);
  return std::sqrt(y);
}

Real LongTermStatistics::value_for_return_period(Real years) const {
  if (!(years * hours_per_year > duration_h_)) throw InputError("the return period must be longer than the sea-state duration");
  return value_at_probability(1 / cycles(years));
}

Real LongTermStatistics::sea_state_exceedance(Real x) const {
  Real s = 0, p = 0;
  const Real D = duration_h_ * 3600;
  for (const auto& c : cases_) {
    s += c.probability * -std::expm1(-c.upcrossing_rate() * D * std::exp(-x * x / (2 * c.m0)));
    p += c.probability;
  }
  return s / p;
}

Real LongTermStatistics::sea_state_grouped_value(Real years) const {
  const Real sea_states = years * hours_per_year / duration_h_;
  if (!(sea_states > 1)) throw InputError("the return period must be longer than the sea-state duration");
  Real hi = 0;
  for (const auto& c : cases_) hi = std::max(hi, std::sqrt(c.m0 * 2 * std::log(c.upcrossing_rate() * duration_h_ * 3600 * sea_states + 3)));
  hi *= 1.5;
  return find_root([&](Real x) { return std::log(sea_state_exceedance(x)) + std::log(sea_states); }, 0.0, hi, 1e-12);
}

LongTermStatistics::WeibullFit LongTermStatistics::weibull_fit() const {
  // Least squares of ln(-ln Q) = k ln x - k ln scale over Q = 1e-2 ... 1e-9.
  std::vector<Real> X, Y;
  for (int e = 2; e <= 9; ++e) {
    const Real q = std::pow(10.0, -e);
    X.push_back(std::log(value_at_probability(q)));
    Y.push_back(std::log(-std::log(q)));
  }
  const Real n = static_cast<Real>(X.size());
  Real sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < X.size(); ++i) sx += X[i], sy += Y[i], sxx += X[i] * X[i], sxy += X[i] * Y[i];
  WeibullFit w;
  w.shape = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  w.scale = std::exp(-(sy - w.shape * sx) / n / w.shape);
  for (size_t i = 0; i < X.size(); ++i)
    w.max_log_error = std::max(w.max_log_error, std::abs(w.shape * (X[i] - std::log(w.scale)) - Y[i]));
  return w;
}

std::vector<Contribution> LongTermStatistics::grouped(Real x, const std::function<Contribution(const LongTermCase&)>& group) const {
  std::map<std::string, Contribution> share;
  Real total = 0;
  for (const auto& c : cases_) {
    const Real e = c.probability * c.upcrossing_rate() * std::exp(-x * x / (2 * c.m0));
    const Contribution g = group(c);
    share.emplace(g.what, g).first->second.fraction += e;
    total += e;
  }
  std::vector<Contribution> out;
  for (auto& [k, v] : share) {
    v.fraction = total > 0 ? v.fraction / total : 0;
    out.push_back(v);
  }
  std::sort(out.begin(), out.end(), [](const Contribution& a, const Contribution& b) { return a.fraction > b.fraction; });
  return out;
}

std::vector<Contribution> LongTermStatistics::dominant_sea_states(Real x, int top) const {
  auto out = grouped(x, [](const LongTermCase& c) {
    Contribution g{"Hs " + number(c.hs) + " m, T " + number(c.period) + " s"};
    g.hs = c.hs, g.period = c.period;
    return g;
  });
  if (static_cast<int>(out.size()) > top) out.resize(top);
  return out;
}
std::vector<Contribution> LongTermStatistics::by_heading(Real x) const {
  return grouped(x, [](const LongTermCase& c) {
    Contribution g{"heading " + number(c.heading_deg) + " deg"};
    g.heading_deg = c.heading_deg;
    return g;
  });
}
std::vector<Contribution> LongTermStatistics::by_speed(Real x) const {
  return grouped(x, [](const LongTermCase& c) {
    Contribution g{"speed " + number(c.speed_kn) + " kn"};
    g.speed_kn = c.speed_kn;
    return g;
  });
}
std::vector<Contribution> LongTermStatistics::by_heading_and_speed(Real x) const {
  return grouped(x, [](const LongTermCase& c) {
    Contribution g{"heading " + number(c.heading_deg) + " deg, speed " + number(c.speed_kn) + " kn"};
    g.heading_deg = c.heading_deg, g.speed_kn = c.speed_kn;
    return g;
  });
}

}  // namespace seaload
