#include "seaload/response/motion_model.hpp"

#include <algorithm>

#include "seaload/core/errors.hpp"
#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/response/sectional_loads.hpp"

namespace seaload {

namespace {

Eigen::MatrixXd padded(const Mat6& rigid, size_t dofs) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(dofs, dofs);
  m.topLeftCorner<6, 6>() = rigid;
  return m;
}

// Structural generalised mass, stiffness and damping, and Newman's generalised restoring.
void add_generalized_modes(const HydroDatabase& db, const MotionModelSettings& s, MotionModel& model) {
  const size_t flexible = db.dofs.size() - 6;
  if (s.structure.size() != flexible)
    throw InputError("the database's " + std::to_string(flexible) + " generalised mode(s) need their structural mass and stiffness, " +
                     std::to_string(s.structure.size()) + " given");
  if (flexible == 0) return;
  ModeShapesAtPanels shapes;
  for (const GeneralizedMode& m : s.mode_shapes) shapes.displacement.push_back(displacement_at_panels(m, db.panels.centroid));
  // Newman's z D term for modes given as fields (a structural model's: the divergence of its
  // displacement field); modes given at the panels have none.
  if (std::any_of(s.mode_shapes.begin(), s.mode_shapes.end(), [](const GeneralizedMode& m) { return bool(m.field); }))
    for (const GeneralizedMode& m : s.mode_shapes) {
      std::vector<Real> divergence(db.panels.centroid.size(), 0.0);
      if (m.field) {
        const std::vector<Mat3> g = displacement_gradient_at_panels(m, db.panels.centroid);
        for (size_t i = 0; i < g.size(); ++i) divergence[i] = g[i].trace();
      }
      shapes.divergence.push_back(std::move(divergence));
    }
  model.stiffness += generalized_restoring(db.panels, shapes, db.rotation_center, db.water.density, db.water.gravity);
  for (size_t k = 0; k < flexible; ++k) {
    const StructuralMode& sm = s.structure[k];
    if (sm.name != db.dofs[6 + k])
      throw InputError("generalised mode " + std::to_string(k + 1) + " is '" + sm.name + "' in the structure, '" + db.dofs[6 + k] +
                       "' in the database");
    model.mass(6 + k, 6 + k) += sm.mass;
    model.stiffness(6 + k, 6 + k) += sm.stiffness;
    model.damping(6 + k, 6 + k) += sm.damping;
  }
}

}  // namespace

Real waterline_length(const Mesh& wetted) {
  Real xmin = 1e300, xmax = -1e300;
  for (const Vec3& v : wetted.vertices) xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x());
  return xmax - xmin;
}

MotionModel build_motion_model(const HydroDatabase& db, const Mesh& wetted, const MotionModelSettings& s) {
  if (db.dofs.size() < 6) throw InputError("the motions need the six rigid-body modes in the database; it has " + std::to_string(db.dofs.size()));
  const size_t dofs = db.dofs.size();
  MotionModel model;
  model.mass = padded(rigid_body_mass_matrix(s.mass, db.rotation_center), dofs);
  if (db.panels.empty()) {
    if (!s.drag.empty()) throw InputError("viscous drag needs the panels of a database seaload solved; this one has none");
    HydrostaticsOptions ho{db.water, db.rotation_center};
    model.stiffness = padded(compute_stability(compute_hydrostatics(wetted, ho), s.mass).restoring, dofs);
  } else {
    model.stiffness = panel_restoring_matrix(db, s.mass);
  }
  model.damping = Eigen::MatrixXd::Zero(dofs, dofs);
  add_generalized_modes(db, s, model);
  if (s.external_stiffness.size()) model.stiffness.topLeftCorner<6, 6>() += s.external_stiffness;
  if (s.external_damping.size()) model.damping.topLeftCorner<6, 6>() += s.external_damping;
  if (!s.drag.empty()) {
    const Real strip = s.strip_length > 0 ? s.strip_length : waterline_length(wetted) / 20;
    for (const DragComponent& c : s.drag)
      for (const DragStrip& d : drag_strips(db.panels, c, strip)) model.drag.push_back(d);
    model.linearization = s.linearization;
  }
  model.fins = s.fins;
  if (s.roll_damping_fraction > 0) {
    Real critical = 0;
    try {
      critical = critical_damping(db, model, 3);
    } catch (const NumericalError& e) {
      throw InputError(std::string("roll_damping_fraction: ") + e.what() + "; widen the database's frequencies");
    }
    model.damping(3, 3) += s.roll_damping_fraction * critical;
  }
  return model;
}

}  // namespace seaload
