#include "seaload/design/operability.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

Real ochi_threshold_velocity(Real length_m, Real gravity) { return 0.093 * std::sqrt(gravity * length_m); }

Real motion_sickness_incidence(Real a, Real omega, Real g) {
  const Real mu = -0.819 + 2.32 * std::pow(std::log10(omega), 2);
  return 100 * normal_cdf((std::log10(a / g) - mu) / 0.4);
}

namespace {

constexpr Real mean_absolute_per_rms = 0.7978845608028654;  // sqrt(2 / pi)

}  // namespace

Real criterion_value(const OperabilityCriterion& c, const ResponseMoments& m, Real g) {
  switch (c.statistic) {
    case CriterionStatistic::rms: return std::sqrt(m.m0);
    case CriterionStatistic::significant: return 2 * std::sqrt(m.m0);
    case CriterionStatistic::exceedance_probability: return m.m0 > 0 ? std::exp(-c.threshold * c.threshold / (2 * m.m0)) : 0.0;
    case CriterionStatistic::slamming_probability:
      // Ochi (1964): relative motion above the clearance and relative velocity above the
      // threshold, independent Gaussian processes: the product of their Rayleigh exceedances.
      if (!(m.m0 > 0) || !(m.m2 > 0)) return 0.0;
      return std::exp(-c.threshold * c.threshold / (2 * m.m0) - c.threshold_velocity * c.threshold_velocity / (2 * m.m2));
    case CriterionStatistic::motion_sickness_incidence:
      if (!(m.m0 > 0) || !(m.m2 > 0)) return 0.0;
      return motion_sickness_incidence(mean_absolute_per_rms * std::sqrt(m.m0), std::sqrt(m.m2 / m.m0), g);
  }
  return 0;
}

Real criterion_limiting_hs(const OperabilityCriterion& c, const ResponseMoments& m, Real hs, Real g) {
  const Real infinite = std::numeric_limits<Real>::infinity();
  // Per unit Hs^2: the moments of the same RAOs in a sea state of Hs = 1 m.
  const Real m0 = m.m0 / (hs * hs), m2 = m.m2 / (hs * hs);
  if (!(m0 > 0)) return infinite;
  switch (c.statistic) {
    case CriterionStatistic::rms: return c.limit / std::sqrt(m0);
    case CriterionStatistic::significant: return c.limit / (2 * std::sqrt(m0));
    case CriterionStatistic::exceedance_probability:  // exp(-a^2 / (2 m0 Hs^2)) = P
      return c.threshold / std::sqrt(-2 * std::log(c.limit) * m0);
    case CriterionStatistic::slamming_probability: {  // a^2 / (2 m0 Hs^2) + v^2 / (2 m2 Hs^2) = -ln P
      if (!(m2 > 0)) return infinite;
      return std::sqrt((c.threshold * c.threshold / m0 + c.threshold_velocity * c.threshold_velocity / m2) / (-2 * std::log(c.limit)));
    }
    case CriterionStatistic::motion_sickness_incidence: {  // log10(0.798 sqrt(m0) Hs / g) = mu + 0.4 z, z = Phi^-1(MSI / 100)
      if (!(m2 > 0)) return infinite;
      const Real omega = std::sqrt(m2 / m0), mu = -0.819 + 2.32 * std::pow(std::log10(omega), 2);
      return g * std::pow(10.0, mu + 0.4 * normal_quantile(c.limit / 100)) / (mean_absolute_per_rms * std::sqrt(m0));
    }
  }
  return infinite;
}

LimitingWaveHeight limiting_wave_height(const std::vector<OperabilityCriterion>& criteria,
                                        const std::function<std::vector<ResponseMoments>(Real hs)>& moments, Real cap_hs, Real g,
                                        Real tolerance, int max_iterations) {
  if (criteria.empty()) throw InputError("operability needs at least one criterion");
  if (!(cap_hs > 0)) throw InputError("the limiting wave height's cap must be positive");
  LimitingWaveHeight out;
  Real hs = cap_hs;
  for (int k = 0; k < max_iterations; ++k) {
    const std::vector<ResponseMoments> m = moments(hs);
    ++out.evaluations;
    if (m.size() != criteria.size()) throw Error("limiting_wave_height: one set of moments per criterion expected");
    Real next = std::numeric_limits<Real>::infinity();
    int governing = -1;
    for (size_t c = 0; c < criteria.size(); ++c) {
      const Real h = criterion_limiting_hs(criteria[c], m[c], hs, g);
      if (h < next) next = h, governing = static_cast<int>(c);
    }
    if (next >= cap_hs && hs == cap_hs) {  // every criterion met at the cap
      out.hs = cap_hs;
      out.capped = true;
      return out;
    }
    next = std::min(next, cap_hs);
    if (std::abs(next - hs) <= tolerance * next) {
      out.hs = next;
      out.governing = next < cap_hs ? governing : -1;
      out.capped = next >= cap_hs;
      return out;
    }
    hs = next;
  }
  throw NumericalError("the limiting wave height did not settle in " + std::to_string(max_iterations) + " sea states");
}

