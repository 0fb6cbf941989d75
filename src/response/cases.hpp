// One (wave frequency, heading) as the body meets it, in the frame of the problem solved
// (turned round and conjugated back when met at negative encounter frequency), and the solve of
// the equations of motion over a grid of them with drag and fins.
#pragma once
#include <memory>
#include <vector>

#include "seaload/bem/solver.hpp"
#include "seaload/response/forward_speed.hpp"
#include "seaload/response/motions.hpp"
#include "seaload/response/sectional_loads.hpp"

namespace seaload::detail {

// The zero-speed panel potentials of one case as solved at its frequency (the database's panel
// order), for the pressures of sectional loads; empty when the database has no panels. The
// scattered wave either on the panels (`diffraction`) or, from the encounter-frequency grid, as
// the values of the grid's functionals (rows over the panels) on it.
struct CasePotentials {
  std::shared_ptr<const Eigen::MatrixXcd> radiation;  // panels x dofs, per unit velocity
  Eigen::VectorXcd incident, diffraction;             // panels: the incident wave's panel mean, the scattered wave
  Eigen::MatrixXcd incident_moment;                   // panels x 3: Int phi_incident (x - c) dA
  std::shared_ptr<const Eigen::MatrixXd> functionals; // when diffraction is empty: l (rows over the panels)
  Eigen::VectorXcd diffraction_values;                // l phi_D
  // From the grid, at its surface points (on the mean free surface): the scattered wave's
  // elevation and the radiated waves' per unit displacement of each dof (points x dofs), at speed.
  std::shared_ptr<const std::vector<Vec3>> surface_points;
  Eigen::VectorXcd surface_scattered;
  std::shared_ptr<const Eigen::MatrixXcd> surface_radiated;
  // At speed by the translating-pulsating solve: the pressures -rho (i w + W . grad) phi of the
  // radiation potentials per unit displacement (panels x dofs) and of the scattered wave (panels),
  // the speed's own; the sectional loads integrate these instead of correcting `radiation` and
  // `diffraction` (which then hold that solve's potentials) by the m-terms.
  std::shared_ptr<const Eigen::MatrixXcd> radiation_pressure;
  Eigen::VectorXcd diffraction_pressure;
  bool empty() const { return !radiation; }
};

// The radiation potentials per unit displacement at speed U from the zero-speed ones per unit
// velocity phi0 (rows: points or panels, columns: dofs) at w: Phi_j = i w phi0_j + U sum_l T_jl phi0_l
// (m5 = n3, m6 = -n2: the potentials whose pressure radiation_force_at_speed integrates).
Eigen::MatrixXcd radiation_potential_at_speed(const Eigen::MatrixXcd& phi0, Real w, Real U);

// The free-surface elevation in the body frame at speed U from the linearized dynamic condition
// about the stream -U, eta = -(1/g) (i w - U d/dx) phi at z = 0, with d/dx by central differences:
// rows 3i, 3i+1, 3i+2 of `triplets` hold phi at (x - spacing, x, x + spacing) of surface point i.
Eigen::MatrixXcd surface_elevation_at_speed(const Eigen::MatrixXcd& triplets, Real w, Real U, Real spacing, Real g);

// Whether the solver's panels are the database's (centroids within 1e-9 of their size).
bool same_panels(const BemSolver& solver, const PanelPotentials& panels);

// A cut's part as functionals over the panels (6 x panels): the area-weighted generalised normals
// (n, (x - r) x n) of the part's panels, zero elsewhere; its pressure force is -W p.
Eigen::MatrixXd cut_panel_weights(const std::vector<Vec3>& centroid, const std::vector<Vec3>& normal, const std::vector<Real>& area,
                                  const Vec3& reference, const Cut& cut);

struct MotionCase {
  Real w = 0;                  // the frequency solved at, > 0
  Real omega_e = 0;            // signed encounter frequency
  IncidentWave wave;           // as solved (direction turned and omega0 negated when conjugated)
  bool conjugated = false;
  Eigen::MatrixXd added_mass, damping;  // at speed
  Eigen::VectorXcd excitation;          // at speed
  CasePotentials potentials;
};

// The waves met at every (omega0, heading) at speed U, each distinct one once (as solved:
// frequency, direction, wavenumber): index [f][h].
struct MetWaves {
  std::vector<Encounter> waves;
  std::vector<std::vector<size_t>> index;
};
MetWaves collect_waves(const WaterProperties& water, const std::vector<Real>& omega0, const std::vector<Real>& headings, Real U);

struct Environment {
  Real speed = 0;
  WaterProperties water;
};

// The cases of a MotionRaos as solved (its `solved` member).
struct SolvedCases {
  std::vector<std::vector<MotionCase>> cases;  // [frequency][wave direction]
  Environment environment;
};

// The force of mode j on mode k at speed U per unit displacement, from Z = -A0 + i B0 / w of the
// zero-speed potentials at w (see forward_speed.hpp): -w^2 Z + i w U (Z T^T - T Z) - U^2 T Z T^T.
Eigen::MatrixXcd radiation_force_at_speed(const Eigen::MatrixXcd& z, Real w, Real speed);

// (e, (p - r) x e): the generalised direction of a force along e at p.
Eigen::VectorXd generalised_direction(const Vec3& p, const Vec3& e, const Vec3& r, long dofs);

// c = 1/2 rho U S C_La K_W(B): the fin's lift per unit of vertical flow velocity.
Real fin_coefficient(const Fin& fin, Real speed, Real water_density);

// Orbital velocity of the wave (as solved) at p: the gradient of its potential
// (incident_wave_potential).
Eigen::Vector3cd orbital_velocity(const IncidentWave& wave, const Vec3& p, Real gravity, Real water_depth);

// Fills out.motion (and the drag diagnostics) from cases[f][h] and keeps the cases in out.solved;
// out's grid fields are the caller's.
void solve_motion_cases(std::vector<std::vector<MotionCase>> cases, const MotionModel& model, const Environment& env,
                        MotionRaos& out);
// The same for cases already kept (out.solved becomes `solved`, shared, not copied).
void solve_motion_cases(const std::shared_ptr<const SolvedCases>& solved, const MotionModel& model, MotionRaos& out);

}  // namespace seaload::detail
