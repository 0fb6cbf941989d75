// Viscous cross-flow drag and fixed fins, the damping that matters most for SWATH heave, pitch
// and roll, as linear terms of the equations of motion.
//
// Cross-flow drag (Morison type), strip by strip along x: f = 1/2 rho Cd A |w| w on a strip of
// projected area A, w the velocity of the strip relative to the incident wave's orbital velocity
// in the strip's cross-flow direction (vertical or lateral). Equivalent linearization (the same
// dissipation per cycle): regular waves of amplitude a, B = 1/2 rho Cd A (8 / 3 pi) a |W|
// (|W| per metre of wave amplitude); a sea state, B = 1/2 rho Cd A sqrt(8 / pi) sigma_w (Borgman),
// sigma_w^2 = Int |W|^2 S(omega0) d omega0 per heading. Iterated with the motions to convergence.
//
// Fixed horizontal fin at speed U: lift L = 1/2 rho U^2 S C_La K_W(B) alpha, upward, with the
// angle of attack alpha = -theta_5 + (w_wave - dz_fin/dt) / U; C_La of a low-aspect-ratio wing
// (Whicker & Fehlner 1958), 1.8 pi AR / (cos L sqrt(AR^2 / cos^4 L + 4) + 1.8), the effective aspect
// ratio twice the geometric one (the hull acts as a reflection plane) and the wing-body
// interference factor of slender-body theory (Pitts, Nielsen & Kaattari 1957, NACA Rep. 1307),
// K_W(B) = (2/pi) [(1 + t^4)(atan(1/2 (1/t - t)) / 2 + pi/4) - t^2 ((1/t - t) + 2 atan t)] / (1 - t)^2,
// t = r / (r + span) for a fin on a body of radius r. That gives damping c N N^T, stiffness
// c U N e_5^T and excitation c w_wave N with c = 1/2 rho U S C_La K, N = (e_z, (p - r) x e_z):
// all vanish at rest.
#pragma once
#include <string>
#include <vector>

#include "seaload/core/names.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/core/region.hpp"

namespace seaload {

// A part of the hull with its cross-flow drag coefficients (the intersection of half-spaces;
// e.g. the lower hulls below the struts' roots).
struct DragComponent {
  std::string name;
  std::vector<HalfSpace> region;
  Real cd_vertical = 1.0;  // circular section in cross flow (subcritical), the usual SWATH value
  Real cd_lateral = 1.0;
};

struct DragStrip {
  Vec3 position = Vec3::Zero();    // m, centre of the strip's projected area
  Vec3 direction = Vec3::UnitZ();  // the cross-flow direction
  Real drag_area = 0;              // Cd x projected area, m^2
};

// Strips of `length` (m) along x over the component's panels, each split across y where a gap
// wider than `length` separates its panels (one strip per hull of a twin hull): for each strip and direction
// (z, y) the projected area (the larger of sum (n . e) A over the panels facing +e and facing -e:
// a surface-piercing hull has no deck) and its centre (strips with no area in a direction are left
// out). InputError when the database has no panels.
std::vector<DragStrip> drag_strips(const PanelPotentials& panels, const DragComponent& component, Real length);

struct Fin {
  std::string name;
  Vec3 position = Vec3::Zero();  // m, the fin's centre of pressure
  Real area = 0;                 // m^2, planform of one fin
  Real span = 0;                 // m, from the root on the hull to the tip
  Real sweep_deg = 0;            // sweep of the quarter-chord line
  Real body_radius = 0;          // m, radius of the hull at the root (0: no interference)
};

Real fin_lift_slope(const Fin& fin);        // C_La per radian, Whicker & Fehlner with AR = 2 span^2 / S
Real wing_body_interference(const Fin& fin);  // K_W(B)

// The fins' linear terms at speed U about the reference point: damping c N N^T and stiffness
// c U N e_5^T summed over the fins (dofs x dofs).
struct FinTerms {
  Eigen::MatrixXd damping, stiffness;
};
FinTerms fin_terms(const std::vector<Fin>& fins, Real speed, Real water_density, const Vec3& reference, long dofs);

// How the drag is linearized: in regular waves of an amplitude, or in a sea state given by its
// spectrum S(omega0) (m^2 s/rad) at the motion's wave frequencies.
struct DragLinearization {
  enum class Kind { regular, sea_state } kind = Kind::regular;
  Real wave_amplitude = 1.0;   // m
  std::vector<Real> spectrum;  // sea state: S at each wave frequency of the grid
  Real tolerance = 1e-6;       // relative change of every strip's damping between iterations
  int max_iterations = 200;
};
template <>
struct EnumNames<DragLinearization::Kind> {
  static const std::vector<std::pair<DragLinearization::Kind, const char*>>& list() {
    static const std::vector<std::pair<DragLinearization::Kind, const char*>> v = {{DragLinearization::Kind::regular, "regular"}, {DragLinearization::Kind::sea_state, "sea_state"}};
    return v;
  }
};

}  // namespace seaload
