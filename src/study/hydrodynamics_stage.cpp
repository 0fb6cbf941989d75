// The [hydrodynamics] stage: the panel solver over the study's frequencies and headings (or a
// database read from a file), cached by a hash of the mesh and the settings, written into the
// report as NetCDF and CSV with plots of added mass, damping and heave excitation.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <tuple>
#include <sstream>

#include "seaload/bem/solver.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/core/version.hpp"
#include "seaload/response/forward_speed.hpp"
#include "seaload/stats/transfer_function.hpp"
#include "seaload/mesh/operations.hpp"
#include "study/stages.hpp"

namespace fs = std::filesystem;

namespace seaload::detail {

std::string hydrodynamics_cache_key(const Study& st, const Mesh& mesh, const std::vector<GeneralizedMode>& modes) {
  // The forward-speed method is not a setting of the database's solves.
  nlohmann::json hydrodynamics = st.settings["hydrodynamics"];
  for (const char* key : {"forward_speed", "compare_forward_speed"}) hydrodynamics.erase(key);
  std::ostringstream s;
  s << std::setprecision(17) << version() << " " << git_commit() << "\n"
    << hydrodynamics.dump() << "\n" << st.settings["hydrostatics"].dump() << "\n"
    << mesh.symmetry.about_x0 << mesh.symmetry.about_y0 << "\n";
  if (!modes.empty()) {
    const Mesh full = expand_symmetry(mesh);
    std::vector<Vec3> centroids;
    for (const PanelGeometry& p : panel_geometries(full, full.faces)) centroids.push_back(p.centroid);
    for (const GeneralizedMode& m : modes) {
      s << "mode " << m.name << "\n";
      for (const auto* points : {&m.points, &m.displacement})
        for (const Vec3& v : *points) s << v.x() << " " << v.y() << " " << v.z() << "\n";
      if (m.field)
        for (const Vec3& v : m.field(centroids)) s << v.x() << " " << v.y() << " " << v.z() << "\n";
    }
  }
  for (const Vec3& v : mesh.vertices) s << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto* faces : {&mesh.faces, &mesh.lid_faces}) {
    s << "faces\n";
    for (const Face& f : *faces) s << f[0] << " " << f[1] << " " << f[2] << " " << f[3] << "\n";
  }
  return sha256_of_bytes(s.str());
}

std::vector<Real> moving_speeds(const Study& st) {
  std::vector<Real> out;
  for (Real speed_kn : st.speeds_kn)
    if (speed_kn > 0) out.push_back(speed_kn * metres_per_second_per_knot);
  return out;
}

std::vector<Cut> study_cuts(const Study& st) {
  std::vector<Cut> out;
  if (st.responses)
    for (const CutRequest& c : st.responses->requests.cuts) out.push_back(c.cut);
  return out;
}

bool keeps_encounter_grid(const Study& st) {
  return !st.searches.empty() || st.operability || (st.design && !st.design->polars.empty());
}
bool uses_encounter_grid(const Study& st) {
  const bool encounter_at_speed = st.hydrodynamics && (st.hydrodynamics->forward_speed == ForwardSpeedMethod::encounter || st.hydrodynamics->compare_forward_speed);
  return (encounter_at_speed && !moving_speeds(st).empty()) || keeps_encounter_grid(st);
}

std::vector<Vec3> study_surface_points(const Study& st) {
  std::vector<Vec3> out;
  if (st.responses)
    for (const ResponsePoint& p : st.responses->requests.points)
      if (std::any_of(p.quantities.begin(), p.quantities.end(), [](const std::string& q) { return q.rfind("disturbed_", 0) == 0; }))
        out.push_back(p.position);
  return out;
}

Eigen::MatrixXd grid_functionals(const Study& st, const BemSolver& solver) { return encounter_grid_functionals(solver, study_cuts(st)); }
std::vector<Vec3> grid_field_points(const Study& st, const BemSolver& solver) {
  return encounter_grid_field_points(solver, study_surface_points(st));
}

