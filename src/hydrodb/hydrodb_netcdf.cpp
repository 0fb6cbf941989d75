// NetCDF-4 files of the hydrodynamic database, in the layout of Capytaine's datasets
// (capytaine.io.xarray: complex values split along a "complex" dimension with labels re, im).
#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>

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
  for (const auto* m : {&hydrostatic_stiffness, &inertia_matrix})
    if (m->size() && (m->rows() != static_cast<long>(D) || m->cols() != static_cast<long>(D)))
      fail("hydrostatic_stiffness / inertia_matrix: " + std::to_string(D) + " x " + std::to_string(D) + " expected, found " +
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

void write_hydrodb_netcdf(const fs::path& path, const HydroDatabase& db) {
  db.check(path.string());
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
  const int v_period = define("period", NC_DOUBLE, {d_omega}, "s");
  const int v_wavenumber = define("wavenumber", NC_DOUBLE, {d_omega}, "rad/m");
  const int v_dir = define("wave_direction", NC_DOUBLE, {d_dir}, "rad");
  const int v_rad = define("radiating_dof", NC_STRING, {d_rad}, nullptr);
  const int v_inf = define("influenced_dof", NC_STRING, {d_inf}, nullptr);
  const int v_complex = define("complex", NC_STRING, {d_complex}, nullptr);
  const int v_a = define("added_mass", NC_DOUBLE, {d_omega, d_rad, d_inf}, nullptr);
  const int v_b = define("radiation_damping", NC_DOUBLE, {d_omega, d_rad, d_inf}, nullptr);
  const int v_fk = define("Froude_Krylov_force", NC_DOUBLE, {d_complex, d_omega, d_dir, d_inf}, "N/m");
  const int v_fd = define("diffraction_force", NC_DOUBLE, {d_complex, d_omega, d_dir, d_inf}, "N/m");
  const int v_fx = define("excitation_force", NC_DOUBLE, {d_complex, d_omega, d_dir, d_inf}, "N/m");
  const bool stiffness = db.hydrostatic_stiffness.size() > 0, inertia = db.inertia_matrix.size() > 0;
  const int v_c = stiffness ? define("hydrostatic_stiffness", NC_DOUBLE, {d_inf, d_rad}, nullptr) : -1;
  const int v_m = inertia ? define("inertia_matrix", NC_DOUBLE, {d_inf, d_rad}, nullptr) : -1;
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
  ok(nc_put_att_double(nc, NC_GLOBAL, "rho", NC_DOUBLE, 1, &db.water.density), "rho");
  ok(nc_put_att_double(nc, NC_GLOBAL, "g", NC_DOUBLE, 1, &db.water.gravity), "g");
  ok(nc_put_att_double(nc, NC_GLOBAL, "water_depth", NC_DOUBLE, 1, &db.water.depth), "water_depth");
  ok(nc_put_att_double(nc, NC_GLOBAL, "rotation_center", NC_DOUBLE, 3, db.rotation_center.data()), "rotation_center");
  text_attribute(NC_GLOBAL, "time_convention", "exp(+i omega t)");
  text_attribute(NC_GLOBAL, "source", "seaload panel solver");
  ok(nc_enddef(nc), "enddef");

  std::vector<double> period, wavenumbers;
  for (Real w : db.omega) {
    period.push_back(2 * pi / w);
    wavenumbers.push_back(wavenumber(w, db.water.gravity, db.water.depth));
  }
  ok(nc_put_var_double(nc, v_omega, db.omega.data()), "omega");
  ok(nc_put_var_double(nc, v_period, period.data()), "period");
  ok(nc_put_var_double(nc, v_wavenumber, wavenumbers.data()), "wavenumber");
  ok(nc_put_var_double(nc, v_dir, db.wave_direction.data()), "wave_direction");
  std::vector<const char*> names;
  for (const std::string& s : db.dofs) names.push_back(s.c_str());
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
            const Complex c = value(f)(h, k);
            v.push_back(part == 0 ? c.real() : c.imag());
          }
    ok(nc_put_var_double(nc, var, v.data()), "forces");
  };
  put_forces(v_fk, [&](size_t f) { return db.froude_krylov[f]; });
  put_forces(v_fd, [&](size_t f) { return db.diffraction[f]; });
  put_forces(v_fx, [&](size_t f) { return db.excitation(f); });
  // (influenced k, radiating j) = matrix(k, j): row-major.
  auto put_matrix = [&](int var, const Eigen::MatrixXd& m) {
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
    ok(nc_put_var_double(nc, var, r.data()), "matrix");
  };
  if (stiffness) put_matrix(v_c, db.hydrostatic_stiffness);
  if (inertia) put_matrix(v_m, db.inertia_matrix);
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
            for (long i = 0; i < t.rows(); ++i) v.push_back(part == 0 ? t(i, j).real() : t(i, j).imag());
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
            for (size_t a = 0; a < 3; ++a) moments.push_back(part == 0 ? t(i, 3 * h + a).real() : t(i, 3 * h + a).imag());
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
  std::vector<std::string> strings(const char* name) const {
    const int v = var(name);
    int dimid;
    size_t len;
    ok(nc_inq_vardimid(nc, v, &dimid), name);
    ok(nc_inq_dimlen(nc, dimid, &len), name);
    std::vector<char*> raw(len);
    ok(nc_get_var_string(nc, v, raw.data()), std::string("reading ") + name + " (expected strings)");
    std::vector<std::string> out(raw.begin(), raw.end());
    nc_free_string(len, raw.data());
    return out;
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

}  // namespace

