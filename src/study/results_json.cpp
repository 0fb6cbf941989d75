#include "seaload/study/results_json.hpp"

namespace seaload {

nlohmann::json to_json(const Mat6& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json to_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json hydrostatics_json(const Hydrostatics& h) {
  return {{"volume", h.volume},
          {"volume_estimates", to_json(h.volume_estimates)},
          {"centre_of_buoyancy", to_json(h.centre_of_buoyancy)},
          {"wetted_area", h.wetted_area},
          {"waterplane_area", h.waterplane_area},
          {"waterplane_centroid", {h.waterplane_centroid.x(), h.waterplane_centroid.y()}},
          {"waterplane_inertia_transverse", h.waterplane_inertia_transverse},
          {"waterplane_inertia_longitudinal", h.waterplane_inertia_longitudinal},
          {"waterplane_product", h.waterplane_product},
          {"bm_transverse", h.bm_transverse},
          {"bm_longitudinal", h.bm_longitudinal},
          {"rho", h.water.density},
          {"g", h.water.gravity},
          {"reference_point", to_json(h.reference_point)},
          {"restoring_matrix", to_json(h.buoyancy_restoring)}};
}

nlohmann::json mesh_quality_json(const MeshQuality& q) {
  return {{"panels", q.panels},         {"triangles", q.triangles},
          {"quads", q.quads},           {"lid_panels", q.lid_panels},
          {"components", q.components}, {"panel_area", {{"min", q.min_area}, {"median", q.median_area}, {"max", q.max_area}}},
          {"aspect_ratio", {{"min", q.min_aspect_ratio}, {"max", q.max_aspect_ratio}}},
          {"max_warp", q.max_warp}};
}

nlohmann::json stability_json(const Stability& s, const MassProperties& m) {
  return {{"mass", m.mass},
          {"cog", to_json(m.centre_of_gravity)},
          {"gm_transverse", s.gm_transverse},
          {"gm_longitudinal", s.gm_longitudinal},
          {"mass_imbalance", s.mass_imbalance},
          {"cog_cob_offset", {s.cog_cob_offset.x(), s.cog_cob_offset.y()}},
          {"restoring_matrix", to_json(s.restoring)},
          {"mass_matrix", to_json(s.mass_matrix)}};
}

}  // namespace seaload
