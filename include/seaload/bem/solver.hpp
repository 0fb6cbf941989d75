// Frequency-domain radiation and diffraction by constant-strength source panels (Hess & Smith
// 1964) with the infinite-depth free-surface Green function, zero forward speed, time factor
// e^{+i omega t}. One LU factorisation per frequency serves all right-hand sides.
#pragma once
#include <complex>
#include <vector>

#include "seaload/core/types.hpp"
#include "seaload/mesh/mesh.hpp"

namespace seaload {

using Vec6c = Eigen::Matrix<Complex, 6, 1>;

// Source formulation: phi = sum sigma_j Int_j G, solved for the source densities from the normal
// velocities (Hess & Smith 1964). Potential formulation: Green's second identity,
// 2 pi phi_i - sum_j phi_j Int_j dG/dn_xi = -sum_j (dphi/dn)_j Int_j G, solved for the potentials
// directly. Measured on a sphere in unbounded fluid (A33 = 0.5 rho V): source 3.9 % / 2.4 % high
// at 400 / 1600 panels (first order), potential 1.3 % / 0.35 % low (second order, the
// inscribed volume's deficit): the potential formulation is the default.
enum class BemFormulation { potential, source };

struct BemOptions {
  BemFormulation formulation = BemFormulation::potential;
  Real water_density = default_water_density;
  Real gravity = default_gravity;
  Vec3 reference_point = Vec3::Zero();   // rotation centre of modes 4-6
  std::vector<Real> headings_rad;        // diffraction problems (wave direction, DESIGN.md)
};

struct FrequencyResult {
  Real omega = 0;
  Mat6 added_mass = Mat6::Zero();        // A_kj, force k per unit acceleration of mode j
  Mat6 radiation_damping = Mat6::Zero(); // B_kj
  std::vector<Vec6c> froude_krylov;      // per heading, per unit wave amplitude
  std::vector<Vec6c> diffraction;
  std::vector<Vec6c> excitation;         // Froude-Krylov + diffraction
  std::vector<Vec6c> haskind;            // excitation from the radiation potentials (Haskind relation)
  Eigen::MatrixXcd radiation_potential;  // panels x 6, per unit velocity
};

// The wetted mesh must be a full mesh (symmetry flags expanded).
FrequencyResult solve_frequency(const Mesh& mesh, Real omega, const BemOptions& options);

}  // namespace seaload
