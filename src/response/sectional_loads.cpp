// Sectional loads by integrating pressures over the panels on one side of a cut and adding the
// inertia and weight of the mass there (see the header for the balance).
#include "seaload/response/sectional_loads.hpp"

#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/response/forward_speed.hpp"
#include "bem/surface_gradient.hpp"
#include "response/cases.hpp"

namespace seaload {

namespace {

bool inside(const Cut& cut, const Vec3& x) { return inside_all({cut.plane}, x) && inside_all(cut.bounds, x); }

std::vector<size_t> panels_of(const PanelPotentials& p, const Cut& cut) {
  std::vector<size_t> out;
  for (size_t i = 0; i < p.area.size(); ++i)
    if (inside(cut, p.centroid[i])) out.push_back(i);
  return out;
}

std::vector<MassItem> items_of(const std::vector<MassItem>& items, const Cut& cut) {
  std::vector<MassItem> out;
  const Real scale = 1e-9 * (1 + cut.plane.point.norm());
  for (const MassItem& m : items) {
    if (std::abs((m.position - cut.plane.point).dot(cut.plane.normal)) < scale)
      throw InputError("mass item '" + m.name + "' lies on the plane of cut '" + cut.name +
                       "': split it into items on either side");
    if (inside(cut, m.position)) out.push_back(m);
  }
  return out;
}

// Mass properties of a part (zero when it holds no item).
MassProperties part_mass(const std::vector<MassItem>& items) {
  return items.empty() ? MassProperties{} : combine_mass_items(items);
}

// Restoring force of the part (about r, body axes) per unit rigid-body displacement: columns
// surge..yaw. The hydrostatic pressure change -rho g q, q = xi_3 + theta_1 (y - r_y) - theta_2 (x - r_x),
// acts on the part's panels (force rho g Int q n dA, exact with the panels' second moments), and
// the weight m g (0, 0, -1) turns to m g (theta_2, -theta_1, -1) in body axes at the part's CoG.
Mat6 part_restoring(const PanelPotentials& p, const std::vector<size_t>& panels, const MassProperties& mass, const Vec3& r,
                    Real rho, Real g) {
  Mat6 f = Mat6::Zero();  // f = restoring force (force, moment) per unit dof; C = -f
  for (int dof : {2, 3, 4}) {
    const Vec3 gradient = dof == 3 ? Vec3(0, 1, 0) : dof == 4 ? Vec3(-1, 0, 0) : Vec3::Zero();  // grad q
    const Real offset = dof == 2 ? 1 : 0;
    Vec6 load = Vec6::Zero();
    for (size_t i : panels) {
      const Vec3 d = p.centroid[i] - r;
      const Real q = offset + gradient.dot(d), a = p.area[i];
      load.head<3>() += rho * g * a * q * p.normal[i];
      load.tail<3>() += rho * g * (a * q * d + p.second_moment[i] * gradient).cross(p.normal[i]);
    }
    const Vec3 weight = dof == 3 ? Vec3(0, -mass.mass * g, 0) : dof == 4 ? Vec3(mass.mass * g, 0, 0) : Vec3::Zero();
    load.head<3>() += weight;
    load.tail<3>() += (mass.centre_of_gravity - r).cross(weight);
    f.col(dof) = load;
  }
  return -f;
}

void require_panels(const HydroDatabase& db) {
  if (db.panels.empty())
    throw InputError("sectional loads need the panel potentials of the hydrodynamic database (a seaload solve); this "
                     "database has none");
}

// Moves a load (force, moment about `from`) to moments about `to`.
Eigen::Matrix<Complex, 6, 1> about(const Eigen::Matrix<Complex, 6, 1>& load, const Vec3& from, const Vec3& to) {
  Eigen::Matrix<Complex, 6, 1> out = load;
  out.tail<3>() += complex_cross((from - to).cast<Complex>(), load.head<3>());
  return out;
}

}  // namespace

namespace detail {

Eigen::MatrixXd cut_panel_weights(const std::vector<Vec3>& centroid, const std::vector<Vec3>& normal, const std::vector<Real>& area,
                                  const Vec3& r, const Cut& cut) {
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(6, static_cast<long>(area.size()));
  for (size_t i = 0; i < area.size(); ++i)
    if (inside(cut, centroid[i])) {
      W.block<3, 1>(0, static_cast<long>(i)) = area[i] * normal[i];
      W.block<3, 1>(3, static_cast<long>(i)) = area[i] * (centroid[i] - r).cross(normal[i]);
    }
  return W;
}

}  // namespace detail

namespace {

// The first row of the 6-row block of `functionals` equal to W; -1 when none is.
long block_of(const Eigen::MatrixXd& functionals, const Eigen::MatrixXd& W) {
  if (functionals.cols() != W.cols()) return -1;
  for (long row = 0; row + 6 <= functionals.rows(); ++row)
    if (functionals.middleRows(row, 6) == W) return row;
  return -1;
}

}  // namespace

namespace detail {

bool same_panels(const BemSolver& solver, const PanelPotentials& panels) {
  const std::vector<Vec3>& c = solver.panel_centroids();
  bool same = c.size() == panels.centroid.size();
  for (size_t i = 0; same && i < c.size(); ++i) same = (c[i] - panels.centroid[i]).norm() < 1e-9 * (1 + c[i].norm());
  return same;
}

}  // namespace detail

CutLoads::CutLoads(const HydroDatabase& db, const MotionRaos& motions, const MotionModel& model, const std::vector<MassItem>& mass_items,
                   const Cut& cut)
    : solved_(motions.solved), drag_(model.drag), reference_(db.rotation_center), point_(cut.plane.point) {
  require_panels(db);
  if (db.dofs.size() != 6)
    throw InputError("sectional loads by pressure integration need a rigid body (the database has " + std::to_string(db.dofs.size()) +
                     " dofs): with generalised modes, give the cut's modal loads");
  const detail::SolvedCases* solved = solved_.get();
  const PanelPotentials& pp = db.panels;
  if (!solved || solved->cases.empty() || solved->cases.front().empty() || solved->cases.front().front().potentials.empty() ||
      solved->cases.front().front().potentials.radiation->rows() != static_cast<long>(pp.area.size()))
    throw InputError("sectional loads need motions solved with this database's panel potentials");
  const MassProperties mass = part_mass(items_of(mass_items, cut));
  const Vec3 r = db.rotation_center;
  const Real rho = db.water.density, g = db.water.gravity, depth = db.water.depth, U = solved->environment.speed;
  const Eigen::MatrixXcd inertia = (mass.mass > 0 ? rigid_body_mass_matrix(mass, r) : Mat6::Zero()).cast<Complex>();
  const std::vector<size_t> panels = panels_of(pp, cut);
  const Eigen::MatrixXcd restoring = part_restoring(pp, panels, mass, r, rho, g).cast<Complex>();
  // W: generalised normals times areas of the part's panels; F_pressure = -W p.
  const Eigen::MatrixXd weights = detail::cut_panel_weights(pp.centroid, pp.normal, pp.area, r, cut);
  const Eigen::MatrixXcd W = weights.cast<Complex>();
  // Motions from the encounter-frequency grid carry the scattered wave as functionals' values.
  const detail::CasePotentials& first = solved->cases.front().front().potentials;
  long values_row = -1;
  if (first.diffraction.size() == 0) {
    values_row = first.functionals ? block_of(*first.functionals, weights) : -1;
    if (values_row < 0)
      throw InputError("cut '" + cut.name + "': the motions at speed come from an encounter-frequency grid prepared without this cut");
  }
  // Share of a point force in the part: a strip or fin centred on the cut's plane (a monohull's
  // section at y = 0) is shared half and half.
  auto share = [&](const Vec3& x) {
    const Real distance = (x - cut.plane.point).dot(cut.plane.normal);
    return !inside_all(cut.bounds, x) ? 0.0 : std::abs(distance) < 1e-9 * (1 + x.norm()) ? 0.5 : distance > 0 ? 1.0 : 0.0;
  };
  for (const DragStrip& s : model.drag) {
    strip_share_.push_back(share(s.position));
    strip_direction_.push_back(detail::generalised_direction(s.position, s.direction, r, 6));
  }
  std::vector<Real> fin_share, fin_c;
  std::vector<Eigen::VectorXcd> fin_n;
  for (const Fin& f : model.fins) {
    fin_share.push_back(share(f.position));
    fin_c.push_back(detail::fin_coefficient(f, U, rho));
    fin_n.push_back(detail::generalised_direction(f.position, Vec3::UnitZ(), r, 6).cast<Complex>());
  }
  cases_.assign(solved->cases.size(), std::vector<Case>(solved->cases.front().size()));
  for (size_t f = 0; f < cases_.size(); ++f)
    for (size_t h = 0; h < cases_[f].size(); ++h) {
      // Everything in the frame of the problem solved (frequency w > 0).
      const detail::MotionCase& c = solved->cases[f][h];
      const detail::CasePotentials& p = c.potentials;
      const Real w = c.w, w0 = c.wave.omega0;
      const Complex iw(0, w);
      // The part's radiation force per unit displacement: from the translating-pulsating solve's
      // pressures -W p, else Z_P = rho W phi at zero speed with the m-terms and Tuck's theorem
      // applied to the part's panels as to the whole body's.
      const Eigen::MatrixXcd radiation_force =
          p.radiation_pressure ? Eigen::MatrixXcd(-W * *p.radiation_pressure) : detail::radiation_force_at_speed(rho * (W * *p.radiation), w, U);
      // Diffraction (pressure -i w rho phi_D) and Froude-Krylov (-i omega0 rho phi_I, its moment
      // over each panel included).
      Eigen::Matrix<Complex, 6, 1> froude_krylov = Complex(0, w0 * rho) * (W * p.incident);
      for (size_t i : panels)
        froude_krylov.tail<3>() += Complex(0, w0 * rho) * complex_cross(p.incident_moment.row(i).transpose(), pp.normal[i].cast<Complex>());
      const Eigen::VectorXcd scattered = values_row < 0 ? Eigen::VectorXcd(W * p.diffraction) : Eigen::VectorXcd(p.diffraction_values.segment(values_row, 6));
      const Eigen::VectorXcd diffraction = p.radiation_pressure ? Eigen::VectorXcd(-W * p.diffraction_pressure)
                                                                : forward_speed_diffraction(Complex(0, w * rho) * scattered, w, U);
      // The cut carries the part's inertia minus the external forces: load = L x - F_wave + drag.
      Case& out = cases_[f][h];
      out.per_motion = -w * w * inertia - radiation_force + restoring;
      out.wave = diffraction + froude_krylov;
      // Fin lift c (w_wave - i w u_z - U theta_5) upward at the fin.
      for (size_t k = 0; k < model.fins.size(); ++k) {
        if (fin_share[k] == 0) continue;
        const Complex wave = detail::orbital_velocity(c.wave, model.fins[k].position, g, depth)[2];
        Eigen::Matrix<Complex, 1, 6> lift_per_motion = iw * fin_n[k].transpose();
        lift_per_motion[4] += U;
        out.per_motion += fin_share[k] * fin_c[k] * fin_n[k] * lift_per_motion;
        out.wave += fin_share[k] * fin_c[k] * wave * fin_n[k];
      }
      // The wave's velocity along each strip.
      for (const DragStrip& s : model.drag)
        out.strip_wave.push_back(s.direction.cast<Complex>().dot(detail::orbital_velocity(c.wave, s.position, g, depth)));
    }
}

std::vector<Eigen::MatrixXcd> CutLoads::loads(const MotionRaos& motions) const {
  if (motions.solved != solved_) throw InputError("cut loads: the motions were not solved from the cases these loads were prepared for");
  if (!drag_.empty() && motions.drag_damping.size() != cases_.size())
    throw InputError("sectional loads with drag need the motions solved with those drag strips");
  std::vector<Eigen::MatrixXcd> out;
  for (size_t f = 0; f < cases_.size(); ++f) {
    Eigen::MatrixXcd loads(cases_[f].size(), 6);
    for (size_t h = 0; h < cases_[f].size(); ++h) {
      const detail::MotionCase& c = solved_->cases[f][h];
      const Case& k = cases_[f][h];
      const Eigen::VectorXcd final_xi = motions.motion[f].row(h).transpose();
      const Eigen::VectorXcd x = c.conjugated ? Eigen::VectorXcd(final_xi.conjugate()) : final_xi;
      Eigen::Matrix<Complex, 6, 1> load = k.per_motion * x - k.wave;
      // Linearized drag of the part's strips, -b_s (i w u_s - v_wave,s) along the strip, carried by the cut.
      for (size_t s = 0; s < drag_.size(); ++s) {
        if (strip_share_[s] == 0) continue;
        const Complex relative = Complex(0, c.w) * strip_direction_[s].cast<Complex>().dot(x) - k.strip_wave[s];  // dot conjugates its real left side: no effect
        load += strip_share_[s] * motions.drag_damping[f](h, s) * relative * strip_direction_[s].cast<Complex>();
      }
      load = about(load, reference_, point_);
      loads.row(h) = (c.conjugated ? Eigen::Matrix<Complex, 6, 1>(load.conjugate()) : load).transpose();
    }
    out.push_back(loads);
  }
  return out;
}

std::vector<Eigen::MatrixXcd> sectional_loads(const HydroDatabase& db, const MotionRaos& motions, const MotionModel& model,
                                              const std::vector<MassItem>& mass_items, const Cut& cut) {
  return CutLoads(db, motions, model, mass_items, cut).loads(motions);
}

Eigen::VectorXcd panel_pressures(const HydroDatabase& db, const MotionRaos& motions, size_t f, size_t h, const BemSolver* solver) {
  require_panels(db);
  if (db.dofs.size() != 6) throw InputError("panel pressures need a rigid body (the database has " + std::to_string(db.dofs.size()) + " dofs)");
  const PanelPotentials& pp = db.panels;
  const detail::SolvedCases* solved = motions.solved.get();
  if (!solved || f >= solved->cases.size() || h >= solved->cases[f].size() || solved->cases[f][h].potentials.empty() ||
      solved->cases[f][h].potentials.radiation->rows() != static_cast<long>(pp.area.size()))
    throw InputError("panel pressures need motions solved with this database's panel potentials, at one of their frequencies and wave directions");
  const detail::MotionCase& c = solved->cases[f][h];
  const Real w = c.w, rho = db.water.density, g = db.water.gravity, U = solved->environment.speed;
  // Everything in the frame of the problem solved, conjugated back at the end.
  const Eigen::VectorXcd final_xi = motions.motion[f].row(static_cast<long>(h)).transpose();
  const Eigen::VectorXcd xi = c.conjugated ? Eigen::VectorXcd(final_xi.conjugate()) : final_xi;
  const Vec3& r = db.rotation_center;
  const long n = static_cast<long>(pp.area.size());
  auto hydrostatic = [&](Eigen::VectorXcd p) {  // - rho g u_z
    for (long i = 0; i < n; ++i) {
      const Vec3 d = pp.centroid[static_cast<size_t>(i)] - r;
      p[i] -= rho * g * (xi[2] + xi[3] * d.y() - xi[4] * d.x());
    }
    return c.conjugated ? Eigen::VectorXcd(p.conjugate()) : p;
  };
  // The incident wave's pressure -i omega0 rho phi_I (its convective part turns i w into i omega0
  // exactly), and from the translating-pulsating solve the disturbance's, the speed's own.
  const Eigen::VectorXcd incident = Complex(0, -c.wave.omega0 * rho) * c.potentials.incident;
  if (c.potentials.radiation_pressure) return hydrostatic(incident + c.potentials.diffraction_pressure + *c.potentials.radiation_pressure * xi);
  Eigen::VectorXcd scattered = c.potentials.diffraction;
  if (scattered.size() == 0) {
    // Motions from the encounter-frequency grid carry functionals of the scattered wave only.
    if (!solver) throw InputError("panel pressures of motions at speed need the panel solver (the scattered wave on the panels)");
    if (!detail::same_panels(*solver, pp)) throw InputError("panel pressures need the solver the database was solved with (its panels differ)");
    scattered = solver->solve(w, {c.wave}, 0).diffraction_potential.col(0);
  }
  // p = -i omega0 rho phi_I - rho (i w - U d/dx)(phi_D + sum_j Phi_j xi_j) - rho g u_z.
  const Eigen::VectorXcd disturbance = scattered + detail::radiation_potential_at_speed(*c.potentials.radiation, w, U) * xi;
  Eigen::VectorXcd p = incident - Complex(0, w * rho) * disturbance;
  if (U != 0) {
    // The normal derivatives from the body conditions: -dphi_I/dn and sum_j xi_j dPhi_j/dn.
    Eigen::MatrixXcd normals(n, 6);
    Eigen::VectorXcd dn(n);
    for (long i = 0; i < n; ++i) {
      const size_t k = static_cast<size_t>(i);
      normals.row(i) = detail::generalised_direction(pp.centroid[k], pp.normal[k], r, 6).cast<Complex>().transpose();
      dn[i] = -pp.normal[k].cast<Complex>().dot(detail::orbital_velocity(c.wave, pp.centroid[k], g, db.water.depth));
    }
    dn += detail::radiation_potential_at_speed(normals, w, U) * xi;
    p += rho * U * Eigen::VectorXcd(bem_detail::SurfaceGradient(pp.centroid, pp.normal, pp.area).derivative(0, disturbance, dn));
  }
  return hydrostatic(p);
}

Vec6 still_water_sectional_load(const HydroDatabase& db, const std::vector<MassItem>& mass_items, const Cut& cut) {
  require_panels(db);
  const PanelPotentials& pp = db.panels;
  const MassProperties mass = part_mass(items_of(mass_items, cut));
  const Vec3 o = cut.plane.point;
  // External loads on the part: pressure -rho g z (force -Int p n dA, exact with second moments
  // for the moment) and the weight; the cut carries minus their sum.
  Vec6 external = Vec6::Zero();
  const Real rg = db.water.density * db.water.gravity;
  for (size_t i : panels_of(pp, cut)) {
    const Vec3 d = pp.centroid[i] - o;
    const Real a = pp.area[i], p = -rg * pp.centroid[i].z();
    external.head<3>() -= a * p * pp.normal[i];
    // Int p (x - o) dA = A p(c) d + Sigma grad p, grad p = (0, 0, -rho g).
    external.tail<3>() -= (a * p * d + pp.second_moment[i] * Vec3(0, 0, -rg)).cross(pp.normal[i]);
  }
  const Vec3 weight(0, 0, -mass.mass * db.water.gravity);
  external.head<3>() += weight;
  external.tail<3>() += (mass.centre_of_gravity - o).cross(weight);
  return -external;
}

Eigen::MatrixXd panel_restoring_matrix(const HydroDatabase& db, const MassProperties& mass) {
  require_panels(db);
  std::vector<size_t> all(db.panels.area.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(db.dofs.size(), db.dofs.size());
  c.topLeftCorner<6, 6>() = part_restoring(db.panels, all, mass, db.rotation_center, db.water.density, db.water.gravity);
  return c;
}

}  // namespace seaload
