#include "seaload/environment/scatter.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "seaload/core/errors.hpp"

namespace seaload {

const char* period_name(PeriodKind kind) {
  switch (kind) {
    case PeriodKind::peak: return "Tp";
    case PeriodKind::mean: return "T1";
    default: return "Tz";
  }
}

std::vector<Real> ScatterDiagram::hs_marginal() const {
  std::vector<Real> p;
  for (int i = 0; i < counts.rows(); ++i) p.push_back(counts.row(i).sum() / total());
  return p;
}

std::vector<Real> ScatterDiagram::period_marginal() const {
  std::vector<Real> p;
  for (int j = 0; j < counts.cols(); ++j) p.push_back(counts.col(j).sum() / total());
  return p;
}

Real ScatterDiagram::mean_period() const {
  const auto p = period_marginal();
  Real m = 0;
  for (size_t j = 0; j < p.size(); ++j) m += p[j] * period[j];
  return m;
}

Real ScatterDiagram::cycle_mean_period() const {
  const auto p = period_marginal();
  Real rate = 0;
  for (size_t j = 0; j < p.size(); ++j) rate += p[j] / period[j];
  return 1 / rate;
}

static std::vector<Real> edges_of(const std::vector<Real>& mid) {
  std::vector<Real> e;
  if (mid.size() == 1) return {mid[0] * 0.5, mid[0] * 1.5};
  e.push_back(std::max(0.0, mid[0] - 0.5 * (mid[1] - mid[0])));
  for (size_t i = 0; i + 1 < mid.size(); ++i) e.push_back(0.5 * (mid[i] + mid[i + 1]));
  e.push_back(mid.back() + 0.5 * (mid.back() - mid[mid.size() - 2]));
  return e;
}
std::vector<Real> ScatterDiagram::hs_edges() const { return edges_of(hs); }
std::vector<Real> ScatterDiagram::period_edges() const { return edges_of(period); }

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

Real number(const std::string& cell, const SourceLocation& where, const std::string& what) {
  std::string t = cell;
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.erase(0, 1);
  char* end = nullptr;
  const Real v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0' || !std::isfinite(v)) throw InputError(what + " is not a number: '" + cell + "'", where);
  return v;
}

}  // namespace

ScatterDiagram read_scatter_diagram(const std::filesystem::path& path) {
  const std::string src = path.string();
  std::ifstream in(path);
  if (!in) throw InputError("cannot open scatter diagram" + std::string(std::filesystem::exists(path) ? "" : ": no such file"), {src});
  ScatterDiagram d;
  d.file = src;
  std::string line;
  int line_no = 0;
  bool header = false;
  std::vector<std::vector<Real>> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const SourceLocation at{src, line_no, 0};
    if (line[0] == '#') {
      const std::string body = line.substr(1);
      auto value_of = [&](const std::string& key) -> std::string {
        const auto p = body.find(key + ":");
        if (p == std::string::npos || body.substr(0, p).find_first_not_of(' ') != std::string::npos) return "";
        std::string v = body.substr(p + key.size() + 1);
        return v.substr(std::min(v.find_first_not_of(' '), v.size()));
      };
      if (const std::string v = value_of("source"); !v.empty()) d.source = v;
      if (const std::string v = value_of("duration_hours"); !v.empty()) {
        d.duration_hours = number(v, at, "duration_hours");
        if (!(d.duration_hours > 0)) throw InputError("duration_hours must be positive", at);
      }
      continue;
    }
    const auto cells = split_csv(line);
    if (!header) {
      const std::string h = cells[0];
      if (h == "Hs_m\\Tz_s") d.period_kind = PeriodKind::zero_crossing;
      else if (h == "Hs_m\\Tp_s") d.period_kind = PeriodKind::peak;
      else if (h == "Hs_m\\T1_s") d.period_kind = PeriodKind::mean;
      else throw InputError("expected the header 'Hs_m\\Tz_s,...' (or Tp_s, T1_s), found '" + h + "'", at);
      for (size_t j = 1; j < cells.size(); ++j) {
        const Real t = number(cells[j], at, "period class " + std::to_string(j));
        if (!(t > 0)) throw InputError("period class mid-points must be positive, found " + cells[j], at);
        if (!d.period.empty() && !(t > d.period.back())) throw InputError("period classes must increase", at);
        d.period.push_back(t);
      }
      if (d.period.empty()) throw InputError("the header names no period classes", at);
      header = true;
      continue;
    }
    if (cells.size() != d.period.size() + 1)
      throw InputError("row has " + std::to_string(cells.size() - 1) + " counts, the header has " +
                           std::to_string(d.period.size()) + " period classes",
                       at);
    const Real h = number(cells[0], at, "Hs class");
    if (!(h > 0)) throw InputError("Hs class mid-points must be positive, found " + cells[0], at);
    if (!d.hs.empty() && !(h > d.hs.back())) throw InputError("Hs classes must increase", at);
    d.hs.push_back(h);
    std::vector<Real> row;
    for (size_t j = 1; j < cells.size(); ++j) {
      const Real c = number(cells[j], at, "count (Hs " + cells[0] + ", period class " + std::to_string(j) + ")");
      if (c < 0) throw InputError("negative count " + cells[j] + " (Hs " + cells[0] + ", period class " + std::to_string(j) + ")", at);
      row.push_back(c);
    }
    rows.push_back(row);
  }
  if (!header) throw InputError("no header line 'Hs_m\\Tz_s,...' found", {src});
  if (rows.empty()) throw InputError("no Hs rows after the header", {src});
  d.counts.resize(static_cast<int>(rows.size()), static_cast<int>(d.period.size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j) d.counts(static_cast<int>(i), static_cast<int>(j)) = rows[i][j];
  if (!(d.total() > 0)) throw InputError("all counts are zero", {src});
  return d;
}

}  // namespace seaload