HydroDatabase read_hydrodb_netcdf(const fs::path& path) {
  Checked ok{path.string()};
  OpenFile file;
  ok(nc_open(path.c_str(), NC_NOWRITE, &file.id), "cannot open as NetCDF");
  const Reader r{file.id, path.string(), ok};
  HydroDatabase db;
  r.scalar("rho", db.water.density);
  r.scalar("g", db.water.gravity);
  r.scalar("water_depth", db.water.depth);
  double centre[3];
  if (nc_get_att_double(file.id, NC_GLOBAL, "rotation_center", centre) == NC_NOERR) db.rotation_center = Vec3(centre[0], centre[1], centre[2]);
  // exp(+i omega t) only when the file says so; Capytaine's are exp(-i omega t).
  bool conjugate = true;
  size_t len = 0;
  if (nc_inq_attlen(file.id, NC_GLOBAL, "time_convention", &len) == NC_NOERR) {
    std::string convention(len, ' ');
    ok(nc_get_att_text(file.id, NC_GLOBAL, "time_convention", convention.data()), "time_convention");
    conjugate = convention.find("+i") == std::string::npos;
  }
  const Variable omega = r.read("omega"), direction = r.read("wave_direction");
  db.omega = omega.data;
  db.wave_direction = direction.data;
  db.dofs = r.strings("radiating_dof");
  const std::vector<std::string> influenced = r.strings("influenced_dof");
  if (influenced != db.dofs) throw InputError(path.string() + ": influenced_dof and radiating_dof differ; expected the same dofs");
  const size_t F = db.omega.size(), H = db.wave_direction.size(), D = db.dofs.size();
  const Variable a = r.read("added_mass"), b = r.read("radiation_damping");
  for (size_t f = 0; f < F; ++f) {
    Eigen::MatrixXd am(D, D), bm(D, D);
    for (size_t j = 0; j < D; ++j)
      for (size_t k = 0; k < D; ++k) {
        const std::map<std::string, size_t> at{{"omega", f}, {"radiating_dof", j}, {"influenced_dof", k}};
        am(k, j) = a.at(at);
        bm(k, j) = b.at(at);
      }
    db.added_mass.push_back(am);
    db.radiation_damping.push_back(bm);
  }
  const Variable fk = r.read("Froude_Krylov_force"), fd = r.read("diffraction_force");
  for (const Variable* v : {&fk, &fd})
    if (std::find(v->dims.begin(), v->dims.end(), "complex") == v->dims.end())
      throw InputError(path.string() + ": the forces lack the 'complex' (re, im) dimension");
  for (size_t f = 0; f < F; ++f) {
    Eigen::MatrixXcd k1(H, D), k2(H, D);
    for (size_t h = 0; h < H; ++h)
      for (size_t k = 0; k < D; ++k) {
        std::map<std::string, size_t> at{{"omega", f}, {"wave_direction", h}, {"influenced_dof", k}, {"complex", 0}};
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
      for (size_t j = 0; j < D; ++j) out(k, j) = m.at({{"influenced_dof", k}, {"radiating_dof", j}});
  };
  matrix("hydrostatic_stiffness", db.hydrostatic_stiffness);
  matrix("inertia_matrix", db.inertia_matrix);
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
  db.check(path.string());
  return db;
}

}  // namespace seaload
