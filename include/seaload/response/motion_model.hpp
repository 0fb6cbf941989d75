// The equations of motion's model of a vessel from its hydrodynamic database and what a designer
// gives: the mass, the structure of its generalised modes, moorings, added roll damping, the
// cross-flow drag by components and the fins.
#pragma once
#include <vector>

#include "seaload/bem/solver.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/response/flexible.hpp"
#include "seaload/response/motions.hpp"

namespace seaload {

struct MotionModelSettings {
  MassProperties mass;
  // The generalised modes' structure (in the database's order of modes 7...) and their shapes
  // (for Newman's restoring); both empty for a rigid body.
  std::vector<StructuralMode> structure;
  std::vector<GeneralizedMode> mode_shapes;
  Eigen::MatrixXd external_stiffness, external_damping;  // 6 x 6 (moorings), empty: none
  Real roll_damping_fraction = 0;                        // of critical, at the roll natural frequency
  std::vector<DragComponent> drag;                       // none: no drag
  Real strip_length = 0;                                 // m; 0: a twentieth of the vessel's length
  // A sea-state linearization's spectrum at the database's frequencies.
  DragLinearization linearization;
  std::vector<Fin> fins;
};

// The model about the database's rotation centre. The restoring is the one the pressure
// integration assumes (panel_restoring_matrix: the sectional loads balance), or, for a database
// without panels, the hydrostatics of `wetted` about the rotation centre with the mass's gravity
// terms. InputError when the database lacks the rigid modes, its generalised modes do not match
// the structure's, drag needs panels it lacks, or the roll natural frequency (for the roll
// damping) lies outside its frequencies.
MotionModel build_motion_model(const HydroDatabase& db, const Mesh& wetted, const MotionModelSettings& settings);

// The wetted surface's extent along x (m): the vessel length L of lambda/L and of the strips.
Real waterline_length(const Mesh& wetted);

}  // namespace seaload
