// NetCDF-4 files of the hydrodynamic database, in the layout of Capytaine's datasets
// (capytaine.io.xarray: complex values split along a "complex" dimension with labels re, im).
#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "seaload/core/progress.hpp"

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/hydrodb/hydrodb.hpp"

namespace fs = std::filesystem;

namespace seaload {

void HydroDatabase::check(const std::string& source) const {
  const size_t F = omega.size(), H = wave_direction.size(), D = dofs.size();
  auto fail = [&](const std::string& what) { throw InputError(source + ": " + what); };
  if (added_mass.size() != F || radiation_damping.size() != F) fail("added_mass / radiation_damping: one matrix per frequency expected");
  if (froude_krylov.size() != F || diffraction.size() != F) fail("Froude_Krylov / diffraction forces: one table per frequency expected");
  for (size_t f = 0; f < F; ++f) {
    if (!(omega[f] > 0)) fail("frequencies must be positive");
    if (f > 0 && !(omega[f] > omega[f - 1])) fail("frequencies must increase");
    if (added_mass[f].rows() != static_cast<long>(D) || added_mass[f].cols() != static_cast<long>(D) ||
        radiation_damping[f].rows() != static_cast<long>(D) || radiation_damping[f].cols() != static_cast<long>(D))
      fail("added_mass / radiation_damping: " + std::to_string(D) + " x " + std::to_string(D) + " expected");
    if (froude_krylov[f].rows() != static_cast<long>(H) || froude_krylov[f].cols() != static_cast<long>(D) ||
        diffraction[f].rows() != static_cast<long>(H) || diffraction[f].cols() != static_cast<long>(D))
      fail("forces: wave directions x dofs expected");
  }
  for (const auto* m : {&hydrostatic_stiffness, &inertia_matrix, &zero_frequency_added_mass, &infinite_frequency_added_mass})
    if (m->size() && (m->rows() != static_cast<long>(D) || m->cols() != static_cast<long>(D)))
      fail("hydrostatic_stiffness / inertia_matrix / limit added masses: " + std::to_string(D) + " x " + std::to_string(D) + " expected, found " +
           std::to_string(m->rows()) + " x " + std::to_string(m->cols()));
  if (panels.empty()) return;
  const size_t P = panels.area.size();
  if (panels.centroid.size() != P || panels.normal.size() != P || panels.second_moment.size() != P)
    fail("panel data: centroid, normal, area and second moment of every panel expected");
  if (panels.radiation.size() != F || panels.incident.size() != F || panels.diffraction.size() != F ||
      panels.incident_moment.size() != F)
    fail("panel potentials: one table per frequency expected");
  for (size_t f = 0; f < F; ++f)
    if (panels.radiation[f].rows() != static_cast<long>(P) || panels.radiation[f].cols() != static_cast<long>(D) ||
        panels.incident[f].rows() != static_cast<long>(P) || panels.incident[f].cols() != static_cast<long>(H) ||
        panels.diffraction[f].rows() != static_cast<long>(P) || panels.diffraction[f].cols() != static_cast<long>(H) ||
        panels.incident_moment[f].rows() != static_cast<long>(P) || panels.incident_moment[f].cols() != static_cast<long>(3 * H))
      fail("panel potentials: panels x dofs and panels x wave directions expected");
}

namespace {

// Throws with the file and the netCDF message when a call fails.
struct Checked {
  std::string file;
  void operator()(int status, const std::string& what) const {
    if (status != NC_NOERR) throw InputError(file + ": " + what + ": " + nc_strerror(status));
  }
};

// Closes the file (and removes a half-written temporary) on every path out.
struct OpenFile {
  int id = -1;
  fs::path remove_on_failure;
  bool done = false;
  // Creates the temporary file `path`.tmp-PID to write.
  void create(const fs::path& path, const Checked& ok) {
    remove_on_failure = path.string() + ".tmp-" + std::to_string(::getpid());
    ok(nc_create(remove_on_failure.c_str(), NC_NETCDF4 | NC_CLOBBER, &id), "cannot create");
  }
  // Closes the temporary and renames it to `path`.
  void commit(const fs::path& path, const Checked& ok) {
    ok(nc_close(id), "close");
    id = -1;
    std::error_code ec;
    fs::rename(remove_on_failure, path, ec);
    if (ec) throw InputError(path.string() + ": cannot write: " + ec.message());
    done = true;
  }
  ~OpenFile() {
    if (id >= 0) nc_close(id);
    if (!done && !remove_on_failure.empty()) {
      std::error_code ec;
      fs::remove(remove_on_failure, ec);
    }
  }
};

}  // namespace

HydroDatabase with_wave_directions(const HydroDatabase& db, const std::vector<Real>& directions) {
  std::vector<size_t> order;
  for (Real d : directions) {
    const auto at = std::find_if(db.wave_direction.begin(), db.wave_direction.end(), [&](Real x) { return std::abs(x - d) < 1e-9; });
    if (at == db.wave_direction.end())
      throw InputError("the database has no wave direction " + std::to_string(d * 180 / pi) + " deg");
    order.push_back(static_cast<size_t>(at - db.wave_direction.begin()));
  }
  HydroDatabase out = db;
  out.wave_direction.resize(order.size());
  for (size_t f = 0; f < db.omega.size(); ++f) {
    out.froude_krylov[f].resize(static_cast<Eigen::Index>(order.size()), db.froude_krylov[f].cols());
    out.diffraction[f].resize(static_cast<Eigen::Index>(order.size()), db.diffraction[f].cols());
    if (db.panels.empty()) continue;
    const auto P = db.panels.incident[f].rows(), n = static_cast<Eigen::Index>(order.size());
    out.panels.incident[f].resize(P, n);
    out.panels.diffraction[f].resize(P, n);
    out.panels.incident_moment[f].resize(P, 3 * n);
  }
  for (size_t h = 0; h < order.size(); ++h) {
    const auto from = static_cast<Eigen::Index>(order[h]), to = static_cast<Eigen::Index>(h);
    out.wave_direction[h] = db.wave_direction[order[h]];
    for (size_t f = 0; f < db.omega.size(); ++f) {
      out.froude_krylov[f].row(to) = db.froude_krylov[f].row(from);
      out.diffraction[f].row(to) = db.diffraction[f].row(from);
      if (db.panels.empty()) continue;
      out.panels.incident[f].col(to) = db.panels.incident[f].col(from);
      out.panels.diffraction[f].col(to) = db.panels.diffraction[f].col(from);
      out.panels.incident_moment[f].middleCols<3>(3 * to) = db.panels.incident_moment[f].middleCols<3>(3 * from);
    }
  }
  return out;
}

void write_hydrodb_netcdf(const fs::path& path, const HydroDatabase& given) {
  given.check(path.string());
  // Wave directions increasing, as Capytaine's readers expect them.
  std::vector<Real> increasing = given.wave_direction;
  std::sort(increasing.begin(), increasing.end());
  const HydroDatabase db = with_wave_directions(given, increasing);
  Checked ok{path.string()};
  OpenFile file;
  file.create(path, ok);
  const int nc = file.id;
  const size_t F = db.omega.size(), H = db.wave_direction.size(), D = db.dofs.size();
  int d_omega, d_dir, d_rad, d_inf, d_complex;
  ok(nc_def_dim(nc, "omega", F, &d_omega), "omega");
  ok(nc_def_dim(nc, "wave_direction", H, &d_dir), "wave_direction");
  ok(nc_def_dim(nc, "radiating_dof", D, &d_rad), "radiating_dof");
  ok(nc_def_dim(nc, "influenced_dof", D, &d_inf), "influenced_dof");
  ok(nc_def_dim(nc, "complex", 2, &d_complex), "complex");
  auto text_attribute = [&](int var, const char* name, const std::string& value) {
    ok(nc_put_att_text(nc, var, name, value.size(), value.c_str()), name);
  };
  auto define = [&](const char* name, nc_type type, std::vector<int> dims, const char* units) {
    int v;
    ok(nc_def_var(nc, name, type, static_cast<int>(dims.size()), dims.data(), &v), name);
    if (units) text_attribute(v, "units", units);
    return v;
  };
  const int v_omega = define("omega", NC_DOUBLE, {d_omega}, "rad/s");
  const int v_freq = define("freq", NC_DOUBLE, {d_omega}, "Hz");
  const int v_period = define("period", NC_DOUBLE, {d_omega}, "s");
  const int v_wavenumber = define("wavenumber", NC_DOUBLE, {d_omega}, "rad/m");
  const int v_wavelength = define("wavelength", NC_DOUBLE, {d_omega}, "m");
  // Capytaine's scalar coordinates.
  const int v_rho = define("rho", NC_DOUBLE, {}, "kg/m3"), v_g = define("g", NC_DOUBLE, {}, "m/s2"),
            v_depth = define("water_depth", NC_DOUBLE, {}, "m"), v_speed = define("forward_speed", NC_DOUBLE, {}, "m/s"),
            v_body = define("body_name", NC_STRING, {}, nullptr);
  const int v_dir = define("wave_direction", NC_DOUBLE, {d_dir}, "rad");
  const int v_rad = define("radiating_dof", NC_STRING, {d_rad}, nullptr);
  const int v_inf = define("influenced_dof", NC_STRING, {d_inf}, nullptr);
  const int v_complex = define("complex", NC_STRING, {d_complex}, nullptr);
  const int v_a = define("added_mass", NC_DOUBLE, {d_omega, d_rad, d_inf}, nullptr);
  const int v_b = define("radiation_damping", NC_DOUBLE, {d_omega, d_rad, d_inf}, nullptr);
  // Only the total when the parts are not known (a WAMIT .3 file's exciting force).
  const int v_fk = db.froude_krylov_known ? define("Froude_Krylov_force", NC_DOUBLE, {d_complex, d_omega, d_dir, d_inf}, "N/m") : -1;
  const int v_fd = db.froude_krylov_known ? define("diffraction_force", NC_DOUBLE, {d_complex, d_omega, d_dir, d_inf}, "N/m") : -1;
  const int v_fx = define("excitation_force", NC_DOUBLE, {d_complex, d_omega, d_dir, d_inf}, "N/m");
  // As Capytaine marks them, so that xarray makes these coordinates of the data variables.
  const std::string along_omega = "body_name forward_speed freq g period rho water_depth wavelength wavenumber";
  for (int v : {v_a, v_b, v_fk, v_fd, v_fx}) text_attribute(v, "coordinates", along_omega);
  const bool stiffness = db.hydrostatic_stiffness.size() > 0, inertia = db.inertia_matrix.size() > 0;
  const int v_c = stiffness ? define("hydrostatic_stiffness", NC_DOUBLE, {d_inf, d_rad}, nullptr) : -1;
  const int v_m = inertia ? define("inertia_matrix", NC_DOUBLE, {d_inf, d_rad}, nullptr) : -1;
  // The limit added masses, when a file gave them (seaload's names: Capytaine keeps its limits as
  // omega = 0 and inf along omega).
  const bool has_zero = db.zero_frequency_added_mass.size() > 0, has_infinite = db.infinite_frequency_added_mass.size() > 0;
  const int v_a0 = has_zero ? define("zero_frequency_added_mass", NC_DOUBLE, {d_inf, d_rad}, nullptr) : -1;
  const int v_ainf = has_infinite ? define("infinite_frequency_added_mass", NC_DOUBLE, {d_inf, d_rad}, nullptr) : -1;
  const PanelPotentials& pp = db.panels;
  const size_t P = pp.area.size();
  int v_pc = -1, v_pn = -1, v_pa = -1, v_ps = -1, v_pr = -1, v_pi = -1, v_pd = -1, v_pm = -1;
  if (!pp.empty()) {
    int d_panel, d_xyz;
    ok(nc_def_dim(nc, "panel", P, &d_panel), "panel");
    ok(nc_def_dim(nc, "xyz", 3, &d_xyz), "xyz");
    v_pc = define("panel_centroid", NC_DOUBLE, {d_panel, d_xyz}, "m");
    v_pn = define("panel_normal", NC_DOUBLE, {d_panel, d_xyz}, nullptr);
    v_pa = define("panel_area", NC_DOUBLE, {d_panel}, "m2");
    v_ps = define("panel_second_moment", NC_DOUBLE, {d_panel, d_xyz, d_xyz}, "m4");
    v_pr = define("radiation_potential", NC_DOUBLE, {d_complex, d_omega, d_rad, d_panel}, "m2/s per unit velocity");
    v_pi = define("incident_potential", NC_DOUBLE, {d_complex, d_omega, d_dir, d_panel}, "m2/s per m");
    v_pd = define("diffraction_potential", NC_DOUBLE, {d_complex, d_omega, d_dir, d_panel}, "m2/s per m");
    v_pm = define("incident_moment", NC_DOUBLE, {d_complex, d_omega, d_dir, d_panel, d_xyz}, "m5/s per m");
  }
  if (db.rotation_center_stated)
    ok(nc_put_att_double(nc, NC_GLOBAL, "rotation_center", NC_DOUBLE, 3, db.rotation_center.data()), "rotation_center");
  text_attribute(NC_GLOBAL, "time_convention", "exp(-i omega t)");
  text_attribute(NC_GLOBAL, "seaload_time_convention",
                 "seaload computes with exp(+i omega t); the complex values here are conjugated to Capytaine's exp(-i omega t)");
  text_attribute(NC_GLOBAL, "source", db.source);
  ok(nc_enddef(nc), "enddef");

  std::vector<double> freq, period, wavenumbers, wavelength;
  for (Real w : db.omega) {
    freq.push_back(w / (2 * pi));
    period.push_back(2 * pi / w);
    wavenumbers.push_back(wavenumber(w, db.water.gravity, db.water.depth));
    wavelength.push_back(2 * pi / wavenumbers.back());
  }
  ok(nc_put_var_double(nc, v_omega, db.omega.data()), "omega");
  ok(nc_put_var_double(nc, v_freq, freq.data()), "freq");
  ok(nc_put_var_double(nc, v_period, period.data()), "period");
  ok(nc_put_var_double(nc, v_wavenumber, wavenumbers.data()), "wavenumber");
  ok(nc_put_var_double(nc, v_wavelength, wavelength.data()), "wavelength");
  const double zero = 0;
  ok(nc_put_var_double(nc, v_rho, &db.water.density), "rho");
  ok(nc_put_var_double(nc, v_g, &db.water.gravity), "g");
  ok(nc_put_var_double(nc, v_depth, &db.water.depth), "water_depth");
  ok(nc_put_var_double(nc, v_speed, &zero), "forward_speed");
  const char* body = "body";
  ok(nc_put_var_string(nc, v_body, &body), "body_name");
  ok(nc_put_var_double(nc, v_dir, db.wave_direction.data()), "wave_direction");
  std::vector<std::string> capytaine_names;
  for (const std::string& s : db.dofs) capytaine_names.push_back(capytaine_dof_name(s));
  std::vector<const char*> names;
  for (const std::string& s : capytaine_names) names.push_back(s.c_str());
  ok(nc_put_var_string(nc, v_rad, names.data()), "radiating_dof");
  ok(nc_put_var_string(nc, v_inf, names.data()), "influenced_dof");
  const char* parts[2] = {"re", "im"};
  ok(nc_put_var_string(nc, v_complex, parts), "complex");
  // (omega, radiating j, influenced k) = matrix(k, j).
  std::vector<double> a, b;
  for (size_t f = 0; f < F; ++f)
    for (size_t j = 0; j < D; ++j)
      for (size_t k = 0; k < D; ++k) {
        a.push_back(db.added_mass[f](k, j));
        b.push_back(db.radiation_damping[f](k, j));
      }
  ok(nc_put_var_double(nc, v_a, a.data()), "added_mass");
  ok(nc_put_var_double(nc, v_b, b.data()), "radiation_damping");
  auto put_forces = [&](int var, auto&& value) {
    std::vector<double> v;
    for (int part = 0; part < 2; ++part)
      for (size_t f = 0; f < F; ++f)
        for (size_t h = 0; h < H; ++h)
          for (size_t k = 0; k < D; ++k) {
            const Complex c = std::conj(value(f)(h, k));  // exp(-i omega t)
            v.push_back(part == 0 ? c.real() : c.imag());
          }
    ok(nc_put_var_double(nc, var, v.data()), "forces");
  };
  if (db.froude_krylov_known) {
    put_forces(v_fk, [&](size_t f) { return db.froude_krylov[f]; });
    put_forces(v_fd, [&](size_t f) { return db.diffraction[f]; });
  }
  put_forces(v_fx, [&](size_t f) { return db.excitation(f); });
  // (influenced k, radiating j) = matrix(k, j): row-major.
  auto put_matrix = [&](int var, const Eigen::MatrixXd& m) {
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
    ok(nc_put_var_double(nc, var, r.data()), "matrix");
  };
  if (stiffness) put_matrix(v_c, db.hydrostatic_stiffness);
  if (inertia) put_matrix(v_m, db.inertia_matrix);
  if (has_zero) put_matrix(v_a0, db.zero_frequency_added_mass);
  if (has_infinite) put_matrix(v_ainf, db.infinite_frequency_added_mass);
  if (!pp.empty()) {
    std::vector<double> c, n, sm;
    for (size_t i = 0; i < P; ++i)
      for (int a = 0; a < 3; ++a) {
        c.push_back(pp.centroid[i][a]);
        n.push_back(pp.normal[i][a]);
        for (int b = 0; b < 3; ++b) sm.push_back(pp.second_moment[i](a, b));
      }
    ok(nc_put_var_double(nc, v_pc, c.data()), "panel_centroid");
    ok(nc_put_var_double(nc, v_pn, n.data()), "panel_normal");
    ok(nc_put_var_double(nc, v_pa, pp.area.data()), "panel_area");
    ok(nc_put_var_double(nc, v_ps, sm.data()), "panel_second_moment");
    // (complex, omega, problem, panel) = table[omega](panel, problem).
    auto put_potentials = [&](int var, const std::vector<Eigen::MatrixXcd>& table) {
      std::vector<double> v;
      for (int part = 0; part < 2; ++part)
        for (const Eigen::MatrixXcd& t : table)
          for (long j = 0; j < t.cols(); ++j)
            for (long i = 0; i < t.rows(); ++i) v.push_back(part == 0 ? t(i, j).real() : -t(i, j).imag());
      ok(nc_put_var_double(nc, var, v.data()), "panel potentials");
    };
    put_potentials(v_pr, pp.radiation);
    put_potentials(v_pi, pp.incident);
    put_potentials(v_pd, pp.diffraction);
    // (complex, omega, direction, panel, xyz) = incident_moment[omega](panel, 3 direction + xyz).
    std::vector<double> moments;
    for (int part = 0; part < 2; ++part)
      for (const Eigen::MatrixXcd& t : pp.incident_moment)
        for (size_t h = 0; h < H; ++h)
          for (size_t i = 0; i < P; ++i)
            for (size_t a = 0; a < 3; ++a) moments.push_back(part == 0 ? t(i, 3 * h + a).real() : -t(i, 3 * h + a).imag());
    ok(nc_put_var_double(nc, v_pm, moments.data()), "incident_moment");
  }
  file.commit(path, ok);
}

void write_rao_netcdf(const fs::path& path, const std::vector<Real>& omega, const std::vector<Real>& heading_deg,
                      const std::vector<Real>& speeds_kn, const std::vector<RaoSeries>& responses) {
  Checked ok{path.string()};
  OpenFile file;
  file.create(path, ok);
  const int nc = file.id;
  int d_omega, d_heading, d_speed, d_complex;
  ok(nc_def_dim(nc, "omega", omega.size(), &d_omega), "omega");
  ok(nc_def_dim(nc, "heading_deg", heading_deg.size(), &d_heading), "heading_deg");
  ok(nc_def_dim(nc, "speed_kn", speeds_kn.size(), &d_speed), "speed_kn");
  ok(nc_def_dim(nc, "complex", 2, &d_complex), "complex");
  auto text = [&](int var, const char* name, const std::string& value) { ok(nc_put_att_text(nc, var, name, value.size(), value.c_str()), name); };
  int v_omega, v_heading, v_speed, v_complex;
  ok(nc_def_var(nc, "omega", NC_DOUBLE, 1, &d_omega, &v_omega), "omega");
  ok(nc_def_var(nc, "heading_deg", NC_DOUBLE, 1, &d_heading, &v_heading), "heading_deg");
  ok(nc_def_var(nc, "speed_kn", NC_DOUBLE, 1, &d_speed, &v_speed), "speed_kn");
  ok(nc_def_var(nc, "complex", NC_STRING, 1, &d_complex, &v_complex), "complex");
  text(v_omega, "units", "rad/s");
  text(v_heading, "units", "deg");
  text(v_speed, "units", "kn");
  std::vector<int> vars;
  for (const RaoSeries& r : responses) {
    const int dims[4] = {d_complex, d_speed, d_heading, d_omega};
    int v;
    ok(nc_def_var(nc, r.name.c_str(), NC_DOUBLE, 4, dims, &v), "variable '" + r.name + "'");
    text(v, "units", r.unit);
    vars.push_back(v);
  }
  text(NC_GLOBAL, "time_convention", "exp(+i omega_e t)");
  text(NC_GLOBAL, "source", "seaload transfer functions, per metre of wave amplitude");
  ok(nc_enddef(nc), "enddef");
  ok(nc_put_var_double(nc, v_omega, omega.data()), "omega");
  ok(nc_put_var_double(nc, v_heading, heading_deg.data()), "heading_deg");
  ok(nc_put_var_double(nc, v_speed, speeds_kn.data()), "speed_kn");
  const char* parts[2] = {"re", "im"};
  ok(nc_put_var_string(nc, v_complex, parts), "complex");
  for (size_t k = 0; k < responses.size(); ++k) {
    const RaoSeries& r = responses[k];
    std::vector<double> v;
    for (int part = 0; part < 2; ++part)
      for (Real speed : speeds_kn) {
        const auto at = std::find(r.speeds_kn.begin(), r.speeds_kn.end(), speed);
        for (size_t h = 0; h < heading_deg.size(); ++h)
          for (size_t f = 0; f < omega.size(); ++f) {
            if (at == r.speeds_kn.end()) {
              v.push_back(std::numeric_limits<double>::quiet_NaN());
              continue;
            }
            const Complex c = r.value[at - r.speeds_kn.begin()][f][h];
            v.push_back(part == 0 ? c.real() : c.imag());
          }
      }
    ok(nc_put_var_double(nc, vars[k], v.data()), r.name);
  }
  file.commit(path, ok);
}

namespace {

// A variable read whole, with its dimension names, for indexing by name.
struct Variable {
  std::vector<std::string> dims;
  std::vector<size_t> shape;
  std::vector<double> data;
  double at(const std::map<std::string, size_t>& index) const {
    size_t offset = 0;
    for (size_t d = 0; d < dims.size(); ++d) {
      const auto it = index.find(dims[d]);
      offset = offset * shape[d] + (it == index.end() ? 0 : it->second);
    }
    return data[offset];
  }
};

struct Reader {
  int nc;
  std::string file;
  Checked ok;
  bool has(const char* name) const {
    int v;
    return nc_inq_varid(nc, name, &v) == NC_NOERR;
  }
  int var(const char* name) const {
    int v;
    if (nc_inq_varid(nc, name, &v) != NC_NOERR) throw InputError(file + ": no variable '" + name + "' (not a hydrodynamic database?)");
    return v;
  }
  Variable read(const char* name) const {
    const int v = var(name);
    int ndims;
    ok(nc_inq_varndims(nc, v, &ndims), name);
    std::vector<int> dimids(ndims);
    ok(nc_inq_vardimid(nc, v, dimids.data()), name);
    Variable out;
    size_t total = 1;
    for (int id : dimids) {
      char dname[NC_MAX_NAME + 1];
      size_t len;
      ok(nc_inq_dim(nc, id, dname, &len), name);
      out.dims.push_back(dname);
      out.shape.push_back(len);
      total *= len;
    }
    out.data.resize(total);
    ok(nc_get_var_double(nc, v, out.data.data()), std::string("reading ") + name);
    return out;
  }
  // Strings as NetCDF-4 strings or as a character array (NetCDF-3, Capytaine's export_dataset).
  std::vector<std::string> strings(const char* name) const {
    const int v = var(name);
    nc_type type;
    int ndims, dims[2];
    ok(nc_inq_vartype(nc, v, &type), name);
    ok(nc_inq_varndims(nc, v, &ndims), name);
    if (ndims > 2 || (type != NC_STRING && type != NC_CHAR) || (type == NC_STRING) != (ndims == 1))
      throw InputError(file + ": " + name + ": expected strings (a string variable or a character array)");
    ok(nc_inq_vardimid(nc, v, dims), name);
    size_t count, width = 0;
    ok(nc_inq_dimlen(nc, dims[0], &count), name);
    std::vector<std::string> out;
    if (type == NC_STRING) {
      std::vector<char*> raw(count);
      ok(nc_get_var_string(nc, v, raw.data()), std::string("reading ") + name);
      out.assign(raw.begin(), raw.end());
      nc_free_string(count, raw.data());
      return out;
    }
    ok(nc_inq_dimlen(nc, dims[1], &width), name);
    std::vector<char> raw(count * width);
    ok(nc_get_var_text(nc, v, raw.data()), std::string("reading ") + name);
    for (size_t i = 0; i < count; ++i) {
      std::string s(raw.data() + i * width, width);
      s = s.substr(0, s.find('\0'));
      out.push_back(s.substr(0, s.find_last_not_of(' ') + 1));
    }
    return out;
  }
  std::string text_attribute(const char* name) const {
    size_t len = 0;
    if (nc_inq_attlen(nc, NC_GLOBAL, name, &len) != NC_NOERR) return "";
    std::string value(len, ' ');
    ok(nc_get_att_text(nc, NC_GLOBAL, name, value.data()), name);
    return value;
  }
  // A global attribute, or a scalar variable of that name (Capytaine stores rho, g, water_depth so).
  bool scalar(const char* name, Real& value) const {
    double x;
    if (nc_get_att_double(nc, NC_GLOBAL, name, &x) == NC_NOERR) return value = x, true;
    int v;
    if (nc_inq_varid(nc, name, &v) == NC_NOERR && nc_get_var_double(nc, v, &x) == NC_NOERR) return value = x, true;
    return false;
  }
};

// The file's index of each of our dofs: the rigid ones in the order surge ... yaw, then the
// others in the file's order. Several bodies (names BODY__DOF with different BODY) are refused.
std::vector<size_t> dof_order(const std::vector<std::string>& names, const std::string& file) {
  std::set<std::string> bodies;
  for (const std::string& n : names)
    if (const size_t at = n.find("__"); at != std::string::npos) bodies.insert(n.substr(0, at));
  if (bodies.size() > 1) {
    std::string list;
    for (const std::string& b : bodies) list += (list.empty() ? "" : ", ") + b;
    throw InputError(file + ": " + std::to_string(bodies.size()) + " bodies (" + list +
                     "); seaload's equations of motion are for one body: export each body's database alone");
  }
  std::vector<size_t> order;
  for (const char* rigid : {"surge", "sway", "heave", "roll", "pitch", "yaw"})
    for (size_t i = 0; i < names.size(); ++i)
      if (canonical_dof_name(names[i]) == rigid) order.push_back(i);
  for (size_t i = 0; i < names.size(); ++i)
    if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
  return order;
}

// Frequencies where a coefficient is NaN (a failed solve in Capytaine) are left out, with a warning.
void drop_failed_frequencies(HydroDatabase& db, const std::string& file) {
  std::vector<size_t> keep;
  std::string dropped;
  for (size_t f = 0; f < db.omega.size(); ++f) {
    const bool ok = db.added_mass[f].allFinite() && db.radiation_damping[f].allFinite() && db.froude_krylov[f].allFinite() &&
                    db.diffraction[f].allFinite();
    if (ok) keep.push_back(f);
    else dropped += (dropped.empty() ? "" : ", ") + std::to_string(db.omega[f]);
  }
  if (dropped.empty()) return;
  log_warning(file + ": left out the frequencies with NaN values (failed solves): " + dropped + " rad/s");
  auto select = [&](auto& v) {
    std::remove_reference_t<decltype(v)> out;
    for (size_t f : keep) out.push_back(v[f]);
    v = std::move(out);
  };
  select(db.omega);
  select(db.added_mass);
  select(db.radiation_damping);
  select(db.froude_krylov);
  select(db.diffraction);
  if (!db.panels.empty()) {
    select(db.panels.radiation);
    select(db.panels.incident);
    select(db.panels.diffraction);
    select(db.panels.incident_moment);
  }
}

}  // namespace

std::string canonical_dof_name(const std::string& name) {
  const size_t at = name.find("__");
  std::string n = at == std::string::npos ? name : name.substr(at + 2);
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* rigid : {"surge", "sway", "heave", "roll", "pitch", "yaw"})
    if (n == rigid) return n;
  return name;
}

