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

struct BemOptions {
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
