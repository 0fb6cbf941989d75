#include "seaload/study/study.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/core/names.hpp"
#include "seaload/core/parse.hpp"
#include "study/result_path.hpp"
#include "seaload/report/page.hpp"
#include "study/schema.hpp"

namespace fs = std::filesystem;

namespace seaload {

namespace {

using detail::Range;
using detail::Section;

MassItem read_mass_item(Section& s) {
  MassItem it;
  it.name = s.string_or("name", s.name());
  it.mass = s.number("mass", Range::positive());
  const auto position = s.optional_vec3("position");
  if (!position) throw InputError("missing required key 'position' in [" + s.name() + "] ([x, y, z] in m)", s.where());
  it.position = *position;
  const auto radii = s.optional_vec3("radii_of_gyration");
  const auto inertia = s.optional_mat3("inertia");
  if (radii && inertia) s.fail("inertia", "and 'radii_of_gyration' cannot both be given");
  if (radii) it.inertia_about_own_cog = inertia_from_radii_of_gyration(it.mass, *radii);
  if (inertia) it.inertia_about_own_cog = *inertia;
  s.finish();
  return it;
}

MassModel read_mass(Section& s) {
  MassModel m;
  auto items = s.array_of_tables("items");
  const auto mass = s.optional_number("mass", Range::positive());
  const auto cog = s.optional_vec3("cog");
  const auto radii = s.optional_vec3("radii_of_gyration");
  const auto inertia = s.optional_mat3("inertia");
  if (!items.empty()) {
    for (const char* key : {"mass", "cog", "radii_of_gyration", "inertia"})
      if (s.has(key)) s.fail(key, "cannot be given together with [[" + s.name() + ".items]]: the totals come from the items");
    for (Section& item : items) m.items.push_back(read_mass_item(item));
    const MassProperties total = combine_mass_items(m.items);
    m.mass = total.mass;
    m.centre_of_gravity = total.centre_of_gravity;
    m.inertia_about_cog = total.inertia_about_cog;
  } else {
    if (!cog) throw InputError("missing required key 'cog' in [" + s.name() + "] (centre of gravity [x, y, z] in m)", s.where());
    if (radii && inertia) s.fail("inertia", "and 'radii_of_gyration' cannot both be given");
    for (int i = 0; radii && i < 3; ++i)
      if (!((*radii)[i] > 0)) s.fail("radii_of_gyration", "must be three positive lengths");
    m.mass = mass;
    m.centre_of_gravity = *cog;
    m.radii_of_gyration = radii;
    if (inertia) m.inertia_about_cog = *inertia;
  }
  s.finish();
  return m;
}

void read_generator(Section& g, VesselDefinition& v) {
  const std::string shape = g.string_or("shape", "", {"sphere", "cylinder", "box", "swath"});
  if (shape.empty()) throw InputError("missing required key 'shape' in [" + g.name() + "] (sphere, cylinder, box or swath)", g.where());
  v.generator = shape;
  const auto panels = g.optional_integer("panels", Range::between(4, 200000));
  const auto size = g.optional_number("panel_size", Range::positive());
  if (panels && size) g.fail("panel_size", "and 'panels' cannot both be given");
  v.density.target_panels = panels.value_or(size ? 0 : 1000);
  v.density.panel_size = size.value_or(0);
  const Range pos = Range::positive();
  // Each shape reads its own keys; the keys of the other shapes are unknown for it.
  auto num = [&](const char* key, Real& field, Range range) {
    field = g.number_or(key, field, range);
  };
  auto flag = [&](const char* key, bool& field) {
    field = g.boolean_or(key, field);
  };
  if (shape == "sphere") {
    num("radius", v.sphere.radius, pos);
    num("centre_z", v.sphere.centre_z, Range::any());
    flag("lid", v.sphere.lid);
  } else if (shape == "cylinder") {
    num("radius", v.cylinder.radius, pos);
    num("draft", v.cylinder.draft, pos);
    flag("lid", v.cylinder.lid);
  } else if (shape == "box") {
    num("length", v.box.length, pos);
    num("beam", v.box.beam, pos);
    num("draft", v.box.draft, pos);
    flag("lid", v.box.lid);
  } else {
    SwathParameters& p = v.swath;
    num("hull_length", p.hull_length, pos);
    num("hull_diameter", p.hull_diameter, Range::non_negative());
    num("target_displacement", p.target_displacement, Range::non_negative());
    num("nose_length", p.nose_length, pos);
    num("tail_length", p.tail_length, pos);
    p.nose_shape = g.string_or("nose_shape", p.nose_shape, {"ellipsoidal", "parabolic", "conical"});
    p.tail_shape = g.string_or("tail_shape", p.tail_shape, {"ellipsoidal", "parabolic", "conical"});
    num("hull_spacing", p.hull_spacing, pos);
    num("draft", p.draft, pos);
    num("strut_length", p.strut_length, pos);
    num("strut_thickness", p.strut_thickness, pos);
    num("strut_end_length", p.strut_end_length, pos);
    p.strut_end_shape = g.string_or("strut_end_shape", p.strut_end_shape, {"elliptic", "parabolic"});
    num("strut_x_offset", p.strut_x_offset, Range::any());
    if (p.hull_diameter > 0 && g.has("target_displacement"))
      g.fail("target_displacement", "and a non-zero 'hull_diameter' cannot both be given");
    if (p.hull_diameter > 0) p.target_displacement = 0;
  }
  g.finish();
}

fs::path existing_file(Section& s, const std::string& key, const std::string& value, const fs::path& base) {
  const fs::path p = fs::absolute(base / value).lexically_normal();
  if (!fs::is_regular_file(p)) s.fail(key, "names '" + p.string() + "', which does not exist");
  return p;
}

SpectrumRequest read_spectrum_request(Section& sp) {
  SpectrumRequest r;
  const auto type = sp.optional_string("type", enum_names<SpectrumType>());
  if (!type) throw InputError("missing required key 'type' in [" + sp.name() + "] (" + list_of_names(enum_names<SpectrumType>()) + ")", sp.where());
  r.type = enum_from_string<SpectrumType>(*type, "type");
  r.hs = sp.number("hs", Range::positive());
  const auto tp = sp.optional_number("tp", Range::positive()), tz = sp.optional_number("tz", Range::positive()),
             t1 = sp.optional_number("t1", Range::positive());
  if ((tp ? 1 : 0) + (tz ? 1 : 0) + (t1 ? 1 : 0) != 1)
    throw InputError("[" + sp.name() + "] needs exactly one of 'tp', 'tz', 't1' (s)", sp.where());
  r.period = tp ? *tp : tz ? *tz : *t1;
  r.period_kind = tp ? PeriodKind::peak : tz ? PeriodKind::zero_crossing : PeriodKind::mean;
  if ((r.type == SpectrumType::torsethaugen || r.type == SpectrumType::pierson_moskowitz) && !tp)
    sp.fail("tp", "is the period the " + *type + " spectrum takes");
  r.gamma = sp.number_or("gamma", 3.3, Range::non_negative());
  sp.finish();
  return r;
}

EnvironmentSettings read_environment(Section& e, const fs::path& base) {
  EnvironmentSettings env;
  if (auto scatter = e.optional_string("scatter")) {
    env.scatter = existing_file(e, "scatter", *scatter, base);
  }
  env.spectrum = e.enum_or("spectrum", env.spectrum);
  env.gamma = e.number_or("gamma", env.gamma, Range::non_negative());
  if (auto model = e.optional_string("joint_model")) {
    env.joint_model = *model;
    const auto names = predefined_joint_model_names();
    if (*model == "fit") {
      if (env.scatter.empty()) e.fail("joint_model", "= \"fit\" needs a 'scatter' diagram to fit to");
    } else if (std::find(names.begin(), names.end(), *model) == names.end()) {
      env.joint_model_file = existing_file(e, "joint_model", *model, base);
      read_joint_model(env.joint_model_file);  // reject a bad model file now, not after other stages ran
    }
  }
  env.contour_method = e.enum_or("contour_method", env.contour_method);
  for (Real y : e.number_array("contour_return_periods_years", Range::positive())) env.return_periods_years.push_back(y);
  if (!env.return_periods_years.empty() && env.joint_model.empty())
    e.fail("contour_return_periods_years", "needs a 'joint_model' to draw contours of");
  env.sea_state_hours = e.number_or("sea_state_hours", 0.0, Range::non_negative());
  const std::string spreading = e.string_or("spreading", "none", {"none", "cos2s", "cosn"});
  const Real exponent = e.number_or("spreading_exponent", 2.0, Range::positive());
  env.spreading_directions = e.integer_or("spreading_directions", 9, Range::between(1, 181));
  if (spreading != "none") env.spreading = Spreading{spreading == "cos2s" ? SpreadingKind::cos_2s : SpreadingKind::cos_n, exponent};
  for (Section& sp : e.array_of_tables("spectra")) env.spectra.push_back(read_spectrum_request(sp));
  e.finish();
  return env;
}

StatisticsSettings read_statistics(Section& s, const fs::path& base) {
  StatisticsSettings st;
  for (const std::string& r : s.string_array("raos")) st.raos.push_back(existing_file(s, "raos", r, base));
  st.responses = s.string_array("responses");
  if (st.raos.empty() && st.responses.empty())
    throw InputError("[statistics] needs 'raos = [\"FILE.csv\", ...]' (RAO tables per metre of wave amplitude) or 'responses = "
                     "[\"NAME\", ...]' (the study's own, the drag linearized in each sea state)", s.where());
  const std::string headings = s.string_or("headings", "uniform");
  if (headings != "uniform") st.headings_file = existing_file(s, "headings", headings, base);
  if (auto speeds = s.optional_string("speeds")) st.speeds_file = existing_file(s, "speeds", *speeds, base);
  DesignLevel& level = st.level;
  level.probability = s.optional_number("probability", {0.0, 1.0, true});
  level.return_period_years = s.optional_number("return_period_years", Range::positive());
  if (level.probability && level.return_period_years) s.fail("return_period_years", "and 'probability' cannot both be given");
  if (!level.probability && !level.return_period_years) level.probability = 1e-8;
  s.finish();
  return st;
}

HydrodynamicsSettings read_hydrodynamics(Section& s, const fs::path& base, Real& depth) {
  HydrodynamicsSettings h;
  if (auto file = s.optional_string("database")) {
    // A database from a file: the solver's settings do not apply.
    h.database = existing_file(s, "database", *file, base);
    const std::string ext = lowercase_extension(h.database);
    if (ext != "nc" && ext != "1" && ext != "2" && ext != "3" && ext != "hst")
      s.fail("database", "must be a NetCDF database (.nc) or WAMIT output (.1, .2, .3, .hst), found '" + *file + "'");
    h.wamit_length = s.number_or("wamit_length", 1.0, Range::positive());
    h.rotation_center = s.optional_vec3("rotation_center");
    if (s.has("frequency_column")) h.frequency_column = s.enum_or("frequency_column", FrequencyColumn::period);
    depth = s.number_or("depth", depth, Range::positive_or_infinite());
    s.finish();
    return h;
  }
  const int given = s.has("omega") + s.has("omega_range") + s.has("periods");
  if (given != 1)
    throw InputError("[hydrodynamics] needs exactly one of 'omega = [rad/s, ...]', 'omega_range = [from, to, count]' "
                     "or 'periods = [s, ...]'", s.where());
  if (s.has("omega")) h.omega = s.number_array("omega", Range::positive());
  if (s.has("periods"))
    for (Real t : s.number_array("periods", Range::positive())) h.omega.push_back(2 * pi / t);
  if (s.has("omega_range")) {
    const std::vector<Real> r = s.number_array("omega_range", Range::positive());
    if (r.size() != 3) s.fail("omega_range", "must be [from, to, count]");
    try {
      h.omega = evenly_spaced(r[0], r[1], r[2], "[from, to, count]");
    } catch (const InputError& e) {
      s.fail("omega_range", std::string("must be ") + e.what());
    }
  }
  if (h.omega.empty()) throw InputError("[hydrodynamics]: no frequencies given", s.where());
  std::sort(h.omega.begin(), h.omega.end());
  h.omega.erase(std::unique(h.omega.begin(), h.omega.end()), h.omega.end());
  if (s.has("headings_deg")) h.headings_deg = s.number_array("headings_deg", Range::between(-360, 360));
  if (h.headings_deg.empty()) s.fail("headings_deg", "must list at least one wave heading (deg, 180 = head seas)");
  // One direction twice (-90 and 270 alike) would give a RAO table with duplicate rows.
  for (size_t i = 0; i < h.headings_deg.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (std::abs(std::remainder(h.headings_deg[i] - h.headings_deg[j], 360.0)) < 1e-9)
        s.fail("headings_deg", "lists one wave direction twice: " + format_number(h.headings_deg[j]) + " and " + format_number(h.headings_deg[i]) + " deg");
  depth = s.number_or("depth", depth, Range::positive_or_infinite());  // m, or inf (the default)
  h.lid = s.boolean_or("lid", h.lid);
  h.symmetry = s.boolean_or("symmetry", h.symmetry);
  h.solver_surface = s.boolean_or("solver_surface", h.solver_surface);
  h.formulation = s.enum_or("formulation", h.formulation);
  if (h.formulation == BemFormulation::source && h.lid)
    s.fail("formulation", "'source' works without the lid only: add 'lid = false' (or use the potential formulation)");
  h.max_memory_gib = s.number_or("max_memory_gib", 0.0, Range::non_negative());
  h.forward_speed = s.enum_or("forward_speed", h.forward_speed);
  if (h.forward_speed == ForwardSpeedMethod::translating_pulsating && std::isfinite(depth))
    s.fail("forward_speed", "'translating-pulsating' is for deep water: leave out 'depth' (or use 'encounter')");
  h.compare_forward_speed = s.boolean_or("compare_forward_speed", h.compare_forward_speed);
  s.finish();
  return h;
}

HalfSpace read_half_space(Section& s) {
  HalfSpace h;
  const auto point = s.optional_vec3("point"), normal = s.optional_vec3("normal");
  if (!point) throw InputError("missing required key 'point' in [" + s.name() + "] ([x, y, z] in m)", s.where());
  if (!normal || !(normal->norm() > 0))
    throw InputError("[" + s.name() + "] needs a non-zero 'normal = [x, y, z]' (towards the part whose loads are given)", s.where());
  h.point = *point;
  h.normal = normal->normalized();
  return h;
}

// An array of half-spaces [[SECTION.key]] (point, normal each).
std::vector<HalfSpace> read_region(Section& s, const std::string& key) {
  std::vector<HalfSpace> region;
  for (Section& b : s.array_of_tables(key)) {
    region.push_back(read_half_space(b));
    b.finish();
  }
  return region;
}

// A table of N values per generalised mode, `MODE = [v1, ..., vN]`; empty when absent.
template <int N>
std::vector<std::pair<std::string, Eigen::Matrix<Real, N, 1>>> read_modal_values(Section& s, const std::string& key, const char* what) {
  std::vector<std::pair<std::string, Eigen::Matrix<Real, N, 1>>> values;
  auto t = s.optional_table(key);
  if (!t) return values;
  for (const std::string& mode : t->keys()) {
    const std::vector<Real> v = t->number_array(mode);
    if (v.size() != N) t->fail(mode, std::string("must list ") + (N == 6 ? "six " : "three ") + what + ", found " + std::to_string(v.size()));
    values.push_back({mode, Eigen::Map<const Eigen::Matrix<Real, N, 1>>(v.data())});
  }
  t->finish();
  if (values.empty()) s.fail(key, std::string("must give the ") + what + " of at least one generalised mode (MODE = [...])");
  return values;
}

// [[responses.points]], [[responses.cuts]] and [[responses.stresses]] have names that name files,
// unique among them.
class ResponseNames {
 public:
  void add(Section& t, const std::string& name) {
    if (name.empty() || name.find_first_of("/\\ ,") != std::string::npos)
      t.fail("name", "must be a plain name without spaces, commas or slashes (it names files), found '" + name + "'");
    if (!names_.insert(name).second) t.fail("name", "'" + name + "' is used twice in [responses]");
  }

 private:
  std::set<std::string> names_;
};

ResponsePoint read_point(Section& p, ResponseNames& names) {
  ResponsePoint pt;
  pt.name = p.string_or("name", "");
  names.add(p, pt.name);
  const auto at = p.optional_vec3("position");
  if (!at) throw InputError("missing required key 'position' in [" + p.name() + "] ([x, y, z] in m)", p.where());
  pt.position = *at;
  if (p.has("quantities")) pt.quantities = p.string_array("quantities");
  const std::vector<std::string>& valid = point_quantities();
  for (const std::string& q : pt.quantities)
    if (std::find(valid.begin(), valid.end(), q) == valid.end())
      p.fail("quantities", "has '" + q + "'; expected any of " + list_of_names(valid));
  pt.modal_displacement = read_modal_values<3>(p, "modal_displacement", "displacement components (ux, uy, uz in m per unit modal amplitude)");
  p.finish();
  return pt;
}

// A cut on a rigid body needs the parts' masses; with [structure] (`from_structure`) its loads are
// modal summations of the structural model's section loads.
CutRequest read_cut(Section& c, ResponseNames& names, const std::optional<MassModel>& mass, bool from_structure) {
  CutRequest request;
  Cut& cut = request.cut;
  cut.name = c.string_or("name", "");
  names.add(c, cut.name);
  cut.plane = read_half_space(c);
  if (c.has("components")) request.components = c.string_array("components");
  const std::vector<std::string>& valid = load_components();
  for (const std::string& k : request.components)
    if (std::find(valid.begin(), valid.end(), k) == valid.end()) c.fail("components", "has '" + k + "'; expected any of " + list_of_names(valid));
  cut.bounds = read_region(c, "bounds");
  request.moment_reference = c.optional_vec3("moment_reference");
  request.non_dimensional = c.boolean_or("non_dimensional", false);
  request.modal_loads = read_modal_values<6>(c, "modal_loads", "load components (Fx, Fy, Fz in N, Mx, My, Mz in N m per unit modal amplitude)");
  c.finish();
  if (request.modal_loads.empty() && !from_structure && (!mass || mass->items.empty()))
    throw InputError("[" + c.name() + "] needs the mass distribution: give the mass model as [[vessel.mass.items]]", c.where());
  return request;
}

ResponsesSettings read_responses(Section& s, const std::optional<MassModel>& mass, bool structure) {
  ResponsesSettings r;
  r.roll_damping_fraction = s.number_or("roll_damping_fraction", 0.0, Range::between(0, 1));
  if (auto k = s.optional_matrix("external_stiffness", 6)) r.external_stiffness = *k;
  if (auto b = s.optional_matrix("external_damping", 6)) r.external_damping = *b;
  ResponseNames names;
  for (Section& p : s.array_of_tables("points")) r.requests.points.push_back(read_point(p, names));
  for (Section& c : s.array_of_tables("cuts")) r.requests.cuts.push_back(read_cut(c, names, mass, structure));
  for (Section& t : s.array_of_tables("stresses")) {
    StressRequest request;
    request.name = t.string_or("name", "");
    names.add(t, request.name);
    request.modal_stress = read_modal_values<6>(t, "modal_stress", "stress components (sxx, syy, szz, txy, tyz, tzx in Pa per unit modal amplitude)");
    const auto position = t.optional_vec3("position");
    if (position && !request.modal_stress.empty()) t.fail("position", "and 'modal_stress' both give the stresses: give one");
    if (position) r.stress_positions.push_back({request.name, *position});
    if (request.modal_stress.empty() && !position)
      t.fail("modal_stress", "is required: MODE = [sxx, syy, szz, txy, tyz, tzx] per generalised mode, or 'position' = [x, y, z] in the [structure]'s model");
    if (auto sea = t.optional_table("sea_state")) r.stress_sea_states.push_back({request.name, read_spectrum_request(*sea)});
    t.finish();
    r.requests.stresses.push_back(request);
  }
  for (Section& sea : s.array_of_tables("von_mises_sea_states")) {
    if (r.requests.stresses.empty()) s.fail("von_mises_sea_states", "needs [[responses.stresses]] points to take the spatial mean over");
    r.von_mises_sea_states.push_back(read_spectrum_request(sea));
  }
  s.finish();
  return r;
}

ViscousSettings read_viscous(Section& s) {
  ViscousSettings v;
  v.strip_length = s.number_or("strip_length", 0.0, Range::non_negative());
  v.linearization = s.enum_or("linearization", v.linearization);
  v.wave_amplitude = s.number_or("wave_amplitude", 1.0, Range::positive());
  if (auto sea = s.optional_table("sea_state")) {
    v.sea_state = read_spectrum_request(*sea);
  } else if (v.linearization == DragLinearization::Kind::sea_state) {
    throw InputError("[viscous] linearization = \"sea_state\" needs a [viscous.sea_state] (type, hs, tp/tz/t1)", s.where());
  }
  for (Section& c : s.array_of_tables("components")) {
    DragComponent d;
    d.name = c.string_or("name", c.name());
    d.cd_vertical = c.number_or("cd_vertical", d.cd_vertical, Range::non_negative());
    d.cd_lateral = c.number_or("cd_lateral", d.cd_lateral, Range::non_negative());
    d.region = read_region(c, "region");
    c.finish();
    v.components.push_back(d);
  }
  if (v.components.empty()) v.components.push_back({"hull", {}, 1.0, 1.0});
  s.finish();
  return v;
}

ModesSettings read_modes(Section& s, const fs::path& base) {
  ModesSettings m;
  const auto file = s.optional_string("shapes");
  if (!file) throw InputError("[modes] needs 'shapes = \"FILE.csv\"' (x,y,z,NAME_ux,NAME_uy,NAME_uz,... at the panel centroids)", s.where());
  m.shapes = existing_file(s, "shapes", *file, base);
  const std::vector<GeneralizedMode> shapes = read_mode_shapes_csv(m.shapes);  // bad files refused now
  const std::vector<Real> a = s.number_array("generalized_mass", Range::positive()),
                          c = s.number_array("generalized_stiffness", Range::non_negative()),
                          b = s.number_array("generalized_damping", Range::non_negative());
  for (const auto& [key, v] : {std::pair{"generalized_mass", &a}, std::pair{"generalized_stiffness", &c}})
    if (v->size() != shapes.size())
      s.fail(key, "must give one value per mode of " + *file + " (" + std::to_string(shapes.size()) + "), found " + std::to_string(v->size()));
  if (!b.empty() && b.size() != shapes.size()) s.fail("generalized_damping", "must give one value per mode (or be left out: none)");
  for (size_t k = 0; k < shapes.size(); ++k) m.structure.push_back({shapes[k].name, a[k], c[k], b.empty() ? 0.0 : b[k]});
  s.finish();
  return m;
}

StructureSettings read_structure(Section& s, const fs::path& base) {
  StructureSettings m;
  const auto deck = s.optional_string("deck");
  if (!deck) throw InputError("[structure] needs 'deck = \"FILE.inp\"' (a CalculiX deck of the dry structure: nodes, elements, materials, sections in SI)", s.where());
  m.deck = existing_file(s, "deck", *deck, base);
  m.modes.distortion_modes = s.integer_or("modes", m.modes.distortion_modes, Range::between(1, 200));
  m.modes.max_frequency_rad_s = s.optional_number("max_frequency", Range::positive());
  if (s.has("damping_ratios")) {
    if (s.has("damping_ratio")) s.fail("damping_ratios", "and 'damping_ratio' both give the damping: give one");
    m.damping_ratio = s.number_array("damping_ratios", Range::between(0, 1));
    if (static_cast<int>(m.damping_ratio.size()) != m.modes.distortion_modes)
      s.fail("damping_ratios", "must give one ratio per distortion mode (" + std::to_string(m.modes.distortion_modes) + "), found " +
                                   std::to_string(m.damping_ratio.size()));
  } else {
    m.damping_ratio = {s.number_or("damping_ratio", m.damping_ratio.front(), Range::between(0, 1))};
  }
  m.mapping_distance = s.optional_number("mapping_distance", Range::positive());
  if (auto r = s.optional_table("reference")) {
    m.reference_source = r->string_or("source", "");
    if (m.reference_source.empty()) r->fail("source", "must name where the reference frequencies come from");
    m.reference_dry = r->number_array("dry_natural_frequency", Range::positive());
    m.reference_wet = r->number_array("wet_natural_frequency", Range::positive());
    r->finish();
  }
  s.finish();
  return m;
}

Fin read_fin(Section& s) {
  Fin f;
  f.name = s.string_or("name", s.name());
  const auto at = s.optional_vec3("position");
  if (!at) throw InputError("missing required key 'position' in [" + s.name() + "] (the fin's centre of pressure [x, y, z], m)", s.where());
  f.position = *at;
  f.area = s.number("area", Range::positive());
  f.span = s.number("span", Range::positive());
  f.sweep_deg = s.number_or("sweep_deg", 0.0, Range::between(0, 80));
  f.body_radius = s.number_or("body_radius", 0.0, Range::non_negative());
  s.finish();
  return f;
}

VesselDefinition read_vessel(Section& vessel, const std::string& study_name, const fs::path& base) {
  VesselDefinition v;
  v.name = vessel.string_or("name", study_name);
  const auto mesh = vessel.optional_string("mesh");
  auto generator = vessel.optional_table("generator");
  if (mesh && generator) vessel.fail("generator", "and 'mesh' cannot both be given: the vessel is either read or generated");
  if (!mesh && !generator) throw InputError("[vessel] needs 'mesh = \"FILE\"' or a [vessel.generator] section", vessel.where());
  if (mesh) v.mesh_file = existing_file(vessel, "mesh", *mesh, base);
  if (generator) read_generator(*generator, v);
  if (auto mass = vessel.optional_table("mass")) v.mass = read_mass(*mass);
  vessel.finish();
  return v;
}

// [hydrostatics]: the water's density and gravity, and the reference point (default: the CoG).
void read_hydrostatics(Section& top, Study& st) {
  HydrostaticsOptions& h = st.hydrostatics;
  if (auto hs = top.optional_table("hydrostatics")) {
    h.water.density = hs->number_or("rho", h.water.density, Range::positive());
    h.water.gravity = hs->number_or("g", h.water.gravity, Range::positive());
    if (auto ref = hs->optional_vec3("reference_point")) {
      h.reference_point = *ref;
      st.reference_point_given = true;
    }
    hs->finish();
  }
  if (!st.reference_point_given && st.vessel->mass) h.reference_point = st.vessel->mass->centre_of_gravity;
}

// The sections that apply to the responses: [speeds], [viscous], [[fins]].
void read_response_options(Section& top, Study& st) {
  if (auto sp = top.optional_table("speeds")) {
    if (!st.responses) throw InputError("[speeds] needs a [responses] section to apply to", sp->where());
    st.speeds_kn = sp->number_array("knots", Range::non_negative());
    if (st.speeds_kn.empty()) sp->fail("knots", "must list at least one speed (kn, 0 for zero speed)");
    st.encounter_grid.method = sp->enum_or("encounter_grid", st.encounter_grid.method);
    st.encounter_grid.tolerance = sp->number_or("encounter_grid_tolerance", st.encounter_grid.tolerance, {0.0, 0.1, true});
    sp->finish();
    std::sort(st.speeds_kn.begin(), st.speeds_kn.end());
    st.speeds_kn.erase(std::unique(st.speeds_kn.begin(), st.speeds_kn.end()), st.speeds_kn.end());
  }
  if (auto vs = top.optional_table("viscous")) {
    if (!st.responses) throw InputError("[viscous] needs a [responses] section to apply to", vs->where());
    st.viscous = read_viscous(*vs);
  }
  for (Section& f : top.array_of_tables("fins")) {
    if (!st.responses) throw InputError("[[fins]] needs a [responses] section to apply to", f.where());
    st.fins.push_back(read_fin(f));
  }
}

DesignSettings read_design(Section& s, const std::optional<EnvironmentSettings>& env) {
  DesignSettings d;
  d.responses = s.string_array("responses");
  if (d.responses.empty()) s.fail("responses", "must name the responses to tabulate (as in raos/, e.g. \"heave\")");
  d.duration_hours = s.number_or("duration_hours", 0.0, Range::non_negative());
  d.fractile = s.number_or("fractile", d.fractile, {0.0, 1.0, true});
  if (!(d.fractile < 1)) s.fail("fractile", "must be below 1");
  for (Section& sea : s.array_of_tables("sea_states")) d.sea_states.push_back(read_spectrum_request(sea));
  if (d.sea_states.empty()) throw InputError("[design] needs at least one [[design.sea_states]] (type, hs, tp/tz/t1, gamma)", s.where());
  d.polars = s.string_array("polars");
  d.polar_statistic = s.enum_or("polar_statistic", d.polar_statistic);
  d.polar_heading_step_deg = s.number_or("polar_heading_step_deg", d.polar_heading_step_deg, {0.0, 90.0, true});
  for (Section& m : s.array_of_tables("maps")) {
    DesignSettings::Map map;
    map.response = m.string_or("response", "");
    if (map.response.empty()) m.fail("response", "must name the response to map (as in raos/)");
    map.heading_deg = m.number("heading_deg");
    map.speed_kn = m.number_or("speed_kn", 0.0, Range::non_negative());
    map.statistic = m.enum_or("statistic", map.statistic);
    if (!env || env->scatter.empty()) m.fail("response", "a map over the Hs-T plane needs [environment] scatter (its range and period)");
    m.finish();
    d.maps.push_back(map);
  }
  d.probability = s.number_or("probability", d.probability, {0.0, 1.0, true});
  d.return_periods_years = s.number_array("return_periods_years", Range::positive());
  if (!d.return_periods_years.empty() && (!env || (env->scatter.empty() && env->joint_model.empty())))
    s.fail("return_periods_years", "needs [environment] scatter (long-term values) or joint_model (the contour-line method)");
  s.finish();
  return d;
}

// The statistic a criteria table's column limits: RMS for *_rms_*, Ochi's for slamming, the
// exceedance of a level for any other probability.
CriterionStatistic table_statistic(const std::string& column) {
  if (column.find("_rms_") != std::string::npos) return CriterionStatistic::rms;
  if (column.rfind("slamming", 0) == 0) return CriterionStatistic::slamming_probability;
  return CriterionStatistic::exceedance_probability;
}

// The height of the point whose relative motion a response is (NAME_relative_motion or
// NAME_disturbed_relative_motion), if any.
std::optional<Real> relative_motion_point_height(const Study& st, const std::string& response) {
  for (const ResponsePoint& p : st.responses->requests.points)
    if (response == p.name + "_relative_motion" || response == p.name + "_disturbed_relative_motion") return p.position.z();
  return std::nullopt;
}

OperabilitySettings read_operability(Section& s, const Study& st, const fs::path& base) {
  OperabilitySettings o;
  if (!st.environment || st.environment->scatter.empty())
    throw InputError("[operability] needs a scatter diagram: 'scatter' in [environment]", s.where());
  std::optional<CriteriaTable> table;
  if (auto file = s.optional_string("criteria_table")) {
    o.criteria_table = existing_file(s, "criteria_table", *file, base);
    try {
      table = read_criteria_table(o.criteria_table);
    } catch (const InputError& e) {
      s.fail("criteria_table", e.what());
    }
    o.category = s.string_or("category", "");
    if (o.category.empty() || !table->category.count(o.category)) {
      std::string known;
      for (const auto& [name, cells] : table->category) known += (known.empty() ? "'" : ", '") + name + "'";
      s.fail("category", "must name a row of the criteria table (" + known + ")");
    }
  }
  o.vessel_length = s.optional_number("vessel_length", Range::positive());
  o.speeds_kn = s.number_array("speeds_kn", Range::non_negative());
  if (o.speeds_kn.empty()) o.speeds_kn = st.speeds_kn;
  if (!std::is_sorted(o.speeds_kn.begin(), o.speeds_kn.end()) || std::adjacent_find(o.speeds_kn.begin(), o.speeds_kn.end()) != o.speeds_kn.end())
    s.fail("speeds_kn", "must increase");
  if (o.speeds_kn.back() > st.speeds_kn.back())
    s.fail("speeds_kn", "must lie within the study's speeds ([speeds] knots up to " + format_number(st.speeds_kn.back()) + " kn)");
  o.speed_probabilities = s.number_array("speed_probabilities", Range::between(0, 1));
  if (!o.speed_probabilities.empty()) {
    Real sum = 0;
    for (Real p : o.speed_probabilities) sum += p;
    if (o.speed_probabilities.size() != o.speeds_kn.size() || std::abs(sum - 1) > 1e-6)
      s.fail("speed_probabilities", "must give one probability per speed of speeds_kn, summing to 1");
  }
  o.heading_step_deg = s.number_or("heading_step_deg", o.heading_step_deg, {0.0, 90.0, true});
  for (Section& c : s.array_of_tables("criteria")) {
    OperabilitySettings::Criterion k;
    k.where = c.where();
    OperabilityCriterion& r = k.criterion;
    r.response = c.string_or("response", "");
    if (r.response.empty()) c.fail("response", "must name the response the criterion limits (as in raos/, e.g. \"bridge_acceleration_z\")");
    k.table_limit = c.string_or("table_limit", "");
    if (!k.table_limit.empty()) {
      if (!table) c.fail("table_limit", "needs [operability] criteria_table and category to take the limit from");
      if (c.has("statistic") || c.has("limit")) c.fail(c.has("limit") ? "limit" : "statistic", "is the table's when table_limit is given");
      try {
        criteria_table_limit(*table, o.category, k.table_limit, 100, 9.81);  // the column and cell checked here
      } catch (const InputError& e) {
        c.fail("table_limit", e.what());
      }
      r.statistic = table_statistic(k.table_limit);
      r.source = "NORDFORSK table " + o.criteria_table.filename().string() + ", " + o.category + ", " + k.table_limit;
    } else {
      r.statistic = c.enum_or("statistic", r.statistic);
      const bool probability = is_probability(r.statistic);
      const bool percent = r.statistic == CriterionStatistic::motion_sickness_incidence;
      r.limit = c.number("limit", probability ? Range{0.0, 1.0, true} : percent ? Range{0.0, 100.0, true} : Range::positive());
      if (probability && !(r.limit < 1)) c.fail("limit", "a probability must be below 1");
      if (percent && !(r.limit < 100)) c.fail("limit", "a motion sickness incidence must be below 100 %");
      r.source = c.string_or("source", "study");
    }
    k.threshold = c.optional_number("threshold", Range::non_negative());
    k.threshold_velocity = c.optional_number("threshold_velocity", Range::non_negative());
    const bool needs_level = is_probability(r.statistic);
    if (needs_level && !k.threshold) {
      const auto z = relative_motion_point_height(st, r.response);
      if (!z) c.fail("threshold", "a probability criterion needs the level the response must exceed (m), or a point's relative motion (its height)");
      k.threshold = std::abs(*z);
    }
    if (!needs_level && (k.threshold || k.threshold_velocity)) c.fail(k.threshold ? "threshold" : "threshold_velocity", "applies to probability criteria only");
    if (r.statistic != CriterionStatistic::slamming_probability && k.threshold_velocity) c.fail("threshold_velocity", "applies to slamming_probability only");
    r.threshold = k.threshold.value_or(0);
    r.name = c.string_or("name", "");
    c.finish();
    o.criteria.push_back(k);
  }
  if (o.criteria.empty()) throw InputError("[operability] needs at least one [[operability.criteria]] (response, table_limit or statistic and limit)", s.where());
  s.finish();
  return o;
}

// [[search]]: its ranges and budgets checked here (before any evaluation), its response against
// the study's responses when it runs.
SearchSettings read_search(Section& s, const Study& st) {
  SearchSettings r;
  r.where = s.where();
  r.name = s.string_or("name", "");
  if (r.name.empty()) s.fail("name", "must name the search (its log is search_NAME.csv)");
  if (r.name.find_first_of("/\\") != std::string::npos) s.fail("name", "must not contain a path separator, found '" + r.name + "'");
  r.response = s.string_or("response", "");
  if (r.response.empty()) s.fail("response", "must name the response to maximise (as in raos/, e.g. \"centreplane_Mx\")");
  r.statistic = s.enum_or("statistic", r.statistic);
  r.allowable = s.optional_number("allowable", Range::positive());
  r.sea_state = s.enum_or("sea_state", r.sea_state);
  if (r.sea_state == SearchSeaState::fixed) {
    auto sea = s.optional_table("sea_state_spectrum");
    if (!sea) s.fail("sea_state", "\"fixed\" needs its sea state in [search.sea_state_spectrum] (type, hs, tp/tz/t1, gamma)");
    r.fixed_sea_state = read_spectrum_request(*sea);
  } else if (r.sea_state == SearchSeaState::scatter) {
    if (!st.environment || st.environment->scatter.empty())
      s.fail("sea_state", "\"scatter\" searches the scatter diagram's populated cells: it needs 'scatter' in [environment]");
  } else {
    if (!st.environment || st.environment->joint_model.empty())
      s.fail("sea_state", "\"" + std::string(enum_name(r.sea_state)) + "\" needs a joint Hs-T model: 'joint_model' in [environment]");
    r.return_period_years = s.number("return_period_years", Range::positive());
  }
  auto range = [&](const char* key, Real from, Real to, Range allowed) {
    const std::vector<Real> v = s.number_array(key, allowed);
    if (v.empty()) return std::pair{from, to};
    if (v.size() != 2 || v[0] > v[1]) s.fail(key, "must be [from, to] with from <= to");
    return std::pair{v[0], v[1]};
  };
  std::tie(r.heading_from_deg, r.heading_to_deg) = range("heading_deg", 0, 180, Range::between(0.0, 360.0));
  std::tie(r.speed_from_kn, r.speed_to_kn) = range("speed_kn", st.speeds_kn.front(), st.speeds_kn.back(), Range::non_negative());
  r.duration_hours = s.number_or("duration_hours", 0.0, Range::non_negative());
  r.fractile = s.number_or("fractile", r.fractile, {0.0, 1.0, true});
  if (!(r.fractile < 1)) s.fail("fractile", "must be below 1");
  r.options.global = s.enum_or("algorithm", r.options.global);
  r.options.polish = s.enum_or("polish", r.options.polish);
  r.options.global_evaluations = s.integer_or("evaluations", r.options.global_evaluations, Range::between(1.0, 100000.0));
  r.options.polish_evaluations = s.integer_or("polish_evaluations", r.options.polish_evaluations, Range::between(1.0, 100000.0));
  s.finish();
  return r;
}

// [[checks]]: the path's syntax checked here, its keys against the results after the run.
CheckSettings read_check(Section& s) {
  CheckSettings c;
  c.where = s.where();
  c.name = s.string_or("name", "");
  if (c.name.empty()) s.fail("name", "must name the check (it is shown pass or fail under this name)");
  c.result = s.string_or("result", "");
  if (c.result.empty()) s.fail("result", "must give the path of a result in summary.json, e.g. \"hydrostatics.volume\"");
  try {
    detail::parse_result_path(c.result);
  } catch (const InputError& e) {
    s.fail("result", e.message());
  }
  c.below = s.optional_number("below");
  c.above = s.optional_number("above");
  if (c.below.has_value() == c.above.has_value()) s.fail(c.below ? "above" : "below", "a check needs exactly one of 'below' and 'above'");
  s.finish();
  return c;
}

// What needs generalised modes needs a [modes] or [structure] section; stress positions need the
// [structure]'s model.
void check_modal_requests(const Study& st) {
  if (st.statistics && !st.statistics->responses.empty() && !st.responses)
    throw InputError("[statistics] responses = [...] names the study's own responses: it needs a [responses] section");
  if (st.responses && !st.structure && !st.responses->stress_positions.empty())
    throw InputError("[[responses.stresses]] '" + st.responses->stress_positions.front().first +
                     "' gives a 'position' in the structural model, but the study has no [structure] (else give 'modal_stress')");
  if (!st.responses || st.modes || st.structure) return;
  const ResponseRequests& r = st.responses->requests;
  if (!r.stresses.empty()) throw InputError("[[responses.stresses]] '" + r.stresses.front().name + "' needs generalised modes: a [modes] or [structure] section");
  for (const CutRequest& c : r.cuts)
    if (!c.modal_loads.empty()) throw InputError("[[responses.cuts]] '" + c.cut.name + "' gives modal_loads but the study has no [modes]");
  for (const ResponsePoint& p : r.points)
    if (!p.modal_displacement.empty())
      throw InputError("[[responses.points]] '" + p.name + "' gives modal_displacement but the study has no [modes]");
}

// What the translating-pulsating forward speed and the comparison of the methods apply to: the
// [speeds] above 0, the RAOs alone (a panel solve per encounter frequency met: the searches,
// polars and operability evaluate any heading and speed on the encounter-frequency grid).
void check_forward_speed(const Section& top, const Study& st) {
  if (!st.hydrodynamics || !st.hydrodynamics->database.empty()) return;
  const HydrodynamicsSettings& h = *st.hydrodynamics;
  const bool tp = h.forward_speed == ForwardSpeedMethod::translating_pulsating;
  if (!tp && !h.compare_forward_speed) return;
  const std::string what = tp ? "forward_speed = \"translating-pulsating\"" : "compare_forward_speed = true";
  if (!st.responses || st.speeds_kn.back() == 0)
    throw InputError("[hydrodynamics] " + what + " applies to the motions at speed: it needs [responses] and a [speeds] speed above 0", top.where("hydrodynamics"));
  if (!st.searches.empty() || st.operability || (st.design && !st.design->polars.empty()))
    throw InputError("[hydrodynamics] " + what + ": the [[search]], [operability] and [design] polars take any heading and speed from the "
                     "encounter-frequency grid; with the translating-pulsating source (a panel solve per encounter frequency met) a study "
                     "gives the [speeds] RAOs only: leave those sections out",
                     top.where("hydrodynamics"));
  for (const ResponsePoint& p : st.responses->requests.points)
    for (const std::string& q : p.quantities)
      if (q.rfind("disturbed_", 0) == 0)
        throw InputError("[[responses.points]] '" + p.name + "': " + q + " at speed needs the encounter-frequency grid (the disturbed surface "
                         "of the translating-pulsating source is not computed): leave it out with [hydrodynamics] " + what,
                         top.where("hydrodynamics"));
}

// The sections of a study with a vessel.
void read_vessel_sections(Section& top, Section& vessel, Study& st, const fs::path& base) {
  st.vessel = read_vessel(vessel, st.name, base);
  if (auto hd = top.optional_table("hydrodynamics")) st.hydrodynamics = read_hydrodynamics(*hd, base, st.hydrostatics.water.depth);
  if (auto rs = top.optional_table("responses")) {
    if (!st.hydrodynamics) throw InputError("[responses] needs a [hydrodynamics] section (the database they come from)", rs->where());
    if (!st.vessel->mass) throw InputError("[responses] needs the vessel's mass model: [vessel.mass]", rs->where());
    st.responses = read_responses(*rs, st.vessel->mass, top.has("structure"));
  }
  read_response_options(top, st);
  if (top.has("modes") && top.has("structure"))
    throw InputError("[structure] and [modes] both give generalised modes: give one", top.where("structure"));
  if (auto md = top.optional_table("modes")) {
    if (!st.hydrodynamics || !st.hydrodynamics->database.empty())
      throw InputError("[modes] needs a [hydrodynamics] section that solves (the modes' radiation)", md->where());
    st.modes = read_modes(*md, base);
  }
  if (auto sd = top.optional_table("structure")) {
    if (!st.hydrodynamics || !st.hydrodynamics->database.empty())
      throw InputError("[structure] needs a [hydrodynamics] section that solves (its modes' radiation)", sd->where());
    st.structure = read_structure(*sd, base);
  }
  check_modal_requests(st);
  if (auto d = top.optional_table("design")) {
    if (!st.responses) throw InputError("[design] tabulates the study's responses: it needs a [responses] section", d->where());
    st.design = read_design(*d, st.environment);
  }
  if (auto o = top.optional_table("operability")) {
    if (!st.responses) throw InputError("[operability] limits the study's responses: it needs a [responses] section", o->where());
    st.operability = read_operability(*o, st, base);
  }
  for (Section& s : top.array_of_tables("search")) {
    if (!st.responses) throw InputError("[[search]] maximises one of the study's responses: it needs a [responses] section", s.where());
    st.searches.push_back(read_search(s, st));
    for (size_t k = 0; k + 1 < st.searches.size(); ++k)
      if (st.searches[k].name == st.searches.back().name) s.fail("name", "'" + st.searches.back().name + "' names another search too");
  }
  check_forward_speed(top, st);
  read_hydrostatics(top, st);
}

// seaload_study, name and description.
void read_header(Section& top, Study& st, const std::string& source) {
  const auto schema = top.optional_integer("seaload_study");
  if (!schema) throw InputError("missing 'seaload_study = " + std::to_string(study_schema_version) + "' (the schema version)", {source, 1, 1});
  if (*schema != study_schema_version)
    top.fail("seaload_study", "is " + std::to_string(*schema) + ", this seaload reads version " + std::to_string(study_schema_version));
  const auto name = top.optional_string("name");
  if (!name || name->empty()) throw InputError("missing required key 'name' (names the report folder)", {source, 1, 1});
  if (name->find_first_of("/\\") != std::string::npos || *name == "." || *name == "..")
    top.fail("name", "must be a plain folder name, found '" + *name + "'");
  st.name = *name;
  st.description = top.string_or("description", "");
}

}  // namespace

namespace {

Study study_from_table(const toml::table& root, const fs::path& file, const std::string& source, bool allow_sweep);

// Sets `value` at a dotted path of the study's tables ("vessel.generator.hull_spacing"; a number
// indexes an array of tables, "fins.0.area"); the table holding it must exist.
void set_at_path(toml::table& root, const std::string& path, const toml::node& value, const std::string& variant) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  auto fail = [&](const std::string& why) { throw InputError("[[sweep]] '" + variant + "': set \"" + path + "\": " + why); };
  if (parts.empty() || std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) fail("an empty key");
  toml::table* table = &root;
  for (size_t k = 0; k + 1 < parts.size(); ++k) {
    toml::node* next = table->get(parts[k]);
    if (!next) fail("the study has no '" + parts[k] + "'");
    if (toml::array* a = next->as_array()) {
      if (k + 2 >= parts.size() || parts[k + 1].find_first_not_of("0123456789") != std::string::npos)
        fail("'" + parts[k] + "' is a list: give the entry's index (from 0) after it");
      const size_t i = std::stoul(parts[++k]);
      if (i >= a->size() || !(*a)[i].is_table()) fail("'" + parts[k - 1] + "' has no table at index " + parts[k]);
      table = (*a)[i].as_table();
    } else if (toml::table* t = next->as_table()) {
      table = t;
    } else {
      fail("'" + parts[k] + "' is a value, not a table");
    }
  }
  table->insert_or_assign(parts.back(), value);
}

// [[sweep]]: each variant a copy of the study with its `set` values (the sweep itself left out),
// loaded as a study of its own so its errors show before anything runs.
std::vector<Study> read_sweep(const toml::table& root, const Study& base, const fs::path& file, const std::string& source) {
  std::vector<Study> variants;
  Section top(root, "", source);
  std::set<std::string> names;
  for (Section& v : top.array_of_tables("sweep")) {
    const std::string name = v.string_or("name", "");
    if (name.empty() || name.find_first_of("/\\") != std::string::npos || name == "." || name == "..")
      v.fail("name", "must name the variant, a plain folder name (its report is variants/NAME)");
    if (!names.insert(name).second) v.fail("name", "'" + name + "' names another variant too");
    const toml::node* set = root["sweep"].as_array()->get(variants.size());
    const toml::table* values = set->as_table()->get_as<toml::table>("set");
    if (!values || values->empty()) v.fail("set", "must give the values that make the variant, e.g. set = { \"fins.0.area\" = 10.0 }");
    v.accept("set");
    v.finish();
    toml::table copy = root;
    copy.erase("sweep");
    for (const auto& [key, value] : *values) set_at_path(copy, std::string(key.str()), value, name);
    try {
      variants.push_back(study_from_table(copy, file, source, false));
    } catch (const InputError& e) {
      throw InputError("[[sweep]] '" + name + "': " + e.message(), e.where());
    }
    variants.back().variant_name = name;
    for (const auto& [key, value] : *values) {
      std::ostringstream text;
      value.visit([&](auto&& n) { text << n; });
      variants.back().variant_settings.push_back({std::string(key.str()), text.str()});
    }
  }
  (void)base;
  return variants;
}

Study study_from_table(const toml::table& root, const fs::path& file, const std::string& source, bool allow_sweep) {
  Study st;
  st.file = fs::absolute(file);
  const fs::path base = st.file.parent_path();
  Section top(root, "", source);
  read_header(top, st, source);
  if (auto env = top.optional_table("environment")) st.environment = read_environment(*env, base);
  if (auto stats = top.optional_table("statistics")) {
    st.statistics = read_statistics(*stats, base);
    if (!st.environment || st.environment->scatter.empty())
      throw InputError("[statistics] needs a scatter diagram: 'scatter' in [environment]", stats->where());
  }
  for (Section& c : top.array_of_tables("checks")) {
    st.checks.push_back(read_check(c));
    for (size_t k = 0; k + 1 < st.checks.size(); ++k)
      if (st.checks[k].name == st.checks.back().name) c.fail("name", "'" + st.checks.back().name + "' names another check too");
  }
  if (auto vessel = top.optional_table("vessel")) {
    read_vessel_sections(top, *vessel, st, base);
  } else {
    if (!st.environment) throw InputError("a study needs a [vessel] or an [environment] section", {source, 1, 1});
    for (const char* section : {"hydrostatics", "hydrodynamics", "responses", "speeds", "viscous", "fins", "modes", "structure", "design", "operability", "search"}) {
      if (top.has(section)) throw InputError("[" + std::string(section) + "] needs a [vessel] to apply to", top.where(section));
      top.accept(section);
    }
  }
  if (allow_sweep && top.has("sweep")) {
    st.variants = read_sweep(root, st, file, source);
  }
  top.accept("sweep");
  top.finish();
  st.settings = settings_json(st);
  return st;
}

}  // namespace

Study load_study(const fs::path& file) {
  const std::string source = file.string();
  if (!fs::is_regular_file(file)) throw InputError("study file not found", {source});
  toml::table root;
  try {
    root = toml::parse_file(source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(std::string(e.description()), {source, static_cast<int>(b.line), static_cast<int>(b.column)});
  }
  return study_from_table(root, file, source, true);
}

}  // namespace seaload
