// seaload solve MESH --omega FROM:TO:N (or --periods, --wavenumbers) [--headings DEG,...] [--depth H] [--modes FILE]
//               [--limits] -o DIR
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "seaload/bem/solver.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/core/parse.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/mesh/operations.hpp"

namespace fs = std::filesystem;

namespace seaload::cli {

namespace {

// Frequencies from exactly one of --omega, --periods, --wavenumbers (the dispersion relation
// omega^2 = g k tanh(k h) gives omega).
std::vector<Real> frequencies(const std::string& omega, const std::string& periods, const std::string& wavenumbers, Real g, Real depth) {
  if (omega.empty() + periods.empty() + wavenumbers.empty() != 2)
    throw InputError("give the frequencies as one of --omega FROM:TO:N (or a list, rad/s), --periods T1,T2,... (s) or "
                     "--wavenumbers K1,K2,... (rad/m)");
  std::vector<Real> w;
  if (!omega.empty()) {
    w = parse_range_or_list(omega, "--omega");
  } else if (!periods.empty()) {
    for (Real t : parse_list(periods, "--periods")) w.push_back(2 * pi / t);
  } else {
    for (Real k : parse_list(wavenumbers, "--wavenumbers")) w.push_back(std::sqrt(g * k * (std::isfinite(depth) ? std::tanh(k * depth) : 1.0)));
  }
  for (Real x : w)
    if (!(x > 0)) throw InputError("wave frequencies must be positive");
  std::sort(w.begin(), w.end());  // the database holds increasing frequencies
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

}  // namespace

void add_solve_command(CLI::App& app) {
  struct Options {
    std::string mesh, modes, omega, periods, wavenumbers, headings = "180", ref = "0,0,0", depth = "inf", out, formulation = "potential";
    double rho = default_water_density, g = default_gravity, max_memory_gib = 0;
    bool no_lid = false, no_symmetry = false, flat_panels = false, limits = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("solve", "Radiation and diffraction: added mass, damping and exciting forces");
  cmd->add_option("MESH", o->mesh, "Wetted-surface mesh (.gdf, .dat, .stl)")->required();
  cmd->add_option("--omega", o->omega, "Wave frequencies, FROM:TO:N or a list, rad/s");
  cmd->add_option("--periods", o->periods, "Wave periods, a list, s");
  cmd->add_option("--wavenumbers", o->wavenumbers, "Wavenumbers, a list, rad/m");
  cmd->add_option("--headings", o->headings, "Wave headings, deg (180 = head seas)")->capture_default_str();
  cmd->add_option("--depth", o->depth, "Water depth, m, or inf")->capture_default_str();
  cmd->add_option("--rho", o->rho, "Water density, kg/m^3")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--g", o->g, "Acceleration of gravity, m/s^2")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--ref", o->ref, "Reference point X,Y,Z of the rotational modes, m")->capture_default_str();
  cmd->add_option("--formulation", o->formulation, "potential (default) or source")->check(CLI::IsMember(enum_names<BemFormulation>()))->capture_default_str();
  cmd->add_option("--modes", o->modes, "Generalised modes: CSV x,y,z,NAME_ux,NAME_uy,NAME_uz,... at the panel centroids");
  cmd->add_flag("--no-lid", o->no_lid, "Keep the irregular frequencies (no interior free-surface lid)");
  cmd->add_flag("--no-symmetry", o->no_symmetry, "Solve a symmetric full mesh without its symmetry");
  cmd->add_flag("--flat-panels", o->flat_panels,
                "Solve on the mesh's flat panels as they are (default: the smooth surface through its vertices, the waterline rows refined)");
  cmd->add_flag("--limits", o->limits, "Also the added mass at zero and infinite frequency (limits.csv; in finite depth infinite frequency only)");
  cmd->add_option("--max-memory", o->max_memory_gib, "Refuse meshes needing more memory than this, GiB (default: the available RAM)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("-o,--output", o->out, "Output folder")->required();
  cmd->callback([o] {
    BemOptions b;
    b.water = {o->rho, o->g};
    b.reference_point = parse_vec3(o->ref, "--ref");
    if (o->depth != "inf") {
      b.water.depth = parse_real(o->depth, "--depth");
      if (!(b.water.depth > 0)) throw InputError("--depth: expected a positive depth in m or 'inf', found '" + o->depth + "'");
    }
    const std::vector<Real> omegas = frequencies(o->omega, o->periods, o->wavenumbers, b.water.gravity, b.water.depth);
    const std::vector<Real> headings_deg = parse_list(o->headings, "--headings");
    const Mesh mesh = read_mesh_file(o->mesh, {true, true});
    b.formulation = enum_from_string<BemFormulation>(o->formulation, "--formulation");
    b.remove_irregular_frequencies = !o->no_lid;
    b.use_symmetry = !o->no_symmetry;
    b.refine_waterline = b.mean_surface = !o->flat_panels;
    b.max_memory_bytes = o->max_memory_gib * 1024.0 * 1024 * 1024;
    for (Real h : headings_deg) b.headings_rad.push_back(h * pi / 180);
    std::error_code ec;
    fs::create_directories(o->out, ec);
    if (ec) throw InputError("cannot create the output folder '" + o->out + "': " + ec.message());
    const BemSolver solver(mesh, b, o->modes.empty() ? std::vector<GeneralizedMode>{} : read_mode_shapes_csv(o->modes));
    HydroDatabase db = solve_database(solver, omegas);
    // The buoyancy part of the restoring about the same point (the mass is not known here).
    if (db.dofs.size() == 6) db.hydrostatic_stiffness = compute_hydrostatics(mesh, {b.water, b.reference_point}).buoyancy_restoring;
    if (o->limits) {
      // In finite depth the zero-frequency limit is not finite (heave): the infinite one only.
      const bool deep = !std::isfinite(b.water.depth);
      db.zero_frequency_added_mass = deep ? solver.zero_frequency_added_mass() : Eigen::MatrixXd();
      db.infinite_frequency_added_mass = solver.infinite_frequency_added_mass();
      const Eigen::MatrixXd &a0 = db.zero_frequency_added_mass, &ainf = db.infinite_frequency_added_mass;
      write_file_atomically(fs::path(o->out) / "limits.csv", [&](std::ostream& os) {
        os << "limit,radiating_dof,influenced_dof,added_mass\n" << std::setprecision(10);
        for (const auto& [name, a] : {std::pair{"zero_frequency", &a0}, std::pair{"infinite_frequency", &ainf}})
          for (size_t j = 0; j < db.dofs.size() && a->size(); ++j)
            for (size_t k = 0; k < db.dofs.size(); ++k) os << name << "," << db.dofs[j] << "," << db.dofs[k] << "," << (*a)(k, j) << "\n";
      });
    }
    write_radiation_csv(fs::path(o->out) / "radiation.csv", db);
    write_excitation_csv(fs::path(o->out) / "excitation.csv", db);
    write_hydrodb_netcdf(fs::path(o->out) / "hydrodb.nc", db);
    std::cout << "wrote " << (fs::path(o->out) / "hydrodb.nc").string() << ", radiation.csv and excitation.csv (" << omegas.size()
              << " frequencies, " << mesh.faces.size() << " panels)\n";
  });
}

}  // namespace seaload::cli
