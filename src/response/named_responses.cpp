#include "seaload/response/named_responses.hpp"

#include <algorithm>
#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "response/cases.hpp"

namespace seaload {

namespace {

const char* const stress_names[6] = {"sxx", "syy", "szz", "txy", "tyz", "tzx"};

std::vector<NamedResponse> motion_responses(const MotionRaos& m) {
  std::vector<NamedResponse> out;
  for (size_t k = 0; k < m.dofs.size(); ++k) {
    // Generalised modes: their principal coordinate p per metre of wave (p's unit is the mode
    // shape's normalisation: kg^0.5 m for the structure's mass-normalised modes).
    const bool rotation = k >= 3 && k < 6, generalised = k >= 6;
    const char* unit = generalised ? "p/m" : rotation ? "rad/m" : "m/m";
    NamedResponse r{m.dofs[k], unit, generalised ? "p/m" : rotation ? "deg/m" : "m/m", rotation ? 180 / pi : 1.0, {}};
    for (const auto& xi : m.motion) r.value.push_back(xi.col(k));
    out.push_back(r);
  }
  return out;
}

// (i omega_e)^order per wave direction: the factor of a time derivative of that order.
Eigen::VectorXcd time_derivative(const MotionRaos& m, size_t f, int order) {
  Eigen::VectorXcd d(m.wave_direction.size());
  for (size_t h = 0; h < m.wave_direction.size(); ++h) d[h] = std::pow(Complex(0, encounter_frequency(m, f, h)), order);
  return d;
}

// The values of every generalised mode of the motions, in their order, from a by-name list.
template <class Value>
std::vector<Value> per_mode(const std::vector<std::pair<std::string, Value>>& values, const MotionRaos& m, const std::string& where) {
  std::vector<Value> out;
  for (size_t k = 6; k < m.dofs.size(); ++k) {
    auto it = std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.first == m.dofs[k]; });
    if (it == values.end()) throw InputError(where + " gives no values for generalised mode '" + m.dofs[k] + "'");
    out.push_back(it->second);
  }
  for (const auto& [name, v] : values)
    if (std::find(m.dofs.begin() + 6, m.dofs.end(), name) == m.dofs.end())
      throw InputError(where + " gives values for '" + name + "', which is not one of the generalised modes");
  return out;
}

// Where the disturbed surface at a point comes from for some motions: the motions' cases (from
// the encounter-frequency grid, its surface point `index`) or the point's own (at rest).
struct SurfaceSource {
  const detail::SolvedCases* cases = nullptr;
  size_t index = 0;
  const DisturbedSurface* at_rest = nullptr;
};

// Why no disturbed surface at p serves the motions m ("" when one does, in `source`).
std::string disturbed_unavailable(const MotionRaos& m, const ResponsePoint& p, SurfaceSource* source = nullptr) {
  const std::string what = "point '" + p.name + "': its disturbed relative motion";
  const bool from_grid = m.speed != 0 || !m.encounter_frequency.empty();
  if (from_grid) {
    const bool cases = m.solved && !m.solved->cases.empty() && !m.solved->cases.front().empty();
    const std::shared_ptr<const std::vector<Vec3>> points = cases ? m.solved->cases.front().front().potentials.surface_points : nullptr;
    for (size_t i = 0; points && i < points->size(); ++i)
      if (std::hypot((*points)[i].x() - p.position.x(), (*points)[i].y() - p.position.y()) <= 1e-9 * (1 + p.position.norm())) {
        if (source) *source = {m.solved.get(), i, nullptr};
        return "";
      }
    return what + " at speed needs motions from an encounter-frequency grid prepared with its point (surface_points)";
  }
  if (!p.disturbed) return what + " needs the disturbed surface there (disturbed_surface)";
  if (p.disturbed->diffraction.size() != m.omega.size() ||
      (!m.omega.empty() && p.disturbed->diffraction[0].size() != static_cast<long>(m.wave_direction.size())))
    return what + " is known at the database's frequencies and wave directions only";
  if (source) *source = {nullptr, 0, &*p.disturbed};
  return "";
}

