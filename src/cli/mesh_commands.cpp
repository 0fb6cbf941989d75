// seaload mesh generate | info | convert
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <tuple>

#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/mesh/operations.hpp"
#include "seaload/study/results_json.hpp"

namespace seaload::cli {

namespace {

struct GenerateOptions {
  int panels = 0;
  double panel_size = 0;
  std::string symmetry = "none";
  std::string output;
  bool binary = false;
};

void add_common(CLI::App* cmd, GenerateOptions& o) {
  auto* n = cmd->add_option("--panels", o.panels, "Target number of panels (default 1000)")->check(CLI::Range(4, 200000));
  cmd->add_option("--panel-size", o.panel_size, "Target panel edge length, m")->check(CLI::PositiveNumber)->excludes(n);
  cmd->add_option("--symmetry", o.symmetry, "Write the full mesh, or only the half (y >= 0) or quarter (x, y >= 0)")
      ->check(CLI::IsMember({"none", "half", "quarter"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", o.output, "Mesh file to write (.gdf, .dat, .stl, .vtk)")->required();
  cmd->add_flag("--binary", o.binary, "Binary STL");
}

MeshDensity density_of(const GenerateOptions& o) {
  MeshDensity d;
  d.panel_size = o.panel_size;
  d.target_panels = o.panel_size > 0 ? 0 : (o.panels > 0 ? o.panels : 1000);
  return d;
}

void write_generated(const Mesh& full, const GenerateOptions& o) {
  Mesh m = full;
  if (o.symmetry != "none") m = keep_symmetric_part(full, {o.symmetry == "quarter", true});
  MeshWriteOptions w;
  w.stl_binary = o.binary;
  write_mesh_file(m, o.output, w);
  log_info("wrote " + o.output + ": " + std::to_string(m.faces.size()) + " panels" +
           (m.lid_faces.empty() ? "" : " + " + std::to_string(m.lid_faces.size()) + " lid panels"));
}

// A generator's lengths: option, member, help (m).
template <class Params>
using Dimensions = std::vector<std::tuple<const char*, Real Params::*, const char*>>;

// A generator's subcommand: its dimensions, the lid flag and the common options; it writes
// generate(parameters, density). Returns the parameters for options of its own.
template <class Params, class Generate>
std::pair<CLI::App*, std::shared_ptr<Params>> add_shape(CLI::App* gen, const char* name, const char* description,
                                                         const Dimensions<Params>& dimensions, Generate generate) {
  auto p = std::make_shared<Params>();
  auto o = std::make_shared<GenerateOptions>();
  auto* cmd = gen->add_subcommand(name, description);
  for (const auto& [option, member, help] : dimensions) cmd->add_option(option, (*p).*member, help)->capture_default_str();
  cmd->add_flag("--lid", p->lid, "Add interior free-surface (lid) panels");
  add_common(cmd, *o);
  cmd->callback([=] { write_generated(generate(*p, density_of(*o)), *o); });
  return {cmd, p};
}

void add_generate(CLI::App* mesh) {
  auto* gen = mesh->add_subcommand("generate", "Generate a parametric panel mesh of the wetted surface");
  gen->require_subcommand(1);

  using S = SphereParameters;
  const auto [sphere, sphere_p] = add_shape<S>(gen, "sphere", "Sphere: floating hemisphere by default, any immersion via --centre-z",
                                               {{"--radius", &S::radius, "Radius, m"},
                                                {"--centre-z", &S::centre_z, "z of the centre, m (0: hemisphere; <= -radius: submerged)"}},
                                               generate_sphere);
  sphere->add_option("--waterline-grading", sphere_p->waterline_grading, "Rings closer towards the waterline: 0 even in polar angle, 1 cosine spacing")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  using C = CylinderParameters;
  add_shape<C>(gen, "cylinder", "Vertical truncated circular cylinder", {{"--radius", &C::radius, "Radius, m"}, {"--draft", &C::draft, "Draft, m"}},
               generate_cylinder);
  using B = BoxParameters;
  add_shape<B>(gen, "box", "Rectangular barge centred on the origin",
               {{"--length", &B::length, "Length, m"}, {"--beam", &B::beam, "Beam, m"}, {"--draft", &B::draft, "Draft, m"}}, generate_box);

  auto sw = std::make_shared<SwathParameters>();
  auto sw_o = std::make_shared<GenerateOptions>();
  auto* swath = gen->add_subcommand("swath", "Twin-hull SWATH (defaults: SWATH-B, Keane et al. 1991)");
  swath->add_option("--hull-length", sw->hull_length, "Lower-hull length, m")->capture_default_str();
  auto* diameter = swath->add_option("--hull-diameter", sw->hull_diameter, "Lower-hull diameter, m (default: from --displacement)");
  swath->add_option("--displacement", sw->target_displacement, "Target displaced volume, m^3")
      ->capture_default_str()
      ->excludes(diameter);
  swath->add_option("--nose-length", sw->nose_length, "Nose taper length, m")->capture_default_str();
  swath->add_option("--tail-length", sw->tail_length, "Tail taper length, m")->capture_default_str();
  swath->add_option("--nose-shape", sw->nose_shape, "ellipsoidal | parabolic | conical")->capture_default_str();
  swath->add_option("--tail-shape", sw->tail_shape, "ellipsoidal | parabolic | conical")->capture_default_str();
  swath->add_option("--spacing", sw->hull_spacing, "Hull spacing centre to centre, m")->capture_default_str();
  swath->add_option("--draft", sw->draft, "Draft, m")->capture_default_str();
  swath->add_option("--strut-length", sw->strut_length, "Strut length at the waterline, m")->capture_default_str();
  swath->add_option("--strut-thickness", sw->strut_thickness, "Strut thickness, m")->capture_default_str();
  swath->add_option("--strut-end-length", sw->strut_end_length, "Length of each tapered strut end, m")->capture_default_str();
  swath->add_option("--strut-end-shape", sw->strut_end_shape, "elliptic | parabolic")->capture_default_str();
  swath->add_option("--strut-x-offset", sw->strut_x_offset, "Strut centre forward of the hull centre, m")->capture_default_str();
  add_common(swath, *sw_o);
  swath->callback([=] {
    if (sw->hull_diameter > 0) sw->target_displacement = 0;
    const GeneratedSwath g = generate_swath(*sw, density_of(*sw_o));
    std::ostringstream s;
    s << "SWATH hull diameter " << g.hull_diameter << " m, displacement " << g.displacement << " m^3";
    log_info(s.str());
    write_generated(g.mesh, *sw_o);
  });
}

void add_info(CLI::App* mesh) {
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* info = mesh->add_subcommand("info", "Panel count, size, quality, symmetry, watertightness and hydrostatics");
  info->add_option("FILE", *file, "Mesh file (.gdf, .dat, .stl)")->required();
  info->add_flag("--json", *json, "JSON on stdout");
  info->callback([=] {
    Mesh m = read_mesh_file(*file, {false, false});
    const PreparationReport prep = prepare_wetted_mesh(m, *file, false);  // report holes, do not fail on them
    const int flipped = prep.normals_flipped;
    const auto& holes = prep.open_edges;
    const MeshQuality q = mesh_quality(m);
    const BoundingBox box = bounding_box(m);
    const Symmetry sym = detect_symmetry(m);
    const Hydrostatics h = compute_hydrostatics(m);
    nlohmann::json j = mesh_quality_json(q);
    j.update(hydrostatics_json(h));
    j["file"] = *file;
    j["bounding_box"] = {{"min", to_json(box.min)}, {"max", to_json(box.max)}};
    j["symmetry"] = {{"about_x0", sym.about_x0}, {"about_y0", sym.about_y0}, {"stored_half", m.symmetry.any()}};
    j["watertight"] = holes.empty();
    j["open_edges"] = holes.size();
    if (!holes.empty()) j["first_open_edge"] = {to_json(holes[0].a), to_json(holes[0].b)};
    j["normals_flipped"] = flipped;
    j["normals"] = flipped == 0 ? "into the fluid" : "fixed: " + std::to_string(flipped) + " pointed into the body";
    if (*json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    print_table(std::cout, *file, j);
  });
}

void add_convert(CLI::App* mesh) {
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto binary = std::make_shared<bool>(false);
  auto expand = std::make_shared<bool>(false);
  auto* convert = mesh->add_subcommand("convert", "Convert a mesh between formats (by extension)");
  convert->add_option("IN", *in, "Input mesh (.gdf, .dat, .stl)")->required();
  convert->add_option("OUT", *out, "Output mesh (.gdf, .dat, .stl, .vtk)")->required();
  convert->add_flag("--binary", *binary, "Binary STL");
  convert->add_flag("--expand-symmetry", *expand, "Write the full mesh of a half/quarter mesh");
  convert->callback([=] {
    const Mesh m = read_mesh_file(*in, {*expand, true});
    MeshWriteOptions w;
    w.stl_binary = *binary;
    write_mesh_file(m, *out, w);
    log_info("wrote " + *out + ": " + std::to_string(m.faces.size()) + " panels");
  });
}

}  // namespace

void add_mesh_commands(CLI::App& app) {
  auto* mesh = app.add_subcommand("mesh", "Generate, inspect and convert panel meshes");
  mesh->require_subcommand(1);
  add_generate(mesh);
  add_info(mesh);
  add_convert(mesh);
}

}  // namespace seaload::cli
