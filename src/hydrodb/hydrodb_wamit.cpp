// WAMIT's numeric output files (WAMIT User Manual, chapter 4 "Output files"): added mass and
// damping (.1), exciting forces (.3 from diffraction, else .2 from the Haskind relations) and the
// hydrostatic restoring (.hst), all non-dimensional with the length ULEN:
//   A_ij = Abar rho L^k, B_ij = Bbar rho L^k omega, C_ij = Cbar rho g L^k,
//   k = 3 (.1) / 2 (.hst) for i, j <= 3, one more for each index >= 4;
//   X_i = Xbar rho g A L^m, m = 2 for i <= 3, 3 for i >= 4.
// Periods in seconds; WAMIT's time factor is e^{+i omega t} and its wave heading the direction the
// waves travel, measured from +x, as ours. The .1 file's zero and infinite period rows (PER = 0 and
// PER < 0, the limits omega -> 0 and infinity) are skipped.
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/parse.hpp"
#include "seaload/hydrodb/hydrodb.hpp"

namespace fs = std::filesystem;

namespace seaload {

namespace {

// Rows of numbers, each with its line; InputError naming the file and line for non-numbers.
std::vector<std::pair<int, std::vector<Real>>> numeric_rows(const fs::path& file, size_t min_columns) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot open WAMIT file", {file.string()});
  std::vector<std::pair<int, std::vector<Real>>> rows;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream s(line);
    std::vector<Real> v;
    for (std::string token; s >> token;) {
      try {
        v.push_back(parse_real(token, "a number"));
      } catch (const InputError& e) {
        throw InputError(std::string("expected numbers, found '") + token + "'", {file.string(), n});
      }
    }
    if (v.empty()) continue;
    if (v.size() < min_columns)
      throw InputError("expected at least " + std::to_string(min_columns) + " numbers, found " + std::to_string(v.size()), {file.string(), n});
    rows.push_back({n, v});
  }
  if (rows.empty()) throw InputError("no data rows", {file.string()});
  return rows;
}

int mode_index(Real value, const fs::path& file, int line) {
  const int i = static_cast<int>(std::lround(value));
  if (i < 1 || std::abs(value - i) > 1e-9) throw InputError("a mode index must be a whole number >= 1, found " + std::to_string(value), {file.string(), line});
  return i - 1;
}

// L^(base + number of rotational indices).
Real length_power(Real L, int base, int i, int j = -1) { return std::pow(L, base + (i >= 3 && i < 6 ? 1 : 0) + (j >= 3 && j < 6 ? 1 : 0)); }

}  // namespace

HydroDatabase read_wamit(const fs::path& first_file, const WamitOptions& o) {
  if (!(o.length > 0)) throw InputError("the WAMIT length scale ULEN must be positive");
  fs::path stem = first_file;
  stem.replace_extension();
  HydroDatabase db;
  db.water.density = o.water.density;
  db.water.gravity = o.water.gravity;
  db.water.depth = o.water.depth;
  const Real rho = o.water.density, g = o.water.gravity, L = o.length;
  // .1: PER I J Abar Bbar.
  const fs::path f1 = fs::path(stem.string() + ".1");
  std::map<Real, std::map<std::pair<int, int>, std::pair<Real, Real>>> radiation;
  int modes = 0;
  for (const auto& [line, v] : numeric_rows(f1, 4)) {
    if (v[0] <= 0) continue;  // the omega -> 0 / infinity limits
    if (v.size() < 5) throw InputError("expected PER I J A B, found 4 numbers", {f1.string(), line});
    const int i = mode_index(v[1], f1, line), j = mode_index(v[2], f1, line);
    modes = std::max({modes, i + 1, j + 1});
    radiation[v[0]][{i, j}] = {v[3], v[4]};
  }
  if (radiation.empty()) throw InputError("no finite periods", {f1.string()});
  // .3 (diffraction) or .2 (Haskind): PER BETA I |X| phase Re Im.
  fs::path f3 = fs::path(stem.string() + ".3");
  if (!fs::exists(f3)) f3 = fs::path(stem.string() + ".2");
  std::map<Real, std::map<Real, std::map<int, Complex>>> exciting;
  std::set<Real> headings;
  for (const auto& [line, v] : numeric_rows(f3, 7)) {
    if (v[0] <= 0) continue;
    const int i = mode_index(v[2], f3, line);
    modes = std::max(modes, i + 1);
    exciting[v[0]][v[1]][i] = Complex(v[5], v[6]) * rho * g * std::pow(L, i >= 3 && i < 6 ? 3 : 2);
    headings.insert(v[1]);
  }
  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int k = 0; k < modes; ++k) db.dofs.push_back(k < 6 ? names[k] : "mode" + std::to_string(k + 1));
  for (Real b : headings) db.wave_direction.push_back(b * pi / 180);
  // Increasing omega = decreasing period.
  for (auto it = radiation.rbegin(); it != radiation.rend(); ++it) {
    const Real period = it->first, w = 2 * pi / period;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(modes, modes), b = Eigen::MatrixXd::Zero(modes, modes);
    for (const auto& [ij, ab] : it->second) {
      const Real scale = rho * length_power(L, 3, ij.first, ij.second);
      a(ij.first, ij.second) = ab.first * scale;
      b(ij.first, ij.second) = ab.second * scale * w;
    }
    const auto ex = exciting.find(period);
    if (ex == exciting.end())
      throw InputError("period " + std::to_string(period) + " s is in the .1 file but not in " + f3.filename().string(), {f3.string()});
    Eigen::MatrixXcd fd = Eigen::MatrixXcd::Zero(headings.size(), modes);
    size_t h = 0;
    for (Real beta : headings) {
      const auto at = ex->second.find(beta);
      if (at == ex->second.end())
        throw InputError("no exciting force at period " + std::to_string(period) + " s, heading " + std::to_string(beta) + " deg", {f3.string()});
      for (const auto& [i, x] : at->second) fd(h, i) = x;
      ++h;
    }
    db.omega.push_back(w);
    db.added_mass.push_back(a);
    db.radiation_damping.push_back(b);
    // WAMIT's .3 is the whole exciting force: kept as "diffraction" with a zero Froude-Krylov part.
    db.froude_krylov.push_back(Eigen::MatrixXcd::Zero(headings.size(), modes));
    db.diffraction.push_back(fd);
  }
  const fs::path hst = fs::path(stem.string() + ".hst");
  if (fs::exists(hst)) {
    db.hydrostatic_stiffness = Eigen::MatrixXd::Zero(modes, modes);
    for (const auto& [line, v] : numeric_rows(hst, 3)) {
      const int i = mode_index(v[0], hst, line), j = mode_index(v[1], hst, line);
      if (i >= modes || j >= modes) throw InputError("mode " + std::to_string(std::max(i, j) + 1) + " is not in the .1 file", {hst.string(), line});
      db.hydrostatic_stiffness(i, j) = v[2] * rho * g * length_power(L, 2, i, j);
    }
  }
  db.check(first_file.string());
  return db;
}

}  // namespace seaload
