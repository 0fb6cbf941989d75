// seaload solve MESH --omega FROM:TO:N (or --periods, --wavenumbers) [--headings DEG,...] [--depth H] [--modes FILE]
//               [--limits] [--speed-kn U [--forward-speed encounter|translating-pulsating] [--steady-flow ...]] -o DIR
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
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
#include "seaload/response/forward_speed.hpp"
#include "seaload/stats/transfer_function.hpp"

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

// One wave (frequency omega0 from a heading) met at speed: its encounter frequency, the radiation
// coefficients there and its exciting force (per unit amplitude, in the frame of the body).
struct WaveMetAtSpeed {
  Real omega0 = 0, heading_rad = 0, omega_e = 0;
  Eigen::MatrixXd added_mass, radiation_damping;
  Eigen::VectorXcd froude_krylov, diffraction;
};

// Every wave of the frequencies and headings at speed U (m/s), the waves met at one encounter
// frequency solved together: by the encounter-frequency method (the zero-speed solve at |omega_e|
// and its corrections, response/forward_speed.hpp) or the translating-pulsating solve. A wave met
// at a negative encounter frequency is solved at |omega_e| turned by pi and conjugated back.
std::vector<WaveMetAtSpeed> solve_at_speed(const BemSolver& solver, const std::vector<Real>& omegas, const std::vector<Real>& headings,
                                           Real U, bool translating_pulsating, BemSolver::SteadyFlow steady) {
  const WaterProperties& water = solver.options().water;
  std::vector<WaveMetAtSpeed> out;
  std::vector<Encounter> met;
  std::map<Real, std::vector<size_t>> at_frequency;  // solve frequency -> the waves met there
  for (Real w0 : omegas)
    for (Real b : headings) {
      met.push_back(encounter(w0, b, U, water.gravity, water.depth));
      at_frequency[met.back().solve_omega].push_back(out.size());
      out.push_back({w0, b, met.back().omega_e, {}, {}, {}, {}});
    }
  Progress progress("encounter frequencies solved", static_cast<int>(at_frequency.size()));
  for (const auto& [w, waves_here] : at_frequency) {
    std::vector<IncidentWave> waves;
    for (size_t i : waves_here) waves.push_back(met[i].wave);
    const FrequencyResult r = translating_pulsating ? solver.solve_translating_pulsating(w, U, waves, steady) : solver.solve(w, waves);
    Eigen::MatrixXd a = r.added_mass, b = r.radiation_damping;
    if (!translating_pulsating) forward_speed_radiation(r.added_mass, r.radiation_damping, w, U, a, b);
    for (size_t k = 0; k < waves_here.size(); ++k) {
      WaveMetAtSpeed& x = out[waves_here[k]];
      x.added_mass = a;
      x.radiation_damping = b;
      x.froude_krylov = r.froude_krylov[k];
      x.diffraction = translating_pulsating ? r.diffraction[k] : forward_speed_diffraction(r.diffraction[k], w, U);
      if (met[waves_here[k]].conjugated) {
        x.froude_krylov = x.froude_krylov.conjugate().eval();
        x.diffraction = x.diffraction.conjugate().eval();
      }
    }
    progress.step();
  }
  progress.finish();
  return out;
}

