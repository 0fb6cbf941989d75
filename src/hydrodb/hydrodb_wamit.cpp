// WAMIT's numeric output files (WAMIT User Manual, chapter 4 "Output files"): added mass and
// damping (.1), exciting forces (.3 from diffraction, else .2 from the Haskind relations) and the
// hydrostatic restoring (.hst), all non-dimensional with the length ULEN:
//   A_ij = Abar rho L^k, B_ij = Bbar rho L^k omega, C_ij = Cbar rho g L^k,
//   k = 3 (.1) / 2 (.hst) for i, j <= 3, one more for each index >= 4;
//   X_i = Xbar rho g A L^m, m = 2 for i <= 3, 3 for i >= 4.
// Periods in seconds; WAMIT's time factor is e^{+i omega t} and its wave heading the direction the
// waves travel, measured from +x, as ours. The .1 file's limit rows give the added mass at
// omega -> 0 (PER = -1) and omega -> infinity (PER = 0); HAMS writes its limits first with every
// first-column kind, omega -> 0 as 0 and infinity as -1 for wavenumbers and frequencies, as WAMIT
// (-1 and 0) for periods and wavelengths (HAMS's CalWaveProperts).
#include <cmath>
#include <functional>
#include <iomanip>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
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
    // WAMIT's header line ("WAMIT Numeric Output -- Filename ...", "WAMIT -- Force Output File ...").
    if (n == 1 && line.find("WAMIT") != std::string::npos) continue;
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

enum class Limit { zero_frequency, infinite_frequency };

// Which limit a first-column value <= 0 of a limit row stands for.
Limit limit_of(Real value, FrequencyColumn column, const fs::path& file, int line) {
  const bool period_like = column == FrequencyColumn::period || column == FrequencyColumn::wavelength;
  if (value == -1) return period_like ? Limit::zero_frequency : Limit::infinite_frequency;
  if (value == 0) return period_like ? Limit::infinite_frequency : Limit::zero_frequency;
  throw InputError("a limit row's first column is -1 or 0, found " + std::to_string(value), {file.string(), line});
}

// L^(base + number of rotational indices).
Real length_power(Real L, int base, int i, int j = -1) { return std::pow(L, base + (i >= 3 && i < 6 ? 1 : 0) + (j >= 3 && j < 6 ? 1 : 0)); }

// The number after `key` on a line of the log, if any ("Gravity:     9.81000").
std::optional<Real> number_after(const std::string& line, const std::string& key) {
  const size_t at = line.find(key);
  if (at == std::string::npos) return std::nullopt;
  std::istringstream s(line.substr(at + key.size()));
  Real v;
  if (s >> v) return v;
  return std::nullopt;
}

// The three numbers after `key` on a line of the log, if any (the whole line for an empty key).
std::optional<Vec3> three_numbers_after(const std::string& line, const std::string& key) {
  const size_t at = line.find(key);
  if (at == std::string::npos) return std::nullopt;
  std::istringstream s(line.substr(at + key.size()));
  Vec3 v;
  if (s >> v.x() >> v.y() >> v.z()) return v;
  return std::nullopt;
}

// HAMS's ControlFile.in beside its WAMIT-format files.
void read_hams_control(const fs::path& control, WamitRunSettings& out) {
  std::ifstream in(control);
  for (std::string line; std::getline(in, line) && line.find("End HAMS Control file") == std::string::npos;) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    std::string value;
    s >> value;
    for (char& c : value)
      if (c == 'D' || c == 'd') c = 'e';  // Fortran exponents
    auto number = [&] { return parse_real(value, control.string() + ": " + key); };
    if (key == "Waterdepth") {
      const Real h = number();
      out.depth = h <= 0 ? std::numeric_limits<Real>::infinity() : h;  // -1: infinite
    } else if (key == "Output_frequency_type") {
      const int type = static_cast<int>(number());
      const FrequencyColumn kinds[5] = {FrequencyColumn::deep_water_wavenumber, FrequencyColumn::wavenumber, FrequencyColumn::omega,
                                        FrequencyColumn::period, FrequencyColumn::wavelength};
      if (type < 1 || type > 5) throw InputError("Output_frequency_type must be 1 to 5, found " + value, {control.string()});
      out.frequency_column = kinds[type - 1];
    } else if (key == "Reference_body_length") {
      out.length = number();
    } else if (key == "Reference_body_center") {
      Real y, z;
      s >> y >> z;
      out.origin = Vec3(number(), y, z);
    }
  }
}

// omega of a first-column value.
Real frequency_of(Real v, FrequencyColumn kind, const WaterProperties& water) {
  const Real g = water.gravity, h = water.depth;
  switch (kind) {
    case FrequencyColumn::period: return 2 * pi / v;
    case FrequencyColumn::omega: return v;
    case FrequencyColumn::deep_water_wavenumber: return std::sqrt(g * v);
    case FrequencyColumn::wavenumber: return std::sqrt(g * v * (std::isfinite(h) ? std::tanh(v * h) : 1.0));
    case FrequencyColumn::wavelength: {
      const Real k = 2 * pi / v;
      return std::sqrt(g * k * (std::isfinite(h) ? std::tanh(k * h) : 1.0));
    }
  }
  return v;
}

}  // namespace