// The scattered and radiated waves' elevation at the point per wave direction at frequency f,
// in the motions' frame (the cases' own conjugated back where they were met at negative
// encounter frequency: conj(e_D + E_R conj(xi))).
Eigen::VectorXcd disturbance_elevation(const MotionRaos& m, size_t f, const SurfaceSource& s) {
  if (s.at_rest) return s.at_rest->diffraction[f] + Complex(0, m.omega[f]) * (m.motion[f] * s.at_rest->radiation[f]);
  Eigen::VectorXcd eta(m.wave_direction.size());
  for (size_t h = 0; h < m.wave_direction.size(); ++h) {
    const detail::MotionCase& c = s.cases->cases[f][h];
    const Eigen::VectorXcd final_xi = m.motion[f].row(static_cast<long>(h)).transpose();
    const Eigen::VectorXcd xi = c.conjugated ? Eigen::VectorXcd(final_xi.conjugate()) : final_xi;
    const Complex e = c.potentials.surface_scattered[static_cast<long>(s.index)] +
                      (c.potentials.surface_radiated->row(static_cast<long>(s.index)) * xi).value();
    eta[static_cast<long>(h)] = c.conjugated ? std::conj(e) : e;
  }
  return eta;
}

// The point's quantities for motions m; a disturbed one only where its surface serves m.
std::vector<NamedResponse> point_responses(const MotionRaos& m, const ResponsePoint& p, Real g, Real depth) {
  std::vector<NamedResponse> out;
  // A flexible body's points move with its modes too.
  const std::vector<Vec3> modal = per_mode(p.modal_displacement, m, "point '" + p.name + "'");
  const char* axes[3] = {"x", "y", "z"};
  for (const std::string& q : p.quantities) {
    if (q == "disturbed_relative_motion" || q == "disturbed_relative_velocity") {
      const bool velocity = q == "disturbed_relative_velocity";
      SurfaceSource source;
      if (!disturbed_unavailable(m, p, &source).empty()) continue;
      NamedResponse r{p.name + "_" + q, velocity ? "m/s/m" : "m/m", velocity ? "m/s/m" : "m/m", 1.0, {}};
      for (size_t f = 0; f < m.omega.size(); ++f) {
        // eta_I + eta_D + sum_k xi_k eta_k - u_z.
        const Eigen::VectorXcd relative = relative_vertical_motion(m, f, p.position, g, depth, modal) + disturbance_elevation(m, f, source);
        r.value.push_back(relative.cwiseProduct(time_derivative(m, f, velocity ? 1 : 0)));
      }
      out.push_back(r);
      continue;
    }
    if (q == "relative_motion" || q == "relative_velocity") {
      const bool velocity = q == "relative_velocity";
      NamedResponse r{p.name + "_" + q, velocity ? "m/s/m" : "m/m", velocity ? "m/s/m" : "m/m", 1.0, {}};
      for (size_t f = 0; f < m.omega.size(); ++f)
        r.value.push_back(relative_vertical_motion(m, f, p.position, g, depth, modal).cwiseProduct(time_derivative(m, f, velocity ? 1 : 0)));
      out.push_back(r);
      continue;
    }
    // motion u, velocity i omega u, acceleration -omega^2 u.
    const int order = q == "motion" ? 0 : q == "velocity" ? 1 : 2;
    const char* units[3] = {"m/m", "m/s/m", "m/s2/m"};
    const char* plot_units[3] = {"m/m", "m/s/m", "m/s^2/m"};
    for (int a = 0; a < 3; ++a) {
      NamedResponse r{p.name + "_" + q + "_" + axes[a], units[order], plot_units[order], 1.0, {}};
      for (size_t f = 0; f < m.omega.size(); ++f)
        r.value.push_back(point_displacement(m, f, p.position, modal).col(a).cwiseProduct(time_derivative(m, f, order)));
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace

DisturbedSurface disturbed_surface(const BemSolver& solver, const HydroDatabase& db, const Vec3& point) {
  const PanelPotentials& pp = db.panels;
  if (pp.empty()) throw InputError("the disturbed surface needs the database's panel potentials (a seaload solve)");
  if (!detail::same_panels(solver, pp)) throw InputError("the disturbed surface needs the solver the database was solved with (its panels differ)");
  const Real g = db.water.gravity;
  const Vec3 x(point.x(), point.y(), 0.0);
  DisturbedSurface out;
  for (size_t f = 0; f < db.omega.size(); ++f) {
    const Real w = db.omega[f], k = wavenumber(w, g, db.water.depth);
    std::vector<IncidentWave> waves;
    for (Real b : db.wave_direction) waves.push_back({k, b, w});
    const Complex to_elevation(0, -w / g);
    out.diffraction.push_back(to_elevation * solver.field_potential(w, {x}, pp.diffraction[f], -solver.incident_normal_velocity(waves)).row(0).transpose());
    out.radiation.push_back(to_elevation * solver.field_potential(w, {x}, pp.radiation[f], solver.dof_normals().cast<Complex>()).row(0).transpose());
  }
  return out;
}

namespace {

// Per frequency, directions x 6: from the modal summation of the given values.
std::vector<Eigen::MatrixXcd> modal_rao(const MotionRaos& m, const std::vector<Vec6>& values, const std::string& what) {
  std::vector<Eigen::MatrixXcd> out;
  for (size_t f = 0; f < m.omega.size(); ++f) {
    const std::vector<StressVector> sum = modal_summation(m, f, values, what);
    Eigen::MatrixXcd rows(sum.size(), 6);
    for (size_t h = 0; h < sum.size(); ++h) rows.row(h) = sum[h].transpose();
    out.push_back(rows);
  }
  return out;
}

// The moments of loads about the cut's point p taken about r instead: M_r = M_p + (p - r) x F.
void move_moments(std::vector<Eigen::MatrixXcd>& loads, const Vec3& p, const Vec3& r) {
  const Eigen::Vector3cd arm = (p - r).cast<Complex>();
  for (Eigen::MatrixXcd& l : loads)
    for (Eigen::Index h = 0; h < l.rows(); ++h) {
      const Eigen::Vector3cd force = l.row(h).head<3>().transpose();
      l.row(h).tail<3>() += complex_cross(arm, force).transpose();
    }
}

// `prepared`: the cut's pressure-integration loads for the motions' cases (rigid bodies only).
std::vector<NamedResponse> cut_responses(const MotionRaos& m, const CutRequest& cut, const CutLoads* prepared, Real rho_g_volume,
                                         Real length) {
  // A flexible body's loads by modal summation (the rigid-body Newton of a part misses the elastic
  // inertia); a rigid one's by pressure integration over the part.
  const std::string what = "cut '" + cut.cut.name + "'";
  std::vector<Eigen::MatrixXcd> loads = prepared ? prepared->loads(m) : modal_rao(m, per_mode(cut.modal_loads, m, what), what);
  if (cut.moment_reference) move_moments(loads, cut.cut.plane.point, *cut.moment_reference);
  std::vector<NamedResponse> out;
  for (int c = 0; c < 6; ++c) {
    const std::string& component = load_components()[c];
    if (std::find(cut.components.begin(), cut.components.end(), component) == cut.components.end()) continue;
    const bool moment = c >= 3;
    NamedResponse r{cut.cut.name + "_" + component, moment ? "N m/m" : "N/m", moment ? "MN m/m" : "MN/m", 1e-6, {}};
    for (const auto& l : loads) r.value.push_back(l.col(c));
    out.push_back(r);
    if (!cut.non_dimensional) continue;
    // Keane et al. (1991), Table 3: forces over rho g V a / L, moments over rho g V a.
    const Real scale = 1 / (moment ? rho_g_volume : rho_g_volume / length);
    NamedResponse nd{r.name + "_nd", "1/m", "-", 1.0, {}};
    for (const auto& v : r.value) nd.value.push_back(scale * v);
    out.push_back(nd);
  }
  return out;
}

std::vector<NamedResponse> stress_responses(const MotionRaos& m, const StressRequest& point) {
  const std::string what = "stress point '" + point.name + "'";
  const std::vector<Eigen::MatrixXcd> sigma = modal_rao(m, per_mode(point.modal_stress, m, what), what);
  std::vector<NamedResponse> out;
  for (int c = 0; c < 6; ++c) {
    NamedResponse r{point.name + "_" + stress_names[c], "Pa/m", "MPa/m", 1e-6, {}};
    for (const auto& s : sigma) r.value.push_back(s.col(c));
    out.push_back(r);
  }
  return out;
}

}  // namespace

const std::vector<std::string>& point_quantities() {
  static const std::vector<std::string> q = {"motion", "velocity", "acceleration", "relative_motion", "relative_velocity",
                                             "disturbed_relative_motion", "disturbed_relative_velocity"};
  return q;
}

const std::vector<std::string>& load_components() {
  static const std::vector<std::string> c = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  return c;
}

ResponseSet::ResponseSet(const HydroDatabase& db, const MotionModel& model, const std::vector<MassItem>& mass_items,
                         ResponseRequests requests)
    : db_(db), model_(model), mass_items_(mass_items), requests_(std::move(requests)) {}

const CutLoads* ResponseSet::cut_loads(const MotionRaos& motions, size_t k) {
  if (motions.dofs.size() > 6) return nullptr;
  const auto key = std::make_pair(static_cast<const void*>(motions.solved.get()), k);
  const std::lock_guard<std::mutex> guard(prepared_lock_);
  auto it = prepared_.find(key);
  if (it == prepared_.end()) it = prepared_.emplace(key, CutLoads(db_, motions, model_, mass_items_, requests_.cuts[k].cut)).first;
  return &it->second;
}

void ResponseSet::forget(const MotionRaos& motions) {
  const std::lock_guard<std::mutex> guard(prepared_lock_);
  for (size_t k = 0; k < requests_.cuts.size(); ++k) prepared_.erase({motions.solved.get(), k});
}

std::vector<NamedResponse> ResponseSet::evaluate(const MotionRaos& motions, const std::vector<std::string>& wanted) {
  auto asked = [&](const std::string& name) {
    return wanted.empty() || std::any_of(wanted.begin(), wanted.end(), [&](const std::string& w) { return w.rfind(name + "_", 0) == 0; });
  };
  std::vector<NamedResponse> list = motion_responses(motions);
  auto append = [&](std::vector<NamedResponse> more) { list.insert(list.end(), more.begin(), more.end()); };
  for (const ResponsePoint& p : requests_.points) {
    if (!asked(p.name)) continue;
    append(point_responses(motions, p, db_.water.gravity, db_.water.depth));
    // A disturbed quantity asked for by name where it cannot be given: say why.
    for (const std::string& w : wanted)
      if (w.rfind(p.name + "_disturbed_relative_", 0) == 0 && !disturbed_unavailable(motions, p).empty())
        throw InputError(disturbed_unavailable(motions, p));
  }
  for (size_t k = 0; k < requests_.cuts.size(); ++k)
    if (asked(requests_.cuts[k].cut.name))
      append(cut_responses(motions, requests_.cuts[k], cut_loads(motions, k), db_.water.density * db_.water.gravity * requests_.displaced_volume,
                           requests_.vessel_length));
  for (const StressRequest& p : requests_.stresses)
    if (asked(p.name)) append(stress_responses(motions, p));
  return list;
}

std::vector<Real> von_mises_rms_by_direction(const MotionRaos& m, const StressRequest& point, const std::vector<Real>& spectrum) {
  const std::string what = "stress point '" + point.name + "'";
  const std::vector<Vec6> values = per_mode(point.modal_stress, m, what);
  std::vector<Real> weight = trapezoidal_weights(m.omega);
  for (size_t f = 0; f < weight.size(); ++f) weight[f] *= spectrum[f];
  std::vector<std::vector<StressVector>> by_frequency;
  for (size_t f = 0; f < m.omega.size(); ++f) by_frequency.push_back(modal_summation(m, f, values, what));
  std::vector<Real> out;
  for (size_t h = 0; h < m.wave_direction.size(); ++h) {
    std::vector<StressVector> rao;
    for (const auto& s : by_frequency) rao.push_back(s[h]);
    out.push_back(von_mises_rms(rao, weight));
  }
  return out;
}

}  // namespace seaload
