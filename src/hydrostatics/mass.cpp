#include "seaload/hydrostatics/mass.hpp"

#include "seaload/core/errors.hpp"

namespace seaload {

namespace {
Mat3 skew(const Vec3& r) {
  Mat3 s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}
// Inertia about a point displaced by d from the CoG (parallel-axis theorem).
Mat3 shifted_inertia(const Mat3& about_cog, Real mass, const Vec3& d) {
  return about_cog + mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}
}  // namespace

Mat3 inertia_from_radii_of_gyration(Real mass, const Vec3& k) {
  return mass * k.cwiseProduct(k).asDiagonal();
}

MassProperties combine_mass_items(const std::vector<MassItem>& items) {
  if (items.empty()) throw InputError("the mass item list is empty");
  MassProperties total;
  Vec3 first_moment = Vec3::Zero();
  for (const MassItem& it : items) {
    if (!(it.mass > 0)) throw InputError("mass item '" + it.name + "' must have a positive mass");
    total.mass += it.mass;
    first_moment += it.mass * it.position;
  }
  total.centre_of_gravity = first_moment / total.mass;
  for (const MassItem& it : items)
    total.inertia_about_cog += shifted_inertia(it.inertia_about_own_cog, it.mass, it.position - total.centre_of_gravity);
  return total;
}

Mat6 rigid_body_mass_matrix(const MassProperties& m, const Vec3& reference) {
  const Vec3 r = m.centre_of_gravity - reference;
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = m.mass * Mat3::Identity();
  M.topRightCorner<3, 3>() = -m.mass * skew(r);
  M.bottomLeftCorner<3, 3>() = m.mass * skew(r);
  M.bottomRightCorner<3, 3>() = shifted_inertia(m.inertia_about_cog, m.mass, r);
  return M;
}

Stability compute_stability(const Hydrostatics& h, const MassProperties& m) {
  if (!(m.mass > 0)) throw InputError("the mass must be positive");
  Stability s;
  const Vec3 g = m.centre_of_gravity - h.reference_point;
  const Real mg = m.mass * h.water.gravity;
  s.restoring = h.buoyancy_restoring;
  s.restoring(3, 3) -= mg * g.z();
  s.restoring(4, 4) -= mg * g.z();
  s.restoring(3, 5) += mg * g.x();
  s.restoring(4, 5) += mg * g.y();
  const Real zb = h.centre_of_buoyancy.z(), zg = m.centre_of_gravity.z();
  s.gm_transverse = zb + h.bm_transverse - zg;
  s.gm_longitudinal = zb + h.bm_longitudinal - zg;
  s.mass_matrix = rigid_body_mass_matrix(m, h.reference_point);
  const Real buoyant_mass = h.water.density * h.volume;
  s.mass_imbalance = (m.mass - buoyant_mass) / buoyant_mass;
  s.cog_cob_offset = {m.centre_of_gravity.x() - h.centre_of_buoyancy.x(),
                      m.centre_of_gravity.y() - h.centre_of_buoyancy.y()};
  return s;
}

}  // namespace seaload
