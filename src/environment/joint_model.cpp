#include "seaload/environment/joint_model.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "environment/optimize.hpp"
#include "seaload/core/csv.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

Real JointModel::hs_sf(Real h) const { return h <= gamma ? 1.0 : std::exp(-std::pow((h - gamma) / alpha, beta)); }
Real JointModel::hs_cdf(Real h) const { return h <= gamma ? 0.0 : -std::expm1(-std::pow((h - gamma) / alpha, beta)); }
Real JointModel::hs_pdf(Real h) const {
  if (h <= gamma) return 0.0;
  const Real z = (h - gamma) / alpha;
  return beta / alpha * std::pow(z, beta - 1) * std::exp(-std::pow(z, beta));
}
Real JointModel::hs_quantile(Real p) const { return gamma + alpha * std::pow(-std::log1p(-p), 1 / beta); }
Real JointModel::hs_quantile_from_sf(Real q) const { return gamma + alpha * std::pow(-std::log(q), 1 / beta); }
Real JointModel::log_t_mean(Real h) const { return a0 + a1 * std::pow(h, a2); }
Real JointModel::log_t_sd(Real h) const { return b0 + b1 * std::exp(b2 * h); }
Real JointModel::t_pdf_given_hs(Real t, Real h) const {
  if (t <= 0) return 0.0;
  const Real s = log_t_sd(h), z = (std::log(t) - log_t_mean(h)) / s;
  return std::exp(-0.5 * z * z) / (std::sqrt(2 * pi) * s * t);
}
Real JointModel::density(Real h, Real t) const { return hs_pdf(h) * t_pdf_given_hs(t, h); }

std::string JointModel::check() const {
  if (!(alpha > 0) || !(beta > 0)) return "the Weibull scale alpha and shape beta must be positive";
  if (!std::isfinite(gamma)) return "the Weibull location gamma must be finite";
  for (Real h : {gamma + 1e-6, gamma + 1.0, gamma + 5.0, gamma + 20.0})
    if (!(log_t_sd(h) > 0)) return "the standard deviation b0 + b1 exp(b2 Hs) of ln T is not positive at Hs = " + std::to_string(h);
  return "";
}

std::vector<std::string> predefined_joint_model_names() { return {"dnv-north-atlantic", "dnv-world-wide", "vbg2012"}; }