WamitRunSettings read_wamit_run_settings(const fs::path& numeric_file) {
  WamitRunSettings out;
  fs::path log = numeric_file;
  log.replace_extension(".out");
  const fs::path control = numeric_file.parent_path() / "ControlFile.in";
  if (fs::exists(control)) read_hams_control(control, out);
  if (!fs::exists(log)) return out;
  std::ifstream in(log);
  out.bodies = 0;
  for (std::string line; std::getline(in, line);) {
    if (auto g = number_after(line, "Gravity:")) out.gravity = g;
    if (auto l = number_after(line, "Length scale:")) out.length = l;
    if (line.find("Water depth:") != std::string::npos)
      out.depth = line.find("infinite") != std::string::npos ? std::numeric_limits<Real>::infinity() : number_after(line, "Water depth:").value_or(0);
    if (line.find("XBODY =") != std::string::npos) {
      ++out.bodies;
      out.origin = Vec3(*number_after(line, "XBODY ="), *number_after(line, "YBODY ="), *number_after(line, "ZBODY ="));
    }
    // "Volumes (VOLX,VOLY,VOLZ):  ...", "Center of Gravity  (Xg,Yg,Zg):  ...", "Radii of
    // gyration:" and its matrix's rows on that line and the next two.
    if (auto v = three_numbers_after(line, "(VOLX,VOLY,VOLZ):")) out.volume = v->z();
    if (auto c = three_numbers_after(line, "(Xg,Yg,Zg):")) out.centre_of_gravity = c;
    if (auto r0 = three_numbers_after(line, "Radii of gyration:")) {
      Mat3 r;
      r.row(0) = r0->transpose();
      for (int k = 1; k < 3; ++k) {
        std::string next;
        std::getline(in, next);
        const auto row = three_numbers_after(next, "");
        if (!row) throw InputError("the radii of gyration's row " + std::to_string(k + 1) + " is not three numbers", {log.string()});
        r.row(k) = row->transpose();
      }
      out.radii_of_gyration = r;
    }
  }
  out.bodies = std::max(out.bodies, 1);
  return out;
}

