// The settings of summary.json, derived from the parsed study (one source: what runs is what is
// written, and the hydrodynamic cache key hashes the same).
#include <cmath>

#include "seaload/study/study.hpp"

namespace fs = std::filesystem;

namespace seaload {

namespace {

nlohmann::json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json length_or_inf(Real v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json("inf"); }

template <class Value>
nlohmann::json modal_json(const std::vector<std::pair<std::string, Value>>& values) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [mode, v] : values) out[mode] = std::vector<Real>(v.data(), v.data() + v.size());
  return out;
}

nlohmann::json region_json(const std::vector<HalfSpace>& region) {
  nlohmann::json out = nlohmann::json::array();
  for (const HalfSpace& h : region) out.push_back({{"point", vec_json(h.point)}, {"normal", vec_json(h.normal)}});
  return out;
}

nlohmann::json spectrum_json(const SpectrumRequest& r) {
  return {{"type", enum_name(r.type)}, {"hs", r.hs}, {"period", r.period}, {"period_kind", period_name(r.period_kind)}, {"gamma", r.gamma}};
}

struct Paths {
  fs::path base;
  std::string operator()(const fs::path& p) const { return p.lexically_relative(base).generic_string(); }
};

nlohmann::json generator_json(const VesselDefinition& v) {
  nlohmann::json g = {{"shape", v.generator}};
  if (v.density.target_panels) g["panels"] = v.density.target_panels;
  else g["panel_size"] = v.density.panel_size;
  if (v.generator == "sphere") {
    g.update({{"radius", v.sphere.radius}, {"centre_z", v.sphere.centre_z}, {"lid", v.sphere.lid}});
  } else if (v.generator == "cylinder") {
    g.update({{"radius", v.cylinder.radius}, {"draft", v.cylinder.draft}, {"lid", v.cylinder.lid}});
  } else if (v.generator == "box") {
    g.update({{"length", v.box.length}, {"beam", v.box.beam}, {"draft", v.box.draft}, {"lid", v.box.lid}});
  } else {
    const SwathParameters& p = v.swath;
    g.update({{"hull_length", p.hull_length}, {"hull_diameter", p.hull_diameter}, {"target_displacement", p.target_displacement},
              {"nose_length", p.nose_length}, {"tail_length", p.tail_length}, {"nose_shape", p.nose_shape}, {"tail_shape", p.tail_shape},
              {"hull_spacing", p.hull_spacing}, {"draft", p.draft}, {"strut_length", p.strut_length},
              {"strut_thickness", p.strut_thickness}, {"strut_end_length", p.strut_end_length},
              {"strut_end_shape", p.strut_end_shape}, {"strut_x_offset", p.strut_x_offset}});
  }
  return g;
}

nlohmann::json mass_json(const MassModel& m) {
  nlohmann::json out;
  if (!m.items.empty()) {
    out["items"] = nlohmann::json::array();
    for (const MassItem& it : m.items) out["items"].push_back({{"name", it.name}, {"mass", it.mass}, {"position", vec_json(it.position)}});
  } else {
    if (m.radii_of_gyration) out["radii_of_gyration"] = vec_json(*m.radii_of_gyration);
    if (!m.inertia_about_cog.isZero()) out["inertia"] = matrix_json(m.inertia_about_cog);
  }
  out["mass"] = m.mass ? nlohmann::json(*m.mass) : nlohmann::json("rho * displaced volume");
  out["cog"] = vec_json(m.centre_of_gravity);
  return out;
}

nlohmann::json vessel_json(const VesselDefinition& v, const Paths& rel) {
  nlohmann::json out = {{"name", v.name}};
  if (!v.mesh_file.empty()) out["mesh"] = rel(v.mesh_file);
  else out["generator"] = generator_json(v);
  if (v.mass) out["mass"] = mass_json(*v.mass);
  return out;
}

