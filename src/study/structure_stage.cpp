// The generalised modes of a study: [modes]' shapes at the panel centroids, or the [structure]'s
// dry modes from CalculiX mapped onto the panels (mass-normalised: a = 1, c = omega^2,
// b = 2 zeta omega), with the dry frequencies, the mode shapes on the hull and ccx's run in the
// report.
#include <algorithm>
#include <cmath>

#include "seaload/core/numerics.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/mesh/operations.hpp"
#include "seaload/structure/modes_files.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

namespace fs = std::filesystem;

namespace {

Real largest_extent(const std::vector<Vec3>& points) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<Real>::infinity()), hi = -lo;
  for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).maxCoeff();
}

// The deck in SI units, as the study: its size and mass within a factor 2 of the hull's and the
// mass model's (a deck in millimetres or tonnes is off by 10^3).
void check_units(const DryModes& dry, const StudyContext& ctx, const fs::path& deck) {
  const Mesh full = expand_symmetry(*ctx.mesh);
  const Real hull = largest_extent(full.vertices), structure = largest_extent(dry.node_position);
  if (!(structure > 0.5 * hull && structure < 2 * hull))
    throw InputError("the structural model spans " + format_number(structure, 4) + " m, the hull " + format_number(hull, 4) +
                         " m: the deck must be the same vessel in metres (SI units)",
                     {deck.string()});
  const Real mass = ctx.mass->mass;
  if (!(dry.total_mass > 0.5 * mass && dry.total_mass < 2 * mass))
    throw InputError("the structural model's mass is " + format_number(dry.total_mass, 4) + " kg, the vessel's mass model " + format_number(mass, 4) +
                         " kg ([vessel.mass]): the deck must carry the vessel's mass in SI units (densities in kg/m^3, masses in kg)",
                     {deck.string()});
}

// The mesh with each vertex moved by the mode's displacement there, scaled so that the largest is
// `largest` (m).
Mesh deformed(const Mesh& full, const GeneralizedMode& mode, Real largest) {
  Mesh out = full;
  const std::vector<Vec3> u = mode.field(full.vertices);
  Real biggest = 0;
  for (const Vec3& v : u) biggest = std::max(biggest, v.norm());
  for (size_t v = 0; v < u.size(); ++v) out.vertices[v] += largest / biggest * u[v];
  return out;
}

void structure_from_ccx(StudyContext& ctx) {
  const StructureSettings& ss = *ctx.study.structure;
  ctx.input(ss.deck, "structural model (CalculiX deck)");
  const fs::path run = ctx.report.file("structure");
  auto dry = std::make_shared<const DryModes>(run_calculix_modes(ss.deck, ss.modes, run / "ccx"));
  check_units(*dry, ctx, ss.deck);
  const Mesh full = expand_symmetry(*ctx.mesh);
  const Real length = waterline_length(*ctx.mesh), distance = ss.mapping_distance.value_or(0.1 * length);
  std::vector<Vec3> centroids;
  for (const PanelGeometry& p : panel_geometries(full, full.faces)) centroids.push_back(p.centroid);
  Table table{{{"mode", ""}, {"dry natural frequency", "rad/s"}, {"generalised mass", "kg m^2"}, {"generalised stiffness", "kg m^2/s^2"},
               {"generalised damping", "kg m^2/s"}},
              {}};
  nlohmann::json& r = ctx.results["structure"];
  for (size_t m = 0; m < dry->modes.size(); ++m) {
    if (dry->modes[m].rigid) continue;
    const std::string name = "mode" + std::to_string(m + 1);
    GeneralizedMode g{name, {}, {}, [dry, m, distance](const std::vector<Vec3>& p) { return mode_displacement_at(*dry, m, p, distance); }};
    g.field(centroids);  // a mode the panels cannot take is refused now, before the solve
    const Real omega = dry->modes[m].natural_frequency;
    const Real zeta = ss.damping_ratio.size() == 1 ? ss.damping_ratio.front() : ss.damping_ratio.at(ctx.structural_modes.size());
    ctx.structural_modes.push_back({name, 1.0, omega * omega, 2 * zeta * omega});
    const StructuralMode& s = ctx.structural_modes.back();
    table.rows.push_back({name, format_number(omega, 4), format_number(s.mass, 4), format_number(s.stiffness, 4), format_number(s.damping, 4)});
    r["dry_modes"].push_back({{"mode", name}, {"natural_frequency_rad_s", omega}, {"generalized_mass", s.mass},
                              {"generalized_stiffness", s.stiffness}, {"generalized_damping", s.damping}});
    // The mode on the hull, its largest displacement a twentieth of the hull's length.
    const Mesh shape = deformed(full, g, 0.05 * length);
    write_mesh_file(shape, run / (name + ".vtk"));
    plot_mesh_views(mesh_polygons(shape, shape.faces), {}, name + ", " + format_number(omega, 4) + " rad/s dry (displacements exaggerated)",
                    run / (name + ".png"));
    ctx.modes.push_back(std::move(g));
  }
  write_modes_csv(run / "modes.csv", *dry);
  write_mode_shapes_csv(run / "mode_shapes.csv", *dry);
  write_modes_vtk(run / "modes.vtk", *dry);
  r["structural_mass_kg"] = dry->total_mass;
  r["vessel_mass_kg"] = ctx.mass->mass;
  r["mapping_distance_m"] = distance;
  ctx.dry_modes = dry;
  ctx.mapping_distance = distance;

  ctx.page.heading("Structure");
  ctx.page.paragraph(HtmlText("The dry structure's free-free modes by CalculiX (ccx) from " + ss.deck.filename().string() + ": " +
                              std::to_string(dry->node_id.size()) + " nodes, " + std::to_string(dry->elements.size()) + " elements, " +
                              format_number(dry->total_mass, 4) + " kg (the mass model: " + format_number(ctx.mass->mass, 4) +
                              " kg). The six rigid-body modes are left to the rigid-body equations; the distortion modes are mass-normalised "
                              "(generalised mass 1, stiffness ω², damping 2ζω with ζ = " +
                              (ss.damping_ratio.size() == 1 ? format_number(ss.damping_ratio.front(), 3) : std::string("each mode's")) +
                              ") and move each panel with the nearest beam section (rigidly) or shell element (within " +
                              format_number(distance, 3) + " m). ccx's deck, results and log are in ")
                     << html_link("structure/ccx/", "structure/ccx") << "; the shapes in " << html_link("structure/modes.vtk", "structure/modes.vtk")
                     << " (the structure) and structure/modeN.vtk (the hull) for ParaView.");
  ctx.page.table(table);
  for (const GeneralizedMode& g : ctx.modes) ctx.page.figure("structure/" + g.name + ".png", g.name + " on the hull");
}

}  // namespace

void run_structure_stage(StudyContext& ctx) {
  const Study& st = ctx.study;
  if (st.modes) {
    ctx.input(st.modes->shapes, "mode shapes");
    ctx.modes = read_mode_shapes_csv(st.modes->shapes);
    ctx.structural_modes = st.modes->structure;
    return;
  }
  structure_from_ccx(ctx);
}

}  // namespace seaload::detail
