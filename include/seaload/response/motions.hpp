// Motions in regular waves from a hydrodynamic database, zero forward speed, time factor
// e^{+i omega t}: per frequency and wave direction
//   [-omega^2 (M + A(omega)) + i omega (B(omega) + B_ext) + C] xi = F(omega, beta),
// xi per metre of wave amplitude (m/m for translations and modal amplitudes, rad/m for rotations),
// rotations about the database's rotation centre.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/response/viscous.hpp"

namespace seaload {

namespace detail {
struct SolvedCases;
}

struct MotionModel {
  Eigen::MatrixXd mass;       // dofs x dofs about the rotation centre: kg, kg m, kg m^2
  Eigen::MatrixXd stiffness;  // restoring: hydrostatic, gravity and external (moorings)
  Eigen::MatrixXd damping;    // linear damping added to B(omega) (external, roll); empty: none
  std::vector<DragStrip> drag;  // cross-flow drag, linearized as `linearization` says
  DragLinearization linearization;
  std::vector<Fin> fins;        // act at forward speed only
};

struct MotionRaos {
  std::vector<Real> omega;           // rad/s, of the waves (earth frame)
  std::vector<Real> wave_direction;  // rad
  Real speed = 0;                    // m/s, forward (+x)
  // [frequency](wave direction): omega_e = omega0 - k0 U cos(beta), signed; empty at zero speed
  // (omega_e = omega). Responses oscillate at it: velocities are i omega_e times displacements.
  std::vector<Eigen::VectorXd> encounter_frequency;
  std::vector<std::string> dofs;
  Vec3 reference_point = Vec3::Zero();
  std::vector<Eigen::MatrixXcd> motion;  // [frequency](wave direction, dof)
  // The drag strips' linearized damping (N s/m) [frequency](direction, strip) and the iterations
  // the linearization took (the most over the cases); empty / 0 without drag.
  std::vector<Eigen::MatrixXd> drag_damping;
  int drag_iterations = 0;
  // The hydrodynamics of every case as solved (with the panel potentials when the database has
  // them): what sectional loads integrate.
  std::shared_ptr<const detail::SolvedCases> solved;
};

// InputError when the model's matrices do not match the database's dofs.
MotionRaos solve_motions(const HydroDatabase& db, const MotionModel& model);

// omega_e of frequency index f and direction h (omega[f] at zero speed).
Real encounter_frequency(const MotionRaos& motions, size_t f, size_t h);

// The undamped natural frequency of one dof alone: omega^2 (M_kk + A_kk(omega)) = C_kk, with A_kk
// linear between the database's frequencies; NumericalError when it is outside their range.
Real natural_frequency(const HydroDatabase& db, const MotionModel& model, int dof);

// Critical damping of one dof at its natural frequency: 2 sqrt(C_kk (M_kk + A_kk(omega_n))).
Real critical_damping(const HydroDatabase& db, const MotionModel& model, int dof);

// Motion of the body-fixed point p: u = xi_t + theta x (p - r) + sum_r p_r u_r(p), per wave
// direction (rows) and component x, y, z (columns), at frequency index f; `modal_displacement`:
// each generalised mode's displacement at p (from the structural model), one per mode or none
// (a rigid body).
Eigen::MatrixXcd point_displacement(const MotionRaos& motions, size_t f, const Vec3& point,
                                    const std::vector<Vec3>& modal_displacement = {});

// The incident wave's elevation at (p.x, p.y) per wave direction, exp(-i k (x cos beta + y sin beta))
// with k the (finite-depth) wavenumber of omega[f].
Eigen::VectorXcd incident_elevation(const MotionRaos& motions, size_t f, const Vec3& point, Real gravity, Real water_depth);

// The incident wave's orbital velocity at p per wave direction (rows) and component (columns),
// per metre of wave amplitude, at frequency index f (as the body meets it).
Eigen::MatrixXcd incident_velocity(const MotionRaos& motions, size_t f, const Vec3& point, Real gravity, Real water_depth);

// Relative vertical motion at p: the incident wave elevation minus the point's vertical motion
// (positive when the water rises relative to the point), per wave direction.
Eigen::VectorXcd relative_vertical_motion(const MotionRaos& motions, size_t f, const Vec3& point, Real gravity,
                                          Real water_depth, const std::vector<Vec3>& modal_displacement = {});

}  // namespace seaload
