// Hydrostatics of a wetted-surface mesh (SI units), by surface integrals over its flat triangles
// (exact for the piecewise-flat surface); a half/quarter mesh is expanded first.
//
// Restoring matrix about a reference point r (WAMIT User Manual, section 3.1; Capytaine's
// hydrostatic stiffness), with x, y, z measured from r:
//   C33 = rho g Awp            C34 = rho g Int y dA          C35 = -rho g Int x dA
//   C44 = rho g Int y^2 dA + rho g V zB - m g zG             C45 = -rho g Int x y dA
//   C55 = rho g Int x^2 dA + rho g V zB - m g zG
//   C46 = -rho g V xB + m g xG                                C56 = -rho g V yB + m g yG
// (C43, C53, C54 mirror C34, C35, C45; C64 and C65 are zero.) Without a mass model the m g terms
// are left out: the buoyancy part alone.
#pragma once
#include "seaload/core/types.hpp"
#include "seaload/mesh/mesh.hpp"

namespace seaload {

struct HydrostaticsOptions {
  WaterProperties water;                       // density and gravity (the depth does not matter here)
  Vec3 reference_point = Vec3::Zero();         // m, the point the restoring matrix is taken about
};

struct Hydrostatics {
  Real volume = 0;                           // m^3, mean of the three estimates
  Vec3 volume_estimates = Vec3::Zero();      // Int x n_x, Int y n_y, Int z n_z over the wetted surface
  Vec3 centre_of_buoyancy = Vec3::Zero();    // m
  Real wetted_area = 0;                      // m^2
  Real waterplane_area = 0;                  // m^2
  Eigen::Vector2d waterplane_centroid = Eigen::Vector2d::Zero();  // (x_F, y_F), m
  // Second moments of the waterplane about axes through its centroid, m^4:
  Real waterplane_inertia_transverse = 0;    // Int (y - y_F)^2 dA (about the axis parallel to x)
  Real waterplane_inertia_longitudinal = 0;  // Int (x - x_F)^2 dA (about the axis parallel to y)
  Real waterplane_product = 0;               // Int (x - x_F)(y - y_F) dA
  Real bm_transverse = 0, bm_longitudinal = 0;  // m, I / V
  Vec3 reference_point = Vec3::Zero();
  Mat6 buoyancy_restoring = Mat6::Zero();    // restoring matrix without the m g terms, SI
  WaterProperties water;
};

Hydrostatics compute_hydrostatics(const Mesh& mesh, const HydrostaticsOptions& options = {});

}  // namespace seaload