// radiation.csv and excitation.csv at speed: a row per wave (omega, heading) and dof pair / dof,
// with its speed and encounter frequency (the radiation coefficients are those of omega_e).
void write_speed_tables(const fs::path& folder, const std::vector<WaveMetAtSpeed>& waves, const std::vector<std::string>& dofs, Real speed_kn) {
  write_file_atomically(folder / "radiation.csv", [&](std::ostream& os) {
    os << "omega,heading_deg,speed_kn,encounter_omega,radiating_dof,influenced_dof,added_mass,radiation_damping\n" << std::setprecision(10);
    for (const WaveMetAtSpeed& x : waves)
      for (size_t j = 0; j < dofs.size(); ++j)
        for (size_t k = 0; k < dofs.size(); ++k)
          os << x.omega0 << "," << x.heading_rad * 180 / pi << "," << speed_kn << "," << x.omega_e << "," << dofs[j] << "," << dofs[k] << ","
             << x.added_mass(k, j) << "," << x.radiation_damping(k, j) << "\n";
  });
  write_file_atomically(folder / "excitation.csv", [&](std::ostream& os) {
    os << "omega,heading_deg,speed_kn,encounter_omega,dof,froude_krylov_re,froude_krylov_im,diffraction_re,diffraction_im,excitation_re,"
          "excitation_im\n"
       << std::setprecision(10);
    for (const WaveMetAtSpeed& x : waves)
      for (size_t k = 0; k < dofs.size(); ++k) {
        const Complex fk = x.froude_krylov(k), fd = x.diffraction(k), fx = fk + fd;
        os << x.omega0 << "," << x.heading_rad * 180 / pi << "," << speed_kn << "," << x.omega_e << "," << dofs[k] << "," << fk.real() << ","
           << fk.imag() << "," << fd.real() << "," << fd.imag() << "," << fx.real() << "," << fx.imag() << "\n";
      }
  });
}

}  // namespace

void add_solve_command(CLI::App& app) {
  struct Options {
    std::string mesh, modes, omega, periods, wavenumbers, headings = "180", ref = "0,0,0", depth = "inf", out, formulation = "potential";
    std::string forward_speed = "encounter", steady_flow;  // steady_flow empty: by the formulation
    double rho = default_water_density, g = default_gravity, max_memory_gib = 0, speed_kn = 0;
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
  cmd->add_option("--speed-kn", o->speed_kn, "Forward speed, kn (radiation.csv and excitation.csv per wave met, no hydrodb.nc)")
      ->capture_default_str();
  cmd->add_option("--forward-speed", o->forward_speed,
                  "encounter (the zero-speed Green function at the encounter frequency) or translating-pulsating (the Neumann-Kelvin problem; a surface-piercing body with --formulation source)")
      ->check(CLI::IsMember({"encounter", "translating-pulsating"}))
      ->capture_default_str();
  cmd->add_option("--steady-flow", o->steady_flow,
                  "translating-pulsating: the m-terms of the uniform-stream or of the double-body flow; by default double-body in the potential "
                  "formulation (on Wu & Eatock Taylor's submerged sphere its exciting forces within 1.6 %, the uniform stream's 7-20 % high) "
                  "and uniform-stream in the source formulation (the double-body flow needs the potential one)")
      ->check(CLI::IsMember({"uniform-stream", "double-body"}));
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
    const bool translating_pulsating = o->forward_speed == "translating-pulsating";
    if (translating_pulsating) {
      if (o->limits) throw InputError("--limits: the added-mass limits are the zero-speed solver's; leave out --forward-speed translating-pulsating");
      b.use_fore_aft_symmetry = false;  // its Green function is not symmetric fore and aft
      b.remove_irregular_frequencies = false;
    }
    std::error_code ec;
    fs::create_directories(o->out, ec);
    if (ec) throw InputError("cannot create the output folder '" + o->out + "': " + ec.message());
    const BemSolver solver(mesh, b, o->modes.empty() ? std::vector<GeneralizedMode>{} : read_mode_shapes_csv(o->modes));
    if (o->speed_kn != 0 || translating_pulsating) {
      const std::string flow = !o->steady_flow.empty() ? o->steady_flow : b.formulation == BemFormulation::potential ? "double-body" : "uniform-stream";
      const BemSolver::SteadyFlow steady = flow == "double-body" ? BemSolver::SteadyFlow::double_body : BemSolver::SteadyFlow::uniform_stream;
      const std::vector<WaveMetAtSpeed> waves =
          solve_at_speed(solver, omegas, b.headings_rad, o->speed_kn * metres_per_second_per_knot, translating_pulsating, steady);
      write_speed_tables(o->out, waves, solver.dof_names(), o->speed_kn);
      std::cout << "wrote " << (fs::path(o->out) / "radiation.csv").string() << " and excitation.csv at " << o->speed_kn << " kn ("
                << waves.size() << " waves met, " << o->forward_speed << ", " << mesh.faces.size() << " panels)\n";
      return;
    }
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