BemOptions bem_options(const Study& st) {
  const HydrodynamicsSettings& hs = *st.hydrodynamics;
  BemOptions b;
  b.water = st.hydrostatics.water;
  b.reference_point = st.hydrostatics.reference_point;
  b.formulation = hs.formulation;
  b.remove_irregular_frequencies = hs.lid;
  b.refine_waterline = b.mean_surface = hs.solver_surface;
  b.use_symmetry = hs.symmetry;
  b.max_memory_bytes = hs.max_memory_gib * 1024.0 * 1024 * 1024;
  for (Real h : hs.headings_deg) b.headings_rad.push_back(h * pi / 180);
  return b;
}

namespace {

// A value the file states against the study's: equal (to 1e-6), or an error naming both.
void check_stated(const std::string& file, const std::string& what, std::optional<Real> stated, Real study, const std::string& key) {
  if (!stated) return;
  const bool same = std::isinf(*stated) || std::isinf(study) ? *stated == study : std::abs(*stated - study) <= 1e-6 * std::max(std::abs(study), 1.0);
  if (same) return;
  throw InputError(file + " was computed with " + what + " = " + format_number(*stated, 8) + ", the study has " + format_number(study, 8) +
                   " (" + key + "): make them the same");
}

// [hydrodynamics] database = FILE: read, not solved; what the file states checked against the study.
HydroDatabase database_from_file(StudyContext& ctx) {
  const HydrodynamicsSettings& hs = *ctx.study.hydrodynamics;
  const WaterProperties& water = ctx.study.hydrostatics.water;
  const fs::path& file = hs.database;
  const std::string name = file.filename().string();
  ctx.input(file, "hydrodynamic database");
  HydroDatabase db;
  if (lowercase_extension(file) == "nc") {
    db = read_hydrodb_netcdf(file);
    check_stated(name, "rho", db.water.density, water.density, "[hydrostatics] rho");
  } else {
    const WamitRunSettings run = read_wamit_run_settings(file);
    check_stated(name, "ULEN", run.length, hs.wamit_length, "[hydrodynamics] wamit_length");
    check_stated(name, "g", run.gravity, water.gravity, "[hydrostatics] g");
    check_stated(name, "the water depth", run.depth, water.depth, "[hydrodynamics] depth");
    db = read_wamit(file, {hs.wamit_length, water, hs.frequency_column.value_or(run.frequency_column.value_or(FrequencyColumn::period))});
    db.rotation_center_stated = run.origin.has_value();
    if (run.origin) db.rotation_center = *run.origin;
  }
  check_stated(name, "g", db.water.gravity, water.gravity, "[hydrostatics] g");
  check_stated(name, "the water depth", db.water.depth, water.depth, "[hydrodynamics] depth");
  if (!db.rotation_center_stated) {
    if (!hs.rotation_center)
      throw InputError(name + " does not record the point its coefficients are about: give rotation_center = [x, y, z] (m) in [hydrodynamics]");
    db.rotation_center = *hs.rotation_center;
    db.rotation_center_stated = true;  // by the study, from now on
  } else if (hs.rotation_center && (*hs.rotation_center - db.rotation_center).norm() > 1e-6) {
    throw InputError(name + "'s coefficients are about " + nlohmann::json(std::vector<Real>(db.rotation_center.data(), db.rotation_center.data() + 3)).dump() +
                     ", the study's rotation_center is another point");
  }
  return db;
}

// The cached database of these settings and mesh, or none.
std::optional<HydroDatabase> read_cached(const fs::path& cached, const std::vector<Real>& directions) {
  if (cached.empty() || !fs::exists(cached)) return std::nullopt;
  try {
    return with_wave_directions(read_hydrodb_netcdf(cached), directions);  // the file keeps them increasing
  } catch (const InputError& e) {
    log_warning(std::string("solving again: the cached database is unreadable: ") + e.what());
    return std::nullopt;
  }
}

HydroDatabase solve(StudyContext& ctx, const fs::path& cached, nlohmann::json& r) {
  const auto t0 = std::chrono::steady_clock::now();
  ctx.solver = std::make_unique<BemSolver>(*ctx.mesh, bem_options(ctx.study), ctx.modes);
  const BemSolver& solver = *ctx.solver;
  // At speed the database's solves are the encounter-frequency grid's first nodes: each also
  // solves the adjoint problems of the grid's functionals.
  const std::vector<Real>& omega = ctx.study.hydrodynamics->omega;
  const bool at_speed = uses_encounter_grid(ctx.study);
  HydroDatabase db = solve_database(solver, omega, at_speed ? grid_functionals(ctx.study, solver) : Eigen::MatrixXd(),
                                    at_speed ? &ctx.grid_seed : nullptr, at_speed ? grid_field_points(ctx.study, solver) : std::vector<Vec3>());
  // With generalised modes the added mass at omega -> infinity too: their wet natural frequencies
  // may lie far above the waves' (structural modes), where A(omega) is A(infinity).
  if (!ctx.modes.empty()) db.infinite_frequency_added_mass = solver.infinite_frequency_added_mass();
  r["solve_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r["lid_panels"] = solver.lid_panel_count();
  r["symmetry_subproblems"] = solver.symmetry_subproblems();
  if (cached.empty()) return db;
  std::error_code ec;
  fs::create_directories(cached.parent_path(), ec);
  try {
    write_hydrodb_netcdf(cached, db);
  } catch (const InputError& e) {
    log_warning(std::string("the database is not cached: ") + e.what());
  }
  return db;
}

// Restoring and inertia from this run's hydrostatics and mass model (not part of the cache key);
// rigid-body blocks only (zero for generalised modes, whose structure is the [modes]' business).
void add_hydrostatics(const StudyContext& ctx, HydroDatabase& db) {
  auto rigid_block = [&](const Mat6& m) {
    Eigen::MatrixXd full = Eigen::MatrixXd::Zero(db.dofs.size(), db.dofs.size());
    full.topLeftCorner<6, 6>() = m;
    return full;
  };
  if (ctx.stability) {
    db.hydrostatic_stiffness = rigid_block(ctx.stability->restoring);
    db.inertia_matrix = rigid_block(ctx.stability->mass_matrix);
  } else {
    db.hydrostatic_stiffness = rigid_block(ctx.hydrostatics->buoyancy_restoring);
  }
}

Curve curve(const std::string& label, const HydroDatabase& db, const std::function<Real(size_t)>& y) {
  Curve c{label, db.omega, {}};
  for (size_t f = 0; f < db.omega.size(); ++f) c.y.push_back(y(f));
  return c;
}

// Surge and heave added mass and damping in tonnes and tonnes per second; sway on its own (a
// twin hull's gap resonance makes it much larger); heave excitation per heading.
void plots(StudyContext& ctx, const HydroDatabase& db) {
  std::vector<Curve> a, b, sway, f3;
  for (int k : {0, 2}) {
    const std::string dof = k == 0 ? "11 surge" : "33 heave";
    a.push_back(curve("A" + dof, db, [&](size_t f) { return db.added_mass[f](k, k) / 1e3; }));
    b.push_back(curve("B" + dof, db, [&](size_t f) { return db.radiation_damping[f](k, k) / 1e3; }));
  }
  sway.push_back(curve("A22 sway", db, [&](size_t f) { return db.added_mass[f](1, 1) / 1e3; }));
  for (size_t h = 0; h < db.wave_direction.size(); ++h)
    f3.push_back(curve("heading " + format_number(db.wave_direction[h] * 180 / pi, 4) + " deg", db,
                       [&](size_t f) { return std::abs(db.excitation(f)(h, 2)) / 1e3; }));
  const std::string vessel = ctx.study.vessel->name, omega = "wave frequency ω (rad/s)";
  const std::vector<std::tuple<std::vector<Curve>*, PlotLabels, std::string, std::string>> figures = {
      {&a, {vessel + ": added mass", omega, "added mass (t)"}, "added_mass.png", "added mass against frequency"},
      {&b, {vessel + ": radiation damping", omega, "damping (t/s)"}, "damping.png", "radiation damping against frequency"},
      {&sway, {vessel + ": sway added mass", omega, "added mass (t)"}, "sway_added_mass.png", "sway added mass against frequency"},
      {&f3, {vessel + ": heave exciting force", omega, "|F3| per metre of wave amplitude (kN/m)"}, "heave_excitation.png",
       "heave exciting force against frequency"}};
  for (const auto& [curves, labels, file, description] : figures) {
    plot_curves(*curves, labels, ctx.report.file(file));
    ctx.page.figure(file, description);
  }
}

// The page's account of where the database came from and what it holds.
void describe(StudyContext& ctx, const HydroDatabase& db, bool from_file, bool from_cache) {
  ctx.page.heading("Hydrodynamics");
  const std::string source =
      from_file ? "Database read from " + ctx.study.hydrodynamics->database.filename().string()
                : std::string("Panel solver (potential flow, ") +
                      (std::isfinite(db.water.depth) ? "water depth " + format_number(db.water.depth) + " m" : "infinite depth") + ")";
  ctx.page.paragraph(HtmlText(source) << Html{", time factor e<sup>+i&omega;t</sup>: "}
                     << std::to_string(db.omega.size()) + " frequencies from " + format_number(db.omega.front(), 4) + " to " +
                            format_number(db.omega.back(), 4) + " rad/s, " + std::to_string(db.wave_direction.size()) +
                            " heading(s), about the reference point " + nlohmann::json(std::vector<Real>(db.rotation_center.data(), db.rotation_center.data() + 3)).dump() + " m" +
                            (from_cache ? "; taken from the cache (same mesh and settings)" : "") + ". Database: "
                     << html_link("hydrodb.nc", "hydrodb.nc") << " (Capytaine's layout), " << html_link("radiation.csv", "radiation.csv")
                     << ", " << html_link("excitation.csv", "excitation.csv") << ".");
}

}  // namespace

void run_hydrodynamics_stage(StudyContext& ctx) {
  const Study& st = ctx.study;
  nlohmann::json& r = ctx.results["hydrodynamics"];
  const bool from_file = !st.hydrodynamics->database.empty();
  const std::string key = from_file ? "" : hydrodynamics_cache_key(st, *ctx.mesh, ctx.modes);
  const fs::path cached = from_file || ctx.options.cache_dir.empty() ? fs::path() : ctx.options.cache_dir / ("hydrodb-" + key.substr(0, 32) + ".nc");
  std::optional<HydroDatabase> db = from_file ? database_from_file(ctx) : read_cached(cached, bem_options(st).headings_rad);
  const bool from_cache = db && !from_file;
  if (!db) db = solve(ctx, cached, r);
  if (!from_file) add_hydrostatics(ctx, *db);
  // The report's copy without the panel potentials (the cache keeps them): a few MB less to read.
  HydroDatabase summary_db = *db;
  summary_db.panels = {};
  write_hydrodb_netcdf(ctx.report.file("hydrodb.nc"), summary_db);
  write_radiation_csv(ctx.report.file("radiation.csv"), *db);
  write_excitation_csv(ctx.report.file("excitation.csv"), *db);
  if (from_file) {
    r = {{"database", st.hydrodynamics->database.string()}, {"frequencies", db->omega.size()}, {"dofs", db->dofs}};
  } else {
    r.update({{"from_cache", from_cache}, {"cache_key", key}, {"frequencies", db->omega.size()}, {"headings_deg", st.hydrodynamics->headings_deg}});
  }
  describe(ctx, *db, from_file, from_cache);
  plots(ctx, *db);
  ctx.database = std::move(db);
}

}  // namespace seaload::detail