namespace {

// The share of the Hs class [lo, hi] below the limit.
Real share_below(Real lo, Real hi, Real limit) { return std::clamp((limit - lo) / (hi - lo), 0.0, 1.0); }

void check_limits(const ScatterDiagram& sd, const std::vector<Real>& limits) {
  if (limits.size() != sd.period.size())
    throw InputError("operability: one limiting Hs per period class of the scatter diagram (" + std::to_string(sd.period.size()) + "), found " +
                     std::to_string(limits.size()));
}

}  // namespace

std::vector<Real> lost_occurrence_by_period(const ScatterDiagram& sd, const std::vector<Real>& limits) {
  check_limits(sd, limits);
  const std::vector<Real> edges = sd.hs_edges();
  std::vector<Real> lost(sd.period.size(), 0.0);
  for (int i = 0; i < sd.counts.rows(); ++i)
    for (int j = 0; j < sd.counts.cols(); ++j)
      lost[j] += sd.counts(i, j) * (1 - share_below(edges[i], edges[i + 1], limits[j])) / sd.total();
  return lost;
}

Real operability_fraction(const ScatterDiagram& sd, const std::vector<Real>& limits) {
  Real lost = 0;
  for (Real l : lost_occurrence_by_period(sd, limits)) lost += l;
  return 1 - lost;
}

namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) cells.push_back(trim(c));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// "A", or "A (L<=L1 m) to B (L>=L2 m)", at length L.
Real cell_value(const std::string& cell, Real length_m, const std::string& where) {
  char* end = nullptr;
  const Real v = std::strtod(cell.c_str(), &end);
  if (!cell.empty() && end == cell.c_str() + cell.size() && std::isfinite(v)) return v;
  double a = 0, l1 = 0, b = 0, l2 = 0;
  int used = -1;
  if (std::sscanf(cell.c_str(), "%lf (L<=%lf m) to %lf (L>=%lf m)%n", &a, &l1, &b, &l2, &used) == 4 && used == static_cast<int>(cell.size())) {
    if (!(l2 > l1)) throw InputError(where + ": the lengths of '" + cell + "' must increase");
    return a + (b - a) * std::clamp((length_m - l1) / (l2 - l1), 0.0, 1.0);
  }
  throw InputError(where + ": expected a number or 'A (L<=L1 m) to B (L>=L2 m)', found '" + cell + "'");
}

}  // namespace

CriteriaTable read_criteria_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read the criteria table", {file.string()});
  CriteriaTable t;
  t.file = file.string();
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const std::vector<std::string> cells = cells_of(line);
    if (!header) {
      if (cells.size() < 3 || cells[0] != "table" || cells[1] != "category")
        throw InputError("expected the header 'table,category,COLUMN,...', found '" + line + "'", {t.file, number});
      t.columns.assign(cells.begin() + 2, cells.end());
      header = true;
      continue;
    }
    if (cells.size() != t.columns.size() + 2)
      throw InputError("expected " + std::to_string(t.columns.size() + 2) + " cells, found " + std::to_string(cells.size()), {t.file, number});
    if (t.category.count(cells[1])) throw InputError("category '" + cells[1] + "' appears twice", {t.file, number});
    for (size_t k = 2; k < cells.size(); ++k)
      if (!cells[k].empty()) cell_value(cells[k], 100, t.file + ":" + std::to_string(number));  // its form checked here
    t.category[cells[1]].assign(cells.begin() + 2, cells.end());
  }
  if (!header || t.category.empty()) throw InputError("the criteria table has no header or no categories", {t.file});
  return t;
}

Real criteria_table_limit(const CriteriaTable& t, const std::string& category, const std::string& column, Real length_m, Real gravity) {
  const auto row = t.category.find(category);
  if (row == t.category.end()) {
    std::string known;
    for (const auto& [name, cells] : t.category) known += (known.empty() ? "'" : ", '") + name + "'";
    throw InputError(t.file + ": no category '" + category + "' (it has " + known + ")");
  }
  const auto col = std::find(t.columns.begin(), t.columns.end(), column);
  if (col == t.columns.end()) {
    std::string known;
    for (const std::string& c : t.columns) known += (known.empty() ? "'" : ", '") + c + "'";
    throw InputError(t.file + ": no column '" + column + "' (it has " + known + ")");
  }
  const std::string& cell = row->second[static_cast<size_t>(col - t.columns.begin())];
  if (cell.empty()) throw InputError(t.file + ": '" + category + "' has no " + column + " criterion");
  const Real v = cell_value(cell, length_m, t.file);
  auto ends_with = [&](const std::string& suffix) {
    return column.size() >= suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with("_rms_g")) return v * gravity;
  if (ends_with("_rms_deg")) return v * pi / 180;
  if (ends_with("_probability")) return v;
  throw InputError(t.file + ": column '" + column + "' is none of *_rms_g, *_rms_deg, *_probability (its unit unknown)");
}

}  // namespace seaload
