// Loads transmitted across a cut through the structure, in body axes: on the part on the side
// the cut's normal points to, from the rest of the structure, about the cut's point,
//   F_cut = -omega_e^2 M_P xi - F_external,P
// (Newton for the part P). External: the pressure of the incident, scattered and radiated waves on
// the part's panels, the hydrostatic pressure change -rho g u_z and the part's weight turned into
// body axes (m_P g (theta_2, -theta_1, 0) at its centre of gravity), the linearized drag of the
// model's strips in the part, -b_s (v_s - v_wave,s) along each strip, and the lift of its fins;
// a strip or fin centred on the cut plane counts half. At zero speed the pressure is
// p = -i omega rho (phi_I + phi_D) + omega^2 rho sum_j xi_j phi_j (phi_I with its variation over each
// panel). At speed U (the encounter-frequency method of forward_speed.hpp) the part's radiation
// and diffraction forces get the m-terms and Tuck's theorem on the part's own panels, exactly as
// the whole body's do, and the incident pressure keeps omega0: so the parts of any cut add up to
// the equations of motion and the loads on the two sides are equal and opposite. Tuck's theorem
// (Int n_k dphi/dx dS = Int m_k phi dS) holds for a part whose wetted panels close on the
// waterline (a SWATH's half at the centreplane, everything below a cross-deck cut); for a cut
// through the wetted surface the line integral along the cut, like the waterline's, is left out.
// External linear forces (moorings, added roll damping) act on no panel and are left out.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "seaload/hydrostatics/mass.hpp"
#include "seaload/response/motions.hpp"
#include "seaload/core/region.hpp"

namespace seaload {

class BemSolver;

// The part is the intersection of the half-space `plane` and any `bounds` (e.g. the port hull
// only, for a cut at a strut/lower-hull junction). Panels belong to it by their centroid, mass
// items by their position.
struct Cut {
  std::string name;
  HalfSpace plane;
  std::vector<HalfSpace> bounds;
};

// The six components Fx, Fy, Fz, Mx, My, Mz (N, N m).
using SectionalLoad = Eigen::Matrix<Complex, 6, 1>;

// Per frequency, wave directions x 6, per metre of wave amplitude, for motions solved from this
// database (solve_motions) or at speed with the solver that made it (solve_motions_at_speed)
// with `model` (its drag strips and fins). InputError when the database has no panel potentials,
// has generalised modes, or a mass item lies on the cut plane.
std::vector<Eigen::MatrixXcd> sectional_loads(const HydroDatabase& db, const MotionRaos& motions, const MotionModel& model,
                                              const std::vector<MassItem>& mass_items, const Cut& cut);

// The same, prepared once for the cases of `motions` (the part's load per unit motion and its
// wave load per case, which do not depend on the drag's linearization), then evaluated for any
// motions solved from those cases (SeaStateMotions' per sea state) at the cost of a few products.
class CutLoads {
 public:
  CutLoads(const HydroDatabase& db, const MotionRaos& motions, const MotionModel& model, const std::vector<MassItem>& mass_items,
           const Cut& cut);
  std::vector<Eigen::MatrixXcd> loads(const MotionRaos& motions) const;

 private:
  struct Case {
    Eigen::Matrix<Complex, 6, 6> per_motion;  // about the reference point, in the frame solved
    Eigen::Matrix<Complex, 6, 1> wave;
    std::vector<Complex> strip_wave;          // the wave's velocity along each strip
  };
  std::shared_ptr<const detail::SolvedCases> solved_;
  std::vector<DragStrip> drag_;
  std::vector<Real> strip_share_;
  std::vector<Eigen::VectorXd> strip_direction_;
  std::vector<std::vector<Case>> cases_;  // [frequency][direction]
  Vec3 reference_, point_;
};

// The linear pressure at each panel of the database (the panel's mean), Pa per metre of wave
// amplitude, for rigid-body motions solved with its panel potentials, frequency index f and wave
// direction h, at the motions' speed U (the encounter-frequency method, forward_speed.hpp):
//   p = -i omega0 rho phi_I - rho (i omega_e - U d/dx)(phi_D + sum_j Phi_j xi_j) - rho g u_z,
// Phi_j the radiation potentials per unit displacement (with the m-terms at speed), u_z =
// xi_3 + theta_1 (y - r_y) - theta_2 (x - r_x) the panel's vertical displacement (the hydrostatic
// pressure change as it moves), d/dx on the panels by PanelDerivativeX with the normal
// derivatives of the body conditions. At rest, over a cut's part, -Int p n dA with the part's
// weight in body axes and inertia gives the cut's load (the panels' first moments of the incident
// and hydrostatic parts aside: the centroid value holds for forces, the moments need them); at
// speed the cut load takes -U d/dx by Tuck's theorem with the uniform stream's m-terms instead (a
// slender-hull approximation), so there the two agree only as far as the part is slender.
// Motions from an encounter-frequency grid (at speed) need the solver the database was solved with
// for the scattered wave on the panels (one panel solve). InputError with generalised modes or
// without panel potentials.
Eigen::VectorXcd panel_pressures(const HydroDatabase& db, const MotionRaos& motions, size_t f, size_t h, const BemSolver* solver = nullptr);

// The still-water load across the cut (hydrostatic pressure -rho g z on the part's panels and the
// part's weight), the same components.
Vec6 still_water_sectional_load(const HydroDatabase& db, const std::vector<MassItem>& mass_items, const Cut& cut);

// The restoring matrix of the whole body that these loads assume (hydrostatic pressure and weight
// in body axes, about the rotation centre): rigid dofs only, zero elsewhere. For a body in
// equilibrium it equals the hydrostatic restoring with the gravity terms.
Eigen::MatrixXd panel_restoring_matrix(const HydroDatabase& db, const MassProperties& mass);

}  // namespace seaload