nlohmann::json environment_json(const EnvironmentSettings& e, const Paths& rel) {
  nlohmann::json out = {{"spectrum", enum_name(e.spectrum)},
                        {"gamma", e.gamma},
                        {"contour_method", enum_name(e.contour_method)},
                        {"contour_return_periods_years", e.return_periods_years},
                        {"sea_state_hours", e.sea_state_hours},
                        {"spreading_directions", e.spreading_directions}};
  if (!e.scatter.empty()) out["scatter"] = rel(e.scatter);
  if (!e.joint_model.empty()) out["joint_model"] = e.joint_model_file.empty() ? e.joint_model : rel(e.joint_model_file);
  out["spreading"] = !e.spreading ? "none" : e.spreading->kind == SpreadingKind::cos_2s ? "cos2s" : "cosn";
  if (e.spreading) out["spreading_exponent"] = e.spreading->exponent;
  for (const SpectrumRequest& r : e.spectra) out["spectra"].push_back(spectrum_json(r));
  return out;
}

nlohmann::json statistics_json(const StatisticsSettings& s, const Paths& rel) {
  nlohmann::json out = {{"headings", s.headings_file.empty() ? std::string("uniform") : rel(s.headings_file)}};
  for (const fs::path& r : s.raos) out["raos"].push_back(rel(r));
  if (!s.responses.empty()) out["responses"] = s.responses;
  if (!s.speeds_file.empty()) out["speeds"] = rel(s.speeds_file);
  if (s.level.probability) out["probability"] = *s.level.probability;
  if (s.level.return_period_years) out["return_period_years"] = *s.level.return_period_years;
  return out;
}

nlohmann::json hydrodynamics_json(const HydrodynamicsSettings& h, Real depth, const Paths& rel) {
  if (!h.database.empty()) {
    nlohmann::json out = {{"database", rel(h.database)}, {"wamit_length", h.wamit_length}, {"depth", length_or_inf(depth)}};
    if (h.rotation_center) out["rotation_center"] = vec_json(*h.rotation_center);
    if (h.frequency_column) out["frequency_column"] = enum_name(*h.frequency_column);
    return out;
  }
  return {{"omega", h.omega}, {"headings_deg", h.headings_deg}, {"depth", length_or_inf(depth)}, {"lid", h.lid},
          {"symmetry", h.symmetry}, {"solver_surface", h.solver_surface}, {"formulation", enum_name(h.formulation)},
          {"max_memory_gib", h.max_memory_gib}, {"forward_speed", enum_name(h.forward_speed)}, {"compare_forward_speed", h.compare_forward_speed}};
}

nlohmann::json responses_json(const ResponsesSettings& r) {
  nlohmann::json out = {{"roll_damping_fraction", r.roll_damping_fraction}};
  if (r.external_stiffness.size()) out["external_stiffness"] = matrix_json(r.external_stiffness);
  if (r.external_damping.size()) out["external_damping"] = matrix_json(r.external_damping);
  for (const ResponsePoint& p : r.requests.points) {
    out["points"].push_back({{"name", p.name}, {"position", vec_json(p.position)}, {"quantities", p.quantities}});
    if (!p.modal_displacement.empty()) out["points"].back()["modal_displacement"] = modal_json(p.modal_displacement);
  }
  for (const CutRequest& c : r.requests.cuts) {
    out["cuts"].push_back({{"name", c.cut.name}, {"point", vec_json(c.cut.plane.point)}, {"normal", vec_json(c.cut.plane.normal)},
                           {"bounds", region_json(c.cut.bounds)}, {"components", c.components}});
    if (!c.modal_loads.empty()) out["cuts"].back()["modal_loads"] = modal_json(c.modal_loads);
    out["cuts"].back()["moment_reference"] = vec_json(c.moment_reference.value_or(c.cut.plane.point));
    out["cuts"].back()["non_dimensional"] = c.non_dimensional;
  }
  for (const StressRequest& s : r.requests.stresses) {
    nlohmann::json entry{{"name", s.name}};
    if (!s.modal_stress.empty()) entry["modal_stress"] = modal_json(s.modal_stress);
    for (const auto& [name, sea] : r.stress_sea_states)
      if (name == s.name) entry["sea_state"] = spectrum_json(sea);
    for (const auto& [name, position] : r.stress_positions)
      if (name == s.name) entry["position"] = vec_json(position);
    out["stresses"].push_back(entry);
  }
  for (const SpectrumRequest& sea : r.von_mises_sea_states) out["von_mises_sea_states"].push_back(spectrum_json(sea));
  return out;
}

