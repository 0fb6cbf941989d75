// Mass model: total mass, centre of gravity and inertia, from totals or from a list of items,
// and the stability figures and full restoring matrix that follow with the hydrostatics.
#pragma once
#include <string>
#include <vector>

#include "seaload/hydrostatics/hydrostatics.hpp"

namespace seaload {

struct MassProperties {
  Real mass = 0;                            // kg
  Vec3 centre_of_gravity = Vec3::Zero();    // m
  Mat3 inertia_about_cog = Mat3::Zero();    // kg m^2, about axes through the CoG parallel to x, y, z
};

// A part of the mass model: mass, the position of its own centre of gravity, its own inertia.
struct MassItem {
  std::string name;
  Real mass = 0;
  Vec3 position = Vec3::Zero();
  Mat3 inertia_about_own_cog = Mat3::Zero();
};

// Inertia m diag(kxx^2, kyy^2, kzz^2) from radii of gyration about the CoG.
Mat3 inertia_from_radii_of_gyration(Real mass, const Vec3& radii);

// Totals of a list of items (parallel-axis theorem). InputError if the list is empty or a mass <= 0.
MassProperties combine_mass_items(const std::vector<MassItem>& items);

// 6x6 rigid-body mass matrix about `reference`: [m I, -m S(r); m S(r), I_ref], r = CoG - reference,
// S(r) v = r x v, I_ref = I_G + m (|r|^2 I - r r^T).
Mat6 rigid_body_mass_matrix(const MassProperties& mass, const Vec3& reference);

struct Stability {
  Real gm_transverse = 0, gm_longitudinal = 0;  // m, zB + BM - zG
  Mat6 restoring = Mat6::Zero();                // with the m g terms, about the hydrostatics' reference point
  Mat6 mass_matrix = Mat6::Zero();              // rigid-body mass matrix about the same point
  Real mass_imbalance = 0;                      // (m - rho V) / (rho V)
  Eigen::Vector2d cog_cob_offset = Eigen::Vector2d::Zero();  // (xG - xB, yG - yB), m
};

Stability compute_stability(const Hydrostatics& hydrostatics, const MassProperties& mass);

}  // namespace seaload
