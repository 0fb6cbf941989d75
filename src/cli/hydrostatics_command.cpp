// seaload hydrostatics FILE --cog X,Y,Z [--mass KG] [--ref X,Y,Z] [--radii KXX,KYY,KZZ] [--rho] [--g] [--json]
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "seaload/core/parse.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/study/results_json.hpp"

namespace seaload::cli {

void add_hydrostatics_command(CLI::App& app) {
  struct Options {
    std::string file, cog, ref, radii;
    double mass = 0, rho = default_water_density, g = default_gravity;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("hydrostatics", "Hydrostatics, stability (GM) and the restoring matrix with gravity terms");
  cmd->add_option("FILE", o->file, "Mesh file (.gdf, .dat, .stl)")->required();
  cmd->add_option("--cog", o->cog, "Centre of gravity X,Y,Z, m")->required();
  cmd->add_option("--mass", o->mass, "Mass, kg (default: rho times the displaced volume)")->check(CLI::PositiveNumber);
  cmd->add_option("--ref", o->ref, "Reference point X,Y,Z for the matrices, m (default: the centre of gravity)");
  cmd->add_option("--radii", o->radii, "Radii of gyration KXX,KYY,KZZ about the CoG, m (for the mass matrix)");
  cmd->add_option("--rho", o->rho, "Water density, kg/m^3")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--g", o->g, "Acceleration of gravity, m/s^2")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_flag("--json", o->json, "JSON on stdout");
  cmd->callback([o] {
    const Mesh mesh = read_mesh_file(o->file);
    MassProperties mass;
    mass.centre_of_gravity = parse_vec3(o->cog, "--cog");
    HydrostaticsOptions h;
    h.water.density = o->rho;
    h.water.gravity = o->g;
    h.reference_point = o->ref.empty() ? mass.centre_of_gravity : parse_vec3(o->ref, "--ref");
    const Hydrostatics hs = compute_hydrostatics(mesh, h);
    mass.mass = o->mass > 0 ? o->mass : o->rho * hs.volume;
    if (!o->radii.empty()) mass.inertia_about_cog = inertia_from_radii_of_gyration(mass.mass, parse_vec3(o->radii, "--radii"));
    const Stability s = compute_stability(hs, mass);
    nlohmann::json j = hydrostatics_json(hs);
    j.update(stability_json(s, mass));  // its restoring_matrix includes the m g terms
    j["buoyancy_restoring_matrix"] = to_json(hs.buoyancy_restoring);
    if (o->json) std::cout << j.dump(2) << "\n";
    else print_table(std::cout, o->file, j);
  });
}

}  // namespace seaload::cli