nlohmann::json viscous_json(const ViscousSettings& v) {
  nlohmann::json out = {{"strip_length", v.strip_length}, {"linearization", enum_name(v.linearization)}, {"wave_amplitude", v.wave_amplitude}};
  if (v.linearization == DragLinearization::Kind::sea_state) out["sea_state"] = spectrum_json(v.sea_state);
  for (const DragComponent& d : v.components)
    out["components"].push_back({{"name", d.name}, {"cd_vertical", d.cd_vertical}, {"cd_lateral", d.cd_lateral}, {"region", region_json(d.region)}});
  return out;
}

nlohmann::json modes_json(const ModesSettings& m, const Paths& rel) {
  std::vector<Real> a, c, b;
  for (const StructuralMode& s : m.structure) a.push_back(s.mass), c.push_back(s.stiffness), b.push_back(s.damping);
  return {{"shapes", rel(m.shapes)}, {"generalized_mass", a}, {"generalized_stiffness", c}, {"generalized_damping", b}};
}

nlohmann::json structure_json(const StructureSettings& m, const Paths& rel) {
  nlohmann::json out = {{"deck", rel(m.deck)}, {"modes", m.modes.distortion_modes}};
  if (m.damping_ratio.size() == 1) {
    out["damping_ratio"] = m.damping_ratio.front();
  } else {
    out["damping_ratios"] = m.damping_ratio;
  }
  out["max_frequency"] = m.modes.max_frequency_rad_s ? nlohmann::json(*m.modes.max_frequency_rad_s) : nlohmann::json("none");
  out["mapping_distance"] = m.mapping_distance ? nlohmann::json(*m.mapping_distance) : nlohmann::json("a tenth of the hull's length");
  if (!m.reference_source.empty())
    out["reference"] = {{"source", m.reference_source}, {"dry_natural_frequency", m.reference_dry}, {"wet_natural_frequency", m.reference_wet}};
  return out;
}

nlohmann::json fin_json(const Fin& f) {
  return {{"name", f.name}, {"position", vec_json(f.position)}, {"area", f.area}, {"span", f.span}, {"sweep_deg", f.sweep_deg},
          {"body_radius", f.body_radius}};
}

}  // namespace