std::string capytaine_dof_name(const std::string& name) {
  for (const char* rigid : {"surge", "sway", "heave", "roll", "pitch", "yaw"})
    if (name == rigid) return std::string(1, static_cast<char>(std::toupper(rigid[0]))) + (rigid + 1);
  return name;
}

HydroDatabase read_hydrodb_netcdf(const fs::path& path) {
  Checked ok{path.string()};
  OpenFile file;
  ok(nc_open(path.c_str(), NC_NOWRITE, &file.id), "cannot open as NetCDF");
  const Reader r{file.id, path.string(), ok};
  HydroDatabase db;
  r.scalar("rho", db.water.density);
  r.scalar("g", db.water.gravity);
  r.scalar("water_depth", db.water.depth);
  Real speed = 0;
  if (r.scalar("forward_speed", speed) && speed != 0)
    throw InputError(path.string() + ": forward_speed is " + std::to_string(speed) +
                     " m/s; seaload reads zero-speed databases (it solves forward speed itself)");
  double centre[3];
  db.rotation_center_stated = nc_get_att_double(file.id, NC_GLOBAL, "rotation_center", centre) == NC_NOERR;
  if (db.rotation_center_stated) db.rotation_center = Vec3(centre[0], centre[1], centre[2]);
  const std::string capytaine = r.text_attribute("capytaine_version"), source = r.text_attribute("source");
  db.source = "read from " + path.filename().string() + (!capytaine.empty() ? " (Capytaine " + capytaine + ")" : !source.empty() ? " (" + source + ")" : "");
  // exp(+i omega t) only when the file says so; Capytaine's are exp(-i omega t).
  const std::string convention = r.text_attribute("time_convention");
  const bool conjugate = convention.find("+i") == std::string::npos;
  const Variable omega = r.read("omega"), direction = r.read("wave_direction");
  db.omega = omega.data;
  db.wave_direction = direction.data;
  const std::vector<std::string> file_dofs = r.strings("radiating_dof");
  if (r.strings("influenced_dof") != file_dofs) throw InputError(path.string() + ": influenced_dof and radiating_dof differ; expected the same dofs");
  // file_dof[d]: the file's index of our dof d.
  const std::vector<size_t> file_dof = dof_order(file_dofs, path.string());
  for (size_t d : file_dof) db.dofs.push_back(canonical_dof_name(file_dofs[d]));
  const size_t F = db.omega.size(), H = db.wave_direction.size(), D = db.dofs.size();
  const Variable a = r.read("added_mass"), b = r.read("radiation_damping");
  for (size_t f = 0; f < F; ++f) {
    Eigen::MatrixXd am(D, D), bm(D, D);
    for (size_t j = 0; j < D; ++j)
      for (size_t k = 0; k < D; ++k) {
        const std::map<std::string, size_t> at{{"omega", f}, {"radiating_dof", file_dof[j]}, {"influenced_dof", file_dof[k]}};
        am(k, j) = a.at(at);
        bm(k, j) = b.at(at);
      }
    db.added_mass.push_back(am);
    db.radiation_damping.push_back(bm);
  }
  // The forces as Froude-Krylov and diffraction parts, or as their total only.
  db.froude_krylov_known = r.has("Froude_Krylov_force") || !r.has("excitation_force");
  const Variable fd = r.read(db.froude_krylov_known ? "diffraction_force" : "excitation_force");
  const Variable fk = db.froude_krylov_known ? r.read("Froude_Krylov_force") : Variable{fd.dims, fd.shape, std::vector<double>(fd.data.size(), 0.0)};
  for (const Variable* v : {&fk, &fd})
    if (std::find(v->dims.begin(), v->dims.end(), "complex") == v->dims.end())
      throw InputError(path.string() + ": the forces lack the 'complex' (re, im) dimension");
  for (size_t f = 0; f < F; ++f) {
    Eigen::MatrixXcd k1(H, D), k2(H, D);
    for (size_t h = 0; h < H; ++h)
      for (size_t k = 0; k < D; ++k) {
        std::map<std::string, size_t> at{{"omega", f}, {"wave_direction", h}, {"influenced_dof", file_dof[k]}, {"complex", 0}};
        const Real fk_re = fk.at(at), fd_re = fd.at(at);
        at["complex"] = 1;
        const Real sign = conjugate ? -1 : 1;
        k1(h, k) = Complex(fk_re, sign * fk.at(at));
        k2(h, k) = Complex(fd_re, sign * fd.at(at));
      }
    db.froude_krylov.push_back(k1);
    db.diffraction.push_back(k2);
  }
  auto matrix = [&](const char* name, Eigen::MatrixXd& out) {
    if (!r.has(name)) return;
    const Variable m = r.read(name);
    if (m.data.size() != D * D) return;  // per-body or otherwise shaped: left out
    out.resize(D, D);
    for (size_t k = 0; k < D; ++k)
      for (size_t j = 0; j < D; ++j) out(k, j) = m.at({{"influenced_dof", file_dof[k]}, {"radiating_dof", file_dof[j]}});
  };
  matrix("hydrostatic_stiffness", db.hydrostatic_stiffness);
  matrix("inertia_matrix", db.inertia_matrix);
  matrix("zero_frequency_added_mass", db.zero_frequency_added_mass);
  matrix("infinite_frequency_added_mass", db.infinite_frequency_added_mass);
  if (r.has("panel_area")) {
    PanelPotentials& pp = db.panels;
    const Variable c = r.read("panel_centroid"), n = r.read("panel_normal"), area = r.read("panel_area"), sm = r.read("panel_second_moment");
    const size_t P = area.data.size();
    if (c.data.size() != 3 * P || n.data.size() != 3 * P || sm.data.size() != 9 * P)
      throw InputError(path.string() + ": panel_centroid, panel_normal and panel_second_moment must have 3, 3 and 9 values per panel");
    pp.area = area.data;
    for (size_t i = 0; i < P; ++i) {
      pp.centroid.emplace_back(c.data[3 * i], c.data[3 * i + 1], c.data[3 * i + 2]);
      pp.normal.emplace_back(n.data[3 * i], n.data[3 * i + 1], n.data[3 * i + 2]);
      pp.second_moment.push_back(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&sm.data[9 * i]));
    }
    // Our own variables, in the order the writer puts them: (complex, omega, problem, panel).
    auto potentials = [&](const char* name, size_t count, std::vector<Eigen::MatrixXcd>& out) {
      const Variable v = r.read(name);
      if (v.data.size() != 2 * F * count * P) throw InputError(path.string() + ": " + name + " has the wrong number of values");
      const size_t im = F * count * P;
      for (size_t f = 0; f < F; ++f) {
        Eigen::MatrixXcd t(P, count);
        for (size_t j = 0; j < count; ++j)
          for (size_t i = 0; i < P; ++i) {
            const size_t at = (f * count + j) * P + i;
            t(i, j) = Complex(v.data[at], (conjugate ? -1 : 1) * v.data[im + at]);
          }
        out.push_back(t);
      }
    };
    potentials("radiation_potential", D, pp.radiation);
    for (Eigen::MatrixXcd& t : pp.radiation) {  // columns in our dof order
      const Eigen::MatrixXcd in_file = t;
      for (size_t d = 0; d < D; ++d) t.col(static_cast<Eigen::Index>(d)) = in_file.col(static_cast<Eigen::Index>(file_dof[d]));
    }
    potentials("incident_potential", H, pp.incident);
    potentials("diffraction_potential", H, pp.diffraction);
    // incident_moment read as (complex, omega, [direction, panel, xyz]) and reordered.
    std::vector<Eigen::MatrixXcd> moments;
    potentials("incident_moment", 3 * H, moments);
    for (const Eigen::MatrixXcd& flat : moments) {  // flat(k, 0) runs over (direction, panel, xyz) in order
      Eigen::MatrixXcd t(P, 3 * H);
      const Complex* v = flat.data();
      for (size_t h = 0; h < H; ++h)
        for (size_t i = 0; i < P; ++i)
          for (size_t a = 0; a < 3; ++a) t(i, 3 * h + a) = *v++;
      pp.incident_moment.push_back(t);
    }
  }
  drop_failed_frequencies(db, path.string());
  db.check(path.string());
  return db;
}

}  // namespace seaload
