// The vessel stage: its mesh (read or generated), quality, hydrostatics and stability.
#include <iomanip>

#include "seaload/mesh/io.hpp"
#include "seaload/study/results_json.hpp"
#include "seaload/core/files.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

std::vector<Polygon3> mesh_polygons(const Mesh& m, const std::vector<Face>& faces) {
  std::vector<Polygon3> out;
  for (const Face& f : faces) {
    Polygon3 p;
    for (int k = 0; k < corner_count(f); ++k) p.push_back(m.vertices[f[k]]);
    out.push_back(p);
  }
  return out;
}

namespace {

struct Row {
  std::string quantity;
  Real value;
  std::string unit;  // label markup
};

std::vector<Row> hydrostatics_rows(const Hydrostatics& h, const std::optional<Stability>& s, const std::optional<MassProperties>& m) {
  std::vector<Row> rows = {
      {"volume", h.volume, "m^3"},
      {"volume_from_x_nx", h.volume_estimates.x(), "m^3"},
      {"volume_from_y_ny", h.volume_estimates.y(), "m^3"},
      {"volume_from_z_nz", h.volume_estimates.z(), "m^3"},
      {"displacement_mass", h.water.density * h.volume, "kg"},
      {"centre_of_buoyancy_x", h.centre_of_buoyancy.x(), "m"},
      {"centre_of_buoyancy_y", h.centre_of_buoyancy.y(), "m"},
      {"centre_of_buoyancy_z", h.centre_of_buoyancy.z(), "m"},
      {"wetted_area", h.wetted_area, "m^2"},
      {"waterplane_area", h.waterplane_area, "m^2"},
      {"waterplane_centroid_x", h.waterplane_centroid.x(), "m"},
      {"waterplane_centroid_y", h.waterplane_centroid.y(), "m"},
      {"waterplane_inertia_transverse", h.waterplane_inertia_transverse, "m^4"},
      {"waterplane_inertia_longitudinal", h.waterplane_inertia_longitudinal, "m^4"},
      {"bm_transverse", h.bm_transverse, "m"},
      {"bm_longitudinal", h.bm_longitudinal, "m"},
  };
  if (s && m) {
    rows.push_back({"mass", m->mass, "kg"});
    rows.push_back({"cog_x", m->centre_of_gravity.x(), "m"});
    rows.push_back({"cog_y", m->centre_of_gravity.y(), "m"});
    rows.push_back({"cog_z", m->centre_of_gravity.z(), "m"});
    rows.push_back({"gm_transverse", s->gm_transverse, "m"});
    rows.push_back({"gm_longitudinal", s->gm_longitudinal, "m"});
    rows.push_back({"mass_imbalance", s->mass_imbalance, "-"});
  }
  const Mat6& C = s ? s->restoring : h.buoyancy_restoring;
  const Real negligible = 1e-12 * C.cwiseAbs().maxCoeff();  // round-off of coefficients that vanish by symmetry
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      if (std::abs(C(i, j)) <= negligible) continue;
      const bool rot_i = i >= 3, rot_j = j >= 3;
      const std::string unit = rot_i && rot_j ? "N m/rad" : (rot_i || rot_j) ? "N/rad" : "N/m";
      rows.push_back({"C" + std::to_string(i + 1) + std::to_string(j + 1), C(i, j), unit});
    }
  return rows;
}

void write_hydrostatics(StudyContext& ctx) {
  const auto rows = hydrostatics_rows(*ctx.hydrostatics, ctx.stability, ctx.mass);
  write_file_atomically(ctx.report.file("hydrostatics.csv"), [&](std::ostream& os) {
    os << "quantity,value,unit\n" << std::setprecision(12);
    for (const Row& r : rows) os << r.quantity << "," << r.value << "," << r.unit << "\n";
  });
  ctx.page.heading("Hydrostatics");
  ctx.page.paragraph(HtmlText("SI units; restoring coefficients about the reference point ")
                     << ctx.study.settings["hydrostatics"]["reference_point"].dump() << " m. Also as "
                     << html_link("hydrostatics.csv", "hydrostatics.csv") << ".");
  Table table{{{"quantity", ""}, {"value", ""}, {"unit", ""}}, {}};
  for (const Row& r : rows) table.rows.push_back({r.quantity, format_number(r.value), Html{html_label(r.unit)}});
  ctx.page.table(table);
}

}  // namespace

void run_vessel_stage(StudyContext& ctx) {
  const VesselDefinition& vessel = *ctx.study.vessel;
  ctx.mesh = build_vessel_mesh(vessel);
  const Mesh& mesh = *ctx.mesh;
  if (!vessel.mesh_file.empty()) ctx.input(vessel.mesh_file, "mesh");
  ctx.hydrostatics = compute_hydrostatics(mesh, ctx.study.hydrostatics);
  if (vessel.mass) {
    ctx.mass = resolve_mass(*vessel.mass, *ctx.hydrostatics);
    ctx.stability = compute_stability(*ctx.hydrostatics, *ctx.mass);
  }
  const MeshQuality q = mesh_quality(mesh);
  ctx.results["mesh"] = mesh_quality_json(q);
  const Symmetry sym = detect_symmetry(mesh);
  ctx.results["mesh"]["symmetry"] = {{"about_x0", sym.about_x0}, {"about_y0", sym.about_y0}};
  ctx.results["hydrostatics"] = hydrostatics_json(*ctx.hydrostatics);
  if (ctx.stability) ctx.results["stability"] = stability_json(*ctx.stability, *ctx.mass);

  write_mesh_file(mesh, ctx.report.file("mesh.vtk"));
  plot_mesh_views(mesh_polygons(mesh, mesh.faces), mesh_polygons(mesh, mesh.lid_faces), vessel.name + ": " + std::to_string(q.panels) + " panels",
                  ctx.report.file("mesh.png"));
  ctx.page.heading("Panel mesh");
  ctx.page.paragraph(HtmlText(std::to_string(q.panels) + " panels (" + std::to_string(q.quads) + " quadrilaterals, " +
                              std::to_string(q.triangles) + " triangles), " + std::to_string(q.components) +
                              " connected part(s); panel area " + format_number(q.min_area) + " to " + format_number(q.max_area))
                     << Html{" m&sup2;, aspect ratio up to "} << format_number(q.max_aspect_ratio) << ". Open "
                     << html_link("mesh.vtk", "mesh.vtk") << " in ParaView.");
  ctx.page.figure("mesh.png", "three views of the panel mesh");
  write_hydrostatics(ctx);
}

}  // namespace seaload::detail
