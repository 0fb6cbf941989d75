// What the response tests build again and again: a motion model of mass and restoring only, the
// box they float, and a database solved on a mesh.
#pragma once
#include <vector>

#include "seaload/bem/solver.hpp"
#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/motions.hpp"

namespace seaload::test {

// A SWATH's displacement mass split over each side's lower hull (35 %) and half of the cross-deck
// (15 %), above the centre of buoyancy.
inline std::vector<MassItem> swath_mass_items(const SwathParameters& p, const Hydrostatics& h) {
  const Real total = h.water.density * h.volume, xb = h.centre_of_buoyancy.x();
  std::vector<MassItem> items;
  for (Real y : {-p.hull_spacing / 2, p.hull_spacing / 2}) {
    items.push_back({"hull", 0.35 * total, {xb, y, -6.0}, inertia_from_radii_of_gyration(0.35 * total, {1.5, 18, 18})});
    items.push_back({"deck", 0.15 * total, {xb, y / 2, 6.0}, inertia_from_radii_of_gyration(0.15 * total, {3, 15, 15})});
  }
  return items;
}

// Mass and restoring only: no added damping, drag or fins.
inline MotionModel rigid(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness) {
  MotionModel m;
  m.mass = mass;
  m.stiffness = stiffness;
  return m;
}

// The 6 x 2 x 1 m box most response tests float, meshed with about `panels` panels.
inline BoxParameters box_6x2x1() {
  BoxParameters p;
  p.length = 6;
  p.beam = 2;
  p.draft = 1;
  return p;
}
inline Mesh box_mesh(const BoxParameters& p, int panels) {
  MeshDensity d;
  d.target_panels = panels;
  return generate_box(p, d);
}

// The database of `mesh` at the frequencies and headings (deg), about `reference`.
inline HydroDatabase solve_database(const Mesh& mesh, const std::vector<Real>& omega, const std::vector<Real>& headings_deg,
                                    const Vec3& reference = Vec3::Zero()) {
  BemOptions o;
  o.reference_point = reference;
  for (Real h : headings_deg) o.headings_rad.push_back(h * pi / 180);
  const BemSolver solver(mesh, o);
  std::vector<FrequencyResult> results;
  for (Real w : omega) results.push_back(solver.solve(w));
  return make_hydro_database(solver, o, results);
}

}  // namespace seaload::test