HydroDatabase read_wamit(const fs::path& first_file, const WamitOptions& o) {
  if (!(o.length > 0)) throw InputError("the WAMIT length scale ULEN must be positive");
  fs::path stem = first_file;
  stem.replace_extension();
  HydroDatabase db;
  db.water = o.water;
  db.source = "read from " + first_file.filename().string() + " (WAMIT-format output)";
  db.froude_krylov_known = false;
  const Real rho = o.water.density, g = o.water.gravity, L = o.length;
  // .1: PER I J Abar Bbar.
  const fs::path f1 = fs::path(stem.string() + ".1");
  std::map<Real, std::map<std::pair<int, int>, std::pair<Real, Real>>> radiation;
  std::map<Limit, std::map<std::pair<int, int>, Real>> limits;
  int modes = 0;
  for (const auto& [line, v] : numeric_rows(f1, 4)) {
    if (v[0] <= 0) {  // the omega -> 0 / infinity limits: PER I J A
      const int i = mode_index(v[1], f1, line), j = mode_index(v[2], f1, line);
      modes = std::max({modes, i + 1, j + 1});
      limits[limit_of(v[0], o.frequency_column, f1, line)][{i, j}] = v[3];
      continue;
    }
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
  const WamitRunSettings run = read_wamit_run_settings(first_file);
  if (run.volume && run.centre_of_gravity && run.radii_of_gyration && modes >= 6) {
    // About the body's origin (the modes' reference): M = [m I, -m [c]x; m [c]x, I_r].
    const Real m = rho * *run.volume * L * L * L;
    const Vec3 c = *run.centre_of_gravity * L;
    const Mat3 r = *run.radii_of_gyration * L;
    Mat3 cross;
    cross << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
    db.inertia_matrix = Eigen::MatrixXd::Zero(modes, modes);
    db.inertia_matrix.topLeftCorner<3, 3>() = m * Mat3::Identity();
    db.inertia_matrix.block<3, 3>(0, 3) = -m * cross;
    db.inertia_matrix.block<3, 3>(3, 0) = m * cross;
    db.inertia_matrix.block<3, 3>(3, 3) = m * r.cwiseProduct(r.cwiseAbs());
  }
  if (run.bodies > 1)
    throw InputError(std::to_string(run.bodies) + " bodies in the run (its .out log); seaload's equations of motion are for one body",
                     {first_file.string()});
  fs::path log = first_file;
  log.replace_extension(".out");
  if (modes > 6 && L != 1)
    throw InputError("generalised modes with ULEN " + std::to_string(L) + " != 1: their scaling depends on how the modes are defined; "
                     "run WAMIT with ULEN = 1", {first_file.string()});
  if (modes > 6 && !fs::exists(log))
    throw InputError(std::to_string(modes) + " modes: several bodies or generalised modes? Put the run's .out log beside it (it tells which)",
                     {first_file.string()});
  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int k = 0; k < modes; ++k) db.dofs.push_back(k < 6 ? names[k] : "mode" + std::to_string(k + 1));
  for (Real b : headings) db.wave_direction.push_back(b * pi / 180);
  // In increasing omega.
  std::vector<std::pair<Real, Real>> by_omega;  // (omega, first-column value)
  for (const auto& entry : radiation) by_omega.push_back({frequency_of(entry.first, o.frequency_column, o.water), entry.first});
  std::sort(by_omega.begin(), by_omega.end());
  for (const auto& [w, period] : by_omega) {
    const auto it = radiation.find(period);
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
    // WAMIT's .3 is the whole exciting force: held as "diffraction" (froude_krylov_known false).
    db.froude_krylov.push_back(Eigen::MatrixXcd::Zero(headings.size(), modes));
    db.diffraction.push_back(fd);
  }
  for (const auto& [limit, entries] : limits) {
    Eigen::MatrixXd& a = limit == Limit::zero_frequency ? db.zero_frequency_added_mass : db.infinite_frequency_added_mass;
    a = Eigen::MatrixXd::Zero(modes, modes);
    for (const auto& [ij, value] : entries) a(ij.first, ij.second) = value * rho * length_power(L, 3, ij.first, ij.second);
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

namespace seaload {

void write_wamit(const fs::path& stem, const HydroDatabase& db, Real L) {
  db.check(stem.string());
  if (db.dofs.size() > 6 && L != 1) throw InputError("WAMIT files of generalised modes are written with ULEN = 1 only");
  const Real rho = db.water.density, g = db.water.gravity;
  const size_t D = db.dofs.size();
  auto header = [&](std::ostream& os, const std::string& ext) {
    os << " WAMIT Numeric Output -- Filename  " << stem.filename().string() << ext << "   written by seaload (" << db.source << ")\n";
  };
  auto file = [&](const std::string& ext, const std::function<void(std::ostream&)>& body) {
    write_file_atomically(stem.string() + ext, [&](std::ostream& os) {
      header(os, ext);
      os << std::setprecision(16) << std::scientific;
      body(os);
    });
  };
  // The limits first (PER = -1: omega -> 0, PER = 0: omega -> infinity), then rows by decreasing
  // period (increasing omega), as WAMIT writes them.
  file(".1", [&](std::ostream& os) {
    for (const auto& [period, a] : {std::pair{-1.0, &db.zero_frequency_added_mass}, std::pair{0.0, &db.infinite_frequency_added_mass}})
      if (a->size())
        for (size_t i = 0; i < D; ++i)
          for (size_t j = 0; j < D; ++j)
            os << period << " " << i + 1 << " " << j + 1 << " " << (*a)(i, j) / (rho * length_power(L, 3, static_cast<int>(i), static_cast<int>(j))) << "\n";
    for (size_t f = 0; f < db.omega.size(); ++f)
      for (size_t i = 0; i < D; ++i)
        for (size_t j = 0; j < D; ++j) {
          const Real scale = rho * length_power(L, 3, static_cast<int>(i), static_cast<int>(j));
          os << 2 * pi / db.omega[f] << " " << i + 1 << " " << j + 1 << " " << db.added_mass[f](i, j) / scale << " "
             << db.radiation_damping[f](i, j) / (scale * db.omega[f]) << "\n";
        }
  });
  file(".3", [&](std::ostream& os) {
    for (size_t f = 0; f < db.omega.size(); ++f)
      for (size_t h = 0; h < db.wave_direction.size(); ++h)
        for (size_t i = 0; i < D; ++i) {
          const Complex x = db.excitation(f)(static_cast<Eigen::Index>(h), static_cast<Eigen::Index>(i)) /
                            (rho * g * std::pow(L, i >= 3 && i < 6 ? 3 : 2));
          os << 2 * pi / db.omega[f] << " " << db.wave_direction[h] * 180 / pi << " " << i + 1 << " " << std::abs(x) << " "
             << std::arg(x) * 180 / pi << " " << x.real() << " " << x.imag() << "\n";
        }
  });
  if (db.hydrostatic_stiffness.size())
    file(".hst", [&](std::ostream& os) {
      for (size_t i = 0; i < D; ++i)
        for (size_t j = 0; j < D; ++j)
          os << i + 1 << " " << j + 1 << " " << db.hydrostatic_stiffness(i, j) / (rho * g * length_power(L, 2, static_cast<int>(i), static_cast<int>(j))) << "\n";
    });
}

}  // namespace seaload