nlohmann::json settings_json(const Study& st) {
  const Paths rel{st.file.parent_path()};
  nlohmann::json out = {{"seaload_study", study_schema_version}, {"name", st.name}, {"description", st.description}};
  const HydrostaticsOptions& h = st.hydrostatics;
  out["hydrostatics"] = {{"rho", h.water.density}, {"g", h.water.gravity}};
  if (st.environment) out["environment"] = environment_json(*st.environment, rel);
  if (st.statistics) out["statistics"] = statistics_json(*st.statistics, rel);
  if (!st.vessel) return out;
  out["vessel"] = vessel_json(*st.vessel, rel);
  out["hydrostatics"]["reference_point"] = vec_json(h.reference_point);
  out["hydrostatics"]["reference_point_is"] = st.reference_point_given ? "given" : (st.vessel->mass ? "cog" : "origin");
  if (st.hydrodynamics) out["hydrodynamics"] = hydrodynamics_json(*st.hydrodynamics, h.water.depth, rel);
  if (st.responses) out["responses"] = responses_json(*st.responses);
  out["speeds"] = {{"knots", st.speeds_kn},
                   {"encounter_grid", enum_name(st.encounter_grid.method)},
                   {"encounter_grid_tolerance", st.encounter_grid.tolerance}};
  if (st.viscous) out["viscous"] = viscous_json(*st.viscous);
  if (st.modes) out["modes"] = modes_json(*st.modes, rel);
  if (st.structure) out["structure"] = structure_json(*st.structure, rel);
  for (const Fin& f : st.fins) out["fins"].push_back(fin_json(f));
  for (const CheckSettings& c : st.checks) {
    out["checks"].push_back({{"name", c.name}, {"result", c.result}});
    if (c.below) out["checks"].back()["below"] = *c.below;
    if (c.above) out["checks"].back()["above"] = *c.above;
  }
  if (st.design) {
    out["design"] = {{"responses", st.design->responses}, {"duration_hours", st.design->duration_hours}, {"fractile", st.design->fractile},
                     {"probability", st.design->probability}, {"return_periods_years", st.design->return_periods_years},
                     {"polars", st.design->polars}, {"polar_statistic", enum_name(st.design->polar_statistic)},
                     {"polar_heading_step_deg", st.design->polar_heading_step_deg}};
    for (const DesignSettings::Map& m : st.design->maps)
      out["design"]["maps"].push_back({{"response", m.response}, {"heading_deg", m.heading_deg}, {"speed_kn", m.speed_kn},
                                       {"statistic", enum_name(m.statistic)}});
    for (const SpectrumRequest& r : st.design->sea_states) out["design"]["sea_states"].push_back(spectrum_json(r));
  }
  if (st.operability) {
    const OperabilitySettings& o = *st.operability;
    nlohmann::json& j = out["operability"];
    j = {{"speeds_kn", o.speeds_kn}, {"speed_probabilities", o.speed_probabilities}, {"heading_step_deg", o.heading_step_deg}};
    if (!o.criteria_table.empty()) j["criteria_table"] = rel(o.criteria_table), j["category"] = o.category;
    if (o.vessel_length) j["vessel_length"] = *o.vessel_length;
    for (const OperabilitySettings::Criterion& c : o.criteria) {
      nlohmann::json k = {{"name", c.criterion.name}, {"response", c.criterion.response}, {"statistic", enum_name(c.criterion.statistic)}};
      if (c.table_limit.empty()) k["limit"] = c.criterion.limit; else k["table_limit"] = c.table_limit;
      if (c.threshold) k["threshold"] = *c.threshold;
      if (c.threshold_velocity) k["threshold_velocity"] = *c.threshold_velocity;
      j["criteria"].push_back(k);
    }
  }
  for (const Study& v : st.variants) {
    nlohmann::json set = nlohmann::json::object();
    for (const auto& [key, value] : v.variant_settings) set[key] = value;
    out["sweep"].push_back({{"name", v.variant_name}, {"set", set}});
  }
  for (const SearchSettings& s : st.searches) {
    nlohmann::json j = {{"name", s.name}, {"response", s.response}, {"statistic", enum_name(s.statistic)}, {"sea_state", enum_name(s.sea_state)},
                        {"heading_deg", {s.heading_from_deg, s.heading_to_deg}}, {"speed_kn", {s.speed_from_kn, s.speed_to_kn}},
                        {"duration_hours", s.duration_hours}, {"fractile", s.fractile}, {"algorithm", enum_name(s.options.global)},
                        {"polish", enum_name(s.options.polish)}, {"evaluations", s.options.global_evaluations},
                        {"polish_evaluations", s.options.polish_evaluations}};
    if (s.allowable) j["allowable"] = *s.allowable;
    if (s.sea_state == SearchSeaState::fixed)
      j["sea_state_spectrum"] = spectrum_json(s.fixed_sea_state);
    else
      j["return_period_years"] = s.return_period_years;
    out["search"].push_back(j);
  }
  return out;
}

}  // namespace seaload
