// Forward-speed corrections of the zero-speed hydrodynamics at the encounter frequency, and the
// motions at speed (see the header for the method).
#include "seaload/response/forward_speed.hpp"

#include <cmath>
#include <map>
#include <memory>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/core/progress.hpp"
#include "response/cases.hpp"

namespace seaload {

namespace {

// m_k = sum_l T(k, l) n_l for a uniform stream: m5 = n3, m6 = -n2.
Eigen::MatrixXd m_terms(long dofs) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(dofs, dofs);
  if (dofs >= 6) {
    t(4, 2) = 1;
    t(5, 1) = -1;
  }
  return t;
}

}  // namespace

Encounter encounter(Real omega0, Real heading, Real speed, Real gravity, Real depth) {
  Encounter e;
  const Real k0 = wavenumber(omega0, gravity, depth);
  e.omega_e = omega0 - k0 * speed * std::cos(heading);
  e.conjugated = e.omega_e < 0;
  e.solve_omega = std::max(std::abs(e.omega_e), minimum_encounter_frequency);
  e.wave = {k0, e.conjugated ? heading + pi : heading, e.conjugated ? -omega0 : omega0};
  return e;
}

namespace detail {

Eigen::MatrixXcd radiation_force_at_speed(const Eigen::MatrixXcd& z, Real w, Real U) {
  const Eigen::MatrixXcd t = m_terms(z.rows()).cast<Complex>();
  return -w * w * z + Complex(0, w * U) * (z * t.transpose() - t * z) - U * U * (t * z * t.transpose());
}

}  // namespace detail

void forward_speed_radiation(const Eigen::MatrixXd& a0, const Eigen::MatrixXd& b0, Real w, Real U, Eigen::MatrixXd& a,
                             Eigen::MatrixXd& b) {
  const Eigen::MatrixXcd z = (-a0).cast<Complex>() + Complex(0, 1 / w) * b0.cast<Complex>();
  const Eigen::MatrixXcd f = detail::radiation_force_at_speed(z, w, U);
  // F = w^2 A - i w B per unit displacement.
  a = f.real() / (w * w);
  b = -f.imag() / w;
}

Eigen::VectorXcd forward_speed_diffraction(const Eigen::VectorXcd& f0, Real w, Real U) {
  // -U rho Int m_k phi_D dS = -(U / (i w)) sum_l T(k, l) F_l^0.
  return f0 - (U / Complex(0, w)) * (m_terms(f0.size()).cast<Complex>() * f0);
}

MotionRaos solve_motions_at_speed(const BemSolver& solver, const std::vector<Real>& omega0, const std::vector<Real>& headings,
                                  Real U, const MotionModel& model) {
  const BemOptions& o = solver.options();
  const long D = static_cast<long>(solver.dof_names().size());
  if (model.mass.rows() != D || model.stiffness.rows() != D || (model.damping.size() && model.damping.rows() != D))
    throw InputError("the motion model's matrices do not match the solver's " + std::to_string(D) + " dofs");
  MotionRaos out;
  out.omega = omega0;
  out.wave_direction = headings;
  out.dofs = solver.dof_names();
  out.reference_point = o.reference_point;
  out.speed = U;
  // Every (omega0, heading) met at some encounter frequency; equal ones solved together.
  std::map<Real, std::vector<std::pair<size_t, size_t>>> by_frequency;
  std::vector<std::vector<Encounter>> met(omega0.size());
  for (size_t f = 0; f < omega0.size(); ++f)
    for (size_t h = 0; h < headings.size(); ++h) {
      met[f].push_back(encounter(omega0[f], headings[h], U, o.water.gravity, o.water.depth));
      by_frequency[met[f][h].solve_omega].push_back({f, h});
    }
  out.encounter_frequency.assign(omega0.size(), Eigen::VectorXd::Zero(headings.size()));
  std::vector<std::vector<detail::MotionCase>> cases(omega0.size(), std::vector<detail::MotionCase>(headings.size()));
  Progress progress("encounter frequencies solved at " + std::to_string(U).substr(0, 5) + " m/s", static_cast<int>(by_frequency.size()));
  for (const auto& [w, members] : by_frequency) {
    progress.step();
    std::vector<IncidentWave> waves;
    for (const auto& [f, h] : members) waves.push_back(met[f][h].wave);
    const FrequencyResult r = solver.solve(w, waves);
    Eigen::MatrixXd a, b;
    forward_speed_radiation(r.added_mass, r.radiation_damping, w, U, a, b);
    const auto radiation = std::make_shared<const Eigen::MatrixXcd>(r.radiation_potential);
    for (size_t k = 0; k < members.size(); ++k) {
      const auto [f, h] = members[k];
      const Encounter& e = met[f][h];
      const detail::CasePotentials potentials{radiation, r.incident_potential.col(k), r.diffraction_potential.col(k),
                                              r.incident_moment.middleCols(3 * k, 3)};
      cases[f][h] = {w, e.omega_e, e.wave, e.conjugated, a, b, r.froude_krylov[k] + forward_speed_diffraction(r.diffraction[k], w, U),
                     potentials};
      out.encounter_frequency[f][h] = e.omega_e;
    }
  }
  progress.finish();
  detail::solve_motion_cases(std::move(cases), model, {U, o.water}, out);
  return out;
}

}  // namespace seaload
