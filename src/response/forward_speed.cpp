// Forward-speed corrections of the zero-speed hydrodynamics at the encounter frequency, and the
// motions at speed (see the header for the method).
#include "seaload/response/forward_speed.hpp"

#include <cmath>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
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

std::vector<ResonanceSpike> resonance_spikes(const std::vector<Real>& omega0, const std::vector<Real>& headings_rad, Real speed, Real gravity,
                                             Real water_depth, const std::vector<Eigen::VectorXcd>& value, const std::vector<Complex>& poles) {
  std::vector<ResonanceSpike> out;
  Real largest = 0;
  for (const Eigen::VectorXcd& v : value) largest = std::max(largest, v.cwiseAbs().maxCoeff());
  for (size_t h = 0; h < headings_rad.size(); ++h) {
    auto met = [&](size_t f) { return encounter(omega0[f], headings_rad[h], speed, gravity, water_depth).solve_omega; };
    for (size_t f = 1; f + 1 < omega0.size(); ++f) {
      const Real peak = std::abs(value[f](h)), neighbour = std::max(std::abs(value[f - 1](h)), std::abs(value[f + 1](h)));
      if (!(peak > 1.5 * neighbour && peak >= 0.05 * largest)) continue;
      const Real omega_e = met(f), half_step = 0.5 * std::max(std::abs(met(f + 1) - omega_e), std::abs(omega_e - met(f - 1)));
      const Complex* nearest = nullptr;
      for (const Complex& p : poles)
        if (std::abs(p.imag()) < 0.1 * p.real() && std::abs(omega_e - p.real()) <= 3 * std::abs(p.imag()) + half_step &&
            (!nearest || std::abs(omega_e - p.real()) < std::abs(omega_e - nearest->real())))
          nearest = &p;
      if (nearest) out.push_back({f, h, omega_e, Complex(nearest->real(), std::abs(nearest->imag())), peak / neighbour});
    }
  }
  return out;
}

namespace detail {

Eigen::MatrixXcd radiation_force_at_speed(const Eigen::MatrixXcd& z, Real w, Real U) {
  const Eigen::MatrixXcd t = m_terms(z.rows()).cast<Complex>();
  return -w * w * z + Complex(0, w * U) * (z * t.transpose() - t * z) - U * U * (t * z * t.transpose());
}

Eigen::MatrixXcd radiation_potential_at_speed(const Eigen::MatrixXcd& phi0, Real w, Real U) {
  const Eigen::MatrixXcd t = m_terms(phi0.cols()).cast<Complex>();
  return phi0 * (Complex(0, w) * Eigen::MatrixXcd::Identity(phi0.cols(), phi0.cols()) + U * t.transpose());
}

Eigen::MatrixXcd surface_elevation_at_speed(const Eigen::MatrixXcd& triplets, Real w, Real U, Real spacing, Real g) {
  const long P = triplets.rows() / 3;
  Eigen::MatrixXcd eta(P, triplets.cols());
  for (long i = 0; i < P; ++i) {
    const Eigen::RowVectorXcd dphi_dx = (triplets.row(3 * i + 2) - triplets.row(3 * i)) / (2 * spacing);
    eta.row(i) = -(Complex(0, w) * triplets.row(3 * i + 1) - U * dphi_dx) / g;
  }
  return eta;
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

}  // namespace seaload
