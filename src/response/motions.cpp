// Equations of motion at zero speed, natural frequencies and point motions.
#include "seaload/response/motions.hpp"

#include <cmath>
#include <memory>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "response/cases.hpp"

namespace seaload {

namespace {

void require_square(const Eigen::MatrixXd& m, long dofs, const char* what, bool may_be_empty) {
  if (may_be_empty && m.size() == 0) return;
  if (m.rows() != dofs || m.cols() != dofs)
    throw InputError(std::string("the ") + what + " matrix is " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) +
                     "; the database has " + std::to_string(dofs) + " dofs");
}

// A_kk at omega, linear between the database's frequencies (constant beyond them).
Real added_mass_at(const HydroDatabase& db, int k, Real omega) {
  const auto& w = db.omega;
  if (omega <= w.front()) return db.added_mass.front()(k, k);
  if (omega >= w.back()) return db.added_mass.back()(k, k);
  size_t i = 1;
  while (w[i] < omega) ++i;
  const Real t = (omega - w[i - 1]) / (w[i] - w[i - 1]);
  return (1 - t) * db.added_mass[i - 1](k, k) + t * db.added_mass[i](k, k);
}

}  // namespace

MotionRaos solve_motions(const HydroDatabase& db, const MotionModel& model) {
  db.check("the hydrodynamic database");
  const long D = static_cast<long>(db.dofs.size());
  require_square(model.mass, D, "mass", false);
  require_square(model.stiffness, D, "stiffness", false);
  require_square(model.damping, D, "damping", true);
  MotionRaos out;
  out.omega = db.omega;
  out.wave_direction = db.wave_direction;
  out.dofs = db.dofs;
  out.reference_point = db.rotation_center;
  std::vector<std::vector<detail::MotionCase>> cases(db.omega.size());
  const PanelPotentials& pp = db.panels;
  for (size_t f = 0; f < db.omega.size(); ++f) {
    const Real w = db.omega[f], k = wavenumber(w, db.water.gravity, db.water.depth);
    const Eigen::MatrixXcd force = db.excitation(f);
    const auto radiation = pp.empty() ? nullptr : std::make_shared<const Eigen::MatrixXcd>(pp.radiation[f]);
    for (size_t h = 0; h < db.wave_direction.size(); ++h) {
      detail::CasePotentials potentials;
      if (radiation) {
        potentials.radiation = radiation;
        potentials.incident = pp.incident[f].col(h);
        potentials.diffraction = pp.diffraction[f].col(h);
        potentials.incident_moment = pp.incident_moment[f].middleCols(3 * h, 3);
      }
      cases[f].push_back({w, w, {k, db.wave_direction[h], w}, false, db.added_mass[f], db.radiation_damping[f],
                          force.row(h).transpose(), potentials});
    }
  }
  detail::solve_motion_cases(std::move(cases), model, {0.0, db.water}, out);
  return out;
}

Real encounter_frequency(const MotionRaos& m, size_t f, size_t h) {
  return m.encounter_frequency.empty() ? m.omega.at(f) : m.encounter_frequency.at(f)[h];
}

Real natural_frequency(const HydroDatabase& db, const MotionModel& model, int k) {
  const Real c = model.stiffness(k, k), m = model.mass(k, k);
  const std::string name = db.dofs.at(k);
  if (!(c > 0)) throw NumericalError("no natural frequency of " + name + ": its restoring is not positive");
  auto residual = [&](Real w) { return w * w * (m + added_mass_at(db, k, w)) - c; };
  for (size_t i = 1; i < db.omega.size(); ++i)
    if (residual(db.omega[i - 1]) <= 0 && residual(db.omega[i]) >= 0) return find_root(residual, db.omega[i - 1], db.omega[i]);
  throw NumericalError("the natural frequency of " + name + " lies outside the database's frequencies (" +
                       std::to_string(db.omega.front()) + " to " + std::to_string(db.omega.back()) + " rad/s)");
}

Real critical_damping(const HydroDatabase& db, const MotionModel& model, int k) {
  const Real wn = natural_frequency(db, model, k);
  return 2 * std::sqrt(model.stiffness(k, k) * (model.mass(k, k) + added_mass_at(db, k, wn)));
}

Eigen::MatrixXcd point_displacement(const MotionRaos& m, size_t f, const Vec3& point, const std::vector<Vec3>& modal) {
  const Eigen::MatrixXcd& xi = m.motion.at(f);
  if (!modal.empty() && static_cast<long>(modal.size()) + 6 != xi.cols())
    throw InputError("a point's modal displacements: " + std::to_string(modal.size()) + " given, the motions have " +
                     std::to_string(xi.cols() - 6) + " generalised modes");
  const Vec3 r = point - m.reference_point;
  Eigen::MatrixXcd u(xi.rows(), 3);
  for (long h = 0; h < xi.rows(); ++h) {
    const Eigen::Vector3cd t = xi.row(h).segment<3>(0).transpose(), theta = xi.row(h).segment<3>(3).transpose();
    Eigen::Vector3cd total = t + complex_cross(theta, r.cast<Complex>());
    for (size_t k = 0; k < modal.size(); ++k) total += xi(h, 6 + k) * modal[k].cast<Complex>();
    u.row(h) = total.transpose();
  }
  return u;
}

Eigen::VectorXcd incident_elevation(const MotionRaos& m, size_t f, const Vec3& p, Real gravity, Real depth) {
  const Real k = wavenumber(m.omega.at(f), gravity, depth);
  Eigen::VectorXcd eta(m.wave_direction.size());
  for (size_t h = 0; h < m.wave_direction.size(); ++h)
    eta[h] = std::exp(Complex(0, -k * (p.x() * std::cos(m.wave_direction[h]) + p.y() * std::sin(m.wave_direction[h]))));
  return eta;
}

Eigen::MatrixXcd incident_velocity(const MotionRaos& m, size_t f, const Vec3& p, Real gravity, Real depth) {
  const Real w0 = m.omega.at(f), k = wavenumber(w0, gravity, depth);
  Eigen::MatrixXcd v(m.wave_direction.size(), 3);
  for (size_t h = 0; h < m.wave_direction.size(); ++h)
    v.row(h) = detail::orbital_velocity({k, m.wave_direction[h], w0}, p, gravity, depth).transpose();
  return v;
}

Eigen::VectorXcd relative_vertical_motion(const MotionRaos& m, size_t f, const Vec3& p, Real gravity, Real depth,
                                          const std::vector<Vec3>& modal) {
  return incident_elevation(m, f, p, gravity, depth) - point_displacement(m, f, p, modal).col(2);
}

}  // namespace seaload