JointModel predefined_joint_model(const std::string& name) {
  JointModel m;
  m.name = name;
  m.period_kind = PeriodKind::zero_crossing;
  if (name == "dnv-north-atlantic") {
    // DNV-RP-C205 (2010) Table C-3, North Atlantic, Hs-Tz (as recalled; check against the document).
    m.alpha = 3.041, m.beta = 1.484, m.gamma = 0.661;
    m.a0 = 0.700, m.a1 = 1.27, m.a2 = 0.131;
    m.b0 = 0.1334, m.b1 = 0.0264, m.b2 = -0.1906;
  } else if (name == "dnv-world-wide") {
    // DNV-RP-C205 (2010) Table C-3, world-wide, Hs-Tz (as recalled; check against the document).
    m.alpha = 1.798, m.beta = 1.214, m.gamma = 0.856;
    m.a0 = -1.010, m.a1 = 2.847, m.a2 = 0.075;
    m.b0 = 0.161, m.b1 = 0.146, m.b2 = -0.683;
  } else if (name == "vbg2012") {
    // Vanem & Bitner-Gregersen (2012), North Atlantic hindcast; as used by Haselsteiner et al. (2017).
    m.alpha = 2.776, m.beta = 1.471, m.gamma = 0.8888;
    m.a0 = 0.1000, m.a1 = 1.489, m.a2 = 0.1901;
    m.b0 = 0.0400, m.b1 = 0.1748, m.b2 = -0.2243;
  } else {
    std::string names;
    for (const auto& n : predefined_joint_model_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("unknown joint model '" + name + "': expected " + names + " or a model file (.toml)");
  }
  return m;
}

JointModel read_joint_model(const std::filesystem::path& file) {
  const std::string src = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError("joint model file not found", {src});
  toml::table t;
  try {
    t = toml::parse_file(src);
  } catch (const toml::parse_error& e) {
    throw InputError(std::string(e.description()), {src, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column)});
  }
  auto where = [&](const toml::node& n) {
    return SourceLocation{src, static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
  };
  auto check_keys = [&](const toml::table& tab, const std::set<std::string>& valid, const std::string& section) {
    for (const auto& [k, v] : tab)
      if (!valid.count(std::string(k.str()))) {
        std::string list;
        for (const auto& s : valid) list += (list.empty() ? "" : ", ") + s;
        throw InputError("unknown key '" + std::string(k.str()) + "'" + section + "; valid keys: " + list, where(v));
      }
  };
  check_keys(t, {"name", "period", "hs", "log_period"}, "");
  JointModel m;
  m.name = t["name"].value_or(file.stem().string());
  m.period_kind = period_kind_from_string(t["period"].value_or(std::string("tz")));
  auto number = [&](const char* table, const char* key) {
    const toml::table* tab = t[table].as_table();
    if (!tab) throw InputError(std::string("missing section [") + table + "]", {src});
    const toml::node* n = tab->get(key);
    if (!n) throw InputError(std::string("missing key '") + key + "' in [" + table + "]", where(*tab));
    if (!n->is_number()) throw InputError(std::string("'") + key + "' in [" + table + "] must be a number", where(*n));
    return n->is_integer() ? static_cast<Real>(n->as_integer()->get()) : n->as_floating_point()->get();
  };
  m.alpha = number("hs", "alpha"), m.beta = number("hs", "beta"), m.gamma = number("hs", "gamma");
  m.a0 = number("log_period", "a0"), m.a1 = number("log_period", "a1"), m.a2 = number("log_period", "a2");
  m.b0 = number("log_period", "b0"), m.b1 = number("log_period", "b1"), m.b2 = number("log_period", "b2");
  check_keys(*t["hs"].as_table(), {"alpha", "beta", "gamma"}, " in [hs]");
  check_keys(*t["log_period"].as_table(), {"a0", "a1", "a2", "b0", "b1", "b2"}, " in [log_period]");
  if (const std::string bad = m.check(); !bad.empty()) throw InputError(bad, {src});
  return m;
}

void write_joint_model(const JointModel& m, std::ostream& out, const std::string& comment) {
  std::istringstream lines(comment);
  for (std::string l; std::getline(lines, l);) out << "# " << l << "\n";
  out << std::setprecision(10);
  out << "name = \"" << m.name << "\"\nperiod = \"" << (m.period_kind == PeriodKind::peak ? "tp" : m.period_kind == PeriodKind::mean ? "t1" : "tz") << "\"\n\n";
  out << "[hs]  # 3-parameter Weibull: F(h) = 1 - exp(-((h - gamma) / alpha)^beta)\n";
  out << "alpha = " << m.alpha << "\nbeta = " << m.beta << "\ngamma = " << m.gamma << "\n\n";
  out << "[log_period]  # ln T | Hs normal: mean a0 + a1 Hs^a2, standard deviation b0 + b1 exp(b2 Hs)\n";
  out << "a0 = " << m.a0 << "\na1 = " << m.a1 << "\na2 = " << m.a2 << "\n";
  out << "b0 = " << m.b0 << "\nb1 = " << m.b1 << "\nb2 = " << m.b2 << "\n";
}

std::string JointModelFit::summary() const {
  std::ostringstream s;
  s << std::setprecision(6) << "Hs: alpha " << model.alpha << " m, beta " << model.beta << ", gamma " << model.gamma
    << " m; ln " << period_name(model.period_kind) << ": a " << model.a0 << ", " << model.a1 << ", " << model.a2 << "; b "
    << model.b0 << ", " << model.b1 << ", " << model.b2 << "\nlog-likelihood of the Hs marginal " << log_likelihood;
  if (chi_square_cells > 0) s << "; chi-square " << chi_square << " over " << chi_square_cells << " cells";
  s << "; " << conditional_classes << " Hs classes in the conditional fit";
  return s.str();
}

namespace {

// P(lo < Z < hi) for a standard normal Z without cancellation in either tail.
Real normal_interval(Real lo, Real hi) {
  return lo > 0 ? normal_sf(lo) - normal_sf(hi) : normal_cdf(hi) - normal_cdf(lo);
}

// P(lo < H < hi) under the Weibull, from the side that keeps precision.
Real weibull_interval(const JointModel& w, Real lo, Real hi) {
  return w.hs_sf(lo) < 0.5 ? w.hs_sf(lo) - w.hs_sf(hi) : w.hs_cdf(hi) - w.hs_cdf(lo);
}

// Weighted least-squares fits of the ln T mean and deviation curves to per-class values.
void fit_conditional_curves(JointModel& m, const std::vector<Real>& h, const std::vector<Real>& mean,
                            const std::vector<Real>& sd, const std::vector<Real>& weight) {
  if (h.size() < 3) throw InputError("too few Hs classes with data to fit the conditional period distribution (need 3)");
  auto sse = [&](auto residual) {  // residual(i) at class i
    Real s = 0;
    for (size_t i = 0; i < h.size(); ++i) s += weight[i] * std::pow(residual(i), 2);
    return s;
  };
  Real best = -1e300;
  for (Real a2 : {0.1, 0.3, 0.6, 1.0}) {  // a few starts: the power law has shallow valleys
    std::vector<double> x = {mean.front() - 0.5, 0.5, a2};
    const Real v = detail::maximize(
        [&](const std::vector<double>& p) { return -sse([&](size_t i) { return p[0] + p[1] * std::pow(h[i], p[2]) - mean[i]; }); },
        x, {-3, 0, 0.001}, {5, 20, 3});  // a0 >= -3: without it a0 -> -inf, a1 -> inf, a2 -> 0 mimics a log law
    if (v > best) best = v, m.a0 = x[0], m.a1 = x[1], m.a2 = x[2];
  }
  best = -1e300;
  for (Real b2 : {-1.0, -0.3, -0.1}) {
    std::vector<double> x = {sd.back(), sd.front() - sd.back(), b2};
    const Real v = detail::maximize(
        [&](const std::vector<double>& p) { return -sse([&](size_t i) { return p[0] + p[1] * std::exp(p[2] * h[i]) - sd[i]; }); },
        x, {0, -2, -10}, {2, 5, 2});
    if (v > best) best = v, m.b0 = x[0], m.b1 = x[1], m.b2 = x[2];
  }
}

}  // namespace

JointModelFit fit_joint_model(const ScatterDiagram& d) {
  JointModelFit fit;
  JointModel& m = fit.model;
  m.name = "fitted to " + std::filesystem::path(d.file).filename().string();
  m.period_kind = d.period_kind;
  const auto he = d.hs_edges(), te = d.period_edges();
  const auto p_hs = d.hs_marginal();
  const Real N = d.total();
  // 1. Weibull by binned likelihood: sum_i n_i ln(F(e_i+1) - F(e_i)).
  Real first_upper = he.back();
  for (size_t i = 0; i < p_hs.size(); ++i)
    if (p_hs[i] > 0) {
      first_upper = he[i + 1];
      break;
    }
  Real mean_h = 0;
  for (size_t i = 0; i < p_hs.size(); ++i) mean_h += p_hs[i] * d.hs[i];
  auto hs_loglik = [&](const std::vector<double>& x) {
    JointModel w;
    w.alpha = x[0], w.beta = x[1], w.gamma = x[2];
    Real ll = 0;
    for (size_t i = 0; i < p_hs.size(); ++i) {
      if (p_hs[i] == 0) continue;
      ll += N * p_hs[i] * std::log(std::max(weibull_interval(w, he[i], he[i + 1]), 1e-300));
    }
    return ll;
  };
  std::vector<double> x = {mean_h, 1.5, 0.5 * first_upper};
  fit.log_likelihood = detail::maximize(hs_loglik, x, {0.01, 0.3, 0.0}, {100, 10, first_upper * (1 - 1e-9)});
  m.alpha = x[0], m.beta = x[1], m.gamma = x[2];
  // 2. ln T | Hs per Hs class by binned likelihood, at the class's Weibull-weighted mean Hs.
  std::vector<Real> hh, mu, sd, w;
  for (int i = 0; i < d.counts.rows(); ++i) {
    const Real n_i = d.counts.row(i).sum();
    int nonzero = 0;
    for (int j = 0; j < d.counts.cols(); ++j) nonzero += d.counts(i, j) > 0;
    if (n_i < 1e-4 * N || nonzero < 2) continue;
    Real lm = 0, lv = 0;
    for (int j = 0; j < d.counts.cols(); ++j) lm += d.counts(i, j) * std::log(d.period[j]) / n_i;
    for (int j = 0; j < d.counts.cols(); ++j) lv += d.counts(i, j) * std::pow(std::log(d.period[j]) - lm, 2) / n_i;
    std::vector<double> y = {lm, std::sqrt(lv) + 0.01};
    detail::maximize(
        [&](const std::vector<double>& p) {
          Real ll = 0;
          for (int j = 0; j < d.counts.cols(); ++j) {
            if (d.counts(i, j) == 0) continue;
            const Real q = normal_interval((std::log(te[j]) - p[0]) / p[1], (std::log(te[j + 1]) - p[0]) / p[1]);
            ll += d.counts(i, j) * std::log(std::max(q, 1e-300));
          }
          return ll;
        },
        y, {lm - 2, 1e-3}, {lm + 2, 2});
    const Real mass = weibull_interval(m, he[i], he[i + 1]);
    const Real h_mean = mass > 0 ? integrate([&](Real h) { return h * m.hs_pdf(h); }, std::max(he[i], m.gamma), he[i + 1]) / mass : d.hs[i];
    hh.push_back(h_mean), mu.push_back(y[0]), sd.push_back(y[1]), w.push_back(n_i);
  }
  fit.conditional_classes = static_cast<int>(hh.size());
  fit_conditional_curves(m, hh, mu, sd, w);
  // 3. Chi-square of the fitted model over cells expecting at least 5 counts.
  for (int i = 0; i < d.counts.rows(); ++i)
    for (int j = 0; j < d.counts.cols(); ++j) {
      const Real lo = std::max(he[i], m.gamma);
      if (he[i + 1] <= lo) continue;
      const Real p = integrate(
          [&](Real h) {
            const Real mu_h = m.log_t_mean(h), s = m.log_t_sd(h);
            return m.hs_pdf(h) * normal_interval((std::log(te[j]) - mu_h) / s, (std::log(te[j + 1]) - mu_h) / s);
          },
          lo, he[i + 1], 1e-8);
      const Real expected = N * p;
      if (expected < 5) continue;
      fit.chi_square += std::pow(d.counts(i, j) - expected, 2) / expected;
      ++fit.chi_square_cells;
    }
  return fit;
}

JointModelFit fit_joint_model(const std::vector<Real>& hs, const std::vector<Real>& t, PeriodKind kind) {
  if (hs.size() != t.size() || hs.size() < 30) throw InputError("a sea-state series needs at least 30 (Hs, T) pairs");
  JointModelFit fit;
  JointModel& m = fit.model;
  m.name = "fitted to a series of " + std::to_string(hs.size()) + " sea states";
  m.period_kind = kind;
  const Real h_min = *std::min_element(hs.begin(), hs.end());
  Real mean_h = 0;
  for (Real h : hs) mean_h += h / hs.size();
  std::vector<double> x = {mean_h, 1.5, 0.5 * h_min};
  fit.log_likelihood = detail::maximize(
      [&](const std::vector<double>& p) {
        JointModel w;
        w.alpha = p[0], w.beta = p[1], w.gamma = p[2];
        Real ll = 0;
        for (Real h : hs) ll += std::log(w.hs_pdf(h));
        return ll;
      },
      x, {0.01, 0.3, 0.0}, {100, 10, h_min * (1 - 1e-9)});
  m.alpha = x[0], m.beta = x[1], m.gamma = x[2];
  // Conditional statistics per 0.5 m Hs bin (normal MLE of ln T), then the curves.
  std::map<int, std::vector<size_t>> bins;
  for (size_t k = 0; k < hs.size(); ++k) bins[static_cast<int>(std::floor(hs[k] / 0.5))].push_back(k);
  std::vector<Real> hh, mu, sd, w;
  for (const auto& [bin, members] : bins) {
    if (members.size() < 10) continue;
    Real sh = 0, sl = 0, sl2 = 0;
    for (size_t k : members) sh += hs[k], sl += std::log(t[k]), sl2 += std::pow(std::log(t[k]), 2);
    const Real n = static_cast<Real>(members.size());
    hh.push_back(sh / n), mu.push_back(sl / n), sd.push_back(std::sqrt(std::max(sl2 / n - std::pow(sl / n, 2), 1e-12))), w.push_back(n);
  }
  fit.conditional_classes = static_cast<int>(hh.size());
  fit_conditional_curves(m, hh, mu, sd, w);
  return fit;
}

void read_sea_state_series(const std::filesystem::path& file, std::vector<Real>& hs, std::vector<Real>& t, PeriodKind& kind) {
  const TwoColumnTable table = read_two_column_csv(file, {"hs_m,tz_s", "hs_m,tp_s", "hs_m,t1_s"});
  kind = table.header == "hs_m,tz_s" ? PeriodKind::zero_crossing : table.header == "hs_m,tp_s" ? PeriodKind::peak : PeriodKind::mean;
  for (size_t k = 0; k < table.first.size(); ++k) {
    if (!(table.first[k] > 0)) throw InputError("Hs must be positive, found " + std::to_string(table.first[k]), {table.file, table.lines[k]});
    if (!(table.second[k] > 0))
      throw InputError("the period must be positive, found " + std::to_string(table.second[k]), {table.file, table.lines[k]});
  }
  hs = table.first;
  t = table.second;
}

}  // namespace seaload
