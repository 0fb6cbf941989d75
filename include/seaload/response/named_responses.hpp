// The responses a designer asks for, each a named transfer function per metre of wave amplitude:
// the motions (by dof name), the motions, velocities, accelerations and relative motions of points
// (NAME_motion_x, NAME_acceleration_z, NAME_relative_motion, ...), the load components at cuts
// (NAME_Fx ... NAME_Mz) and the stress components at stress points (NAME_sxx ... NAME_tzx).
#pragma once
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seaload/bem/solver.hpp"
#include "seaload/response/sectional_loads.hpp"
#include "seaload/response/stress.hpp"

namespace seaload {

// value[f](h): frequency f, wave direction h. `unit` is SI per metre of wave amplitude;
// `plot_unit` the unit it is shown in (report label markup: m/s^2/m), plot value = plot_scale x value.
struct NamedResponse {
  std::string name, unit, plot_unit;
  Real plot_scale = 1;
  std::vector<Eigen::VectorXcd> value;
};

// Six values per generalised mode, by mode name.
using ModalValues = std::vector<std::pair<std::string, Vec6>>;

// The free surface a point's disturbed relative motion is measured against, at the database's
// frequencies: the scattered wave's elevation there per wave direction (m per m of wave
// amplitude) and each dof's radiated wave's per unit velocity (m per m/s).
struct DisturbedSurface {
  std::vector<Eigen::VectorXcd> diffraction;  // [frequency](direction)
  std::vector<Eigen::VectorXcd> radiation;    // [frequency](dof)
};

// A point whose motion is wanted: any of motion, velocity, acceleration (x, y, z each),
// relative_motion and relative_velocity (vertical, against the incident wave), and
// disturbed_relative_motion and disturbed_relative_velocity (against the incident, scattered and
// radiated waves' surface there: for the database's motions at rest `disturbed` must be given;
// motions from an encounter-frequency grid, at any speed, carry it when the grid was prepared
// with the point among its surface_points).
struct ResponsePoint {
  std::string name;
  Vec3 position = Vec3::Zero();
  std::vector<std::string> quantities = {"motion", "acceleration"};
  // With generalised modes: each mode's displacement there (m per unit modal amplitude), by name.
  std::vector<std::pair<std::string, Vec3>> modal_displacement;
  std::optional<DisturbedSurface> disturbed;
};

// The disturbed surface at the point's horizontal position on the mean free surface, from the
// solver the database was solved with (zero speed): eta = -(i omega / g) phi there
// (BemSolver::field_potential). InputError when the database has no panel potentials or they are
// not on the solver's panels.
DisturbedSurface disturbed_surface(const BemSolver& solver, const HydroDatabase& db, const Vec3& point);
const std::vector<std::string>& point_quantities();  // the valid quantities

// A cut and which of its components Fx, Fy, Fz, Mx, My, Mz are wanted. With generalised modes the
// loads are the modal summation of the structural model's modal loads at the cut (N, N m per unit
// modal amplitude); without, pressure integration over the part (sectional_loads.hpp).
// Moments are taken about `moment_reference` (default: the cut's point), e.g. the section's
// neutral axis while the plane stays where it is: M_r = M_p + (p - r) x F. With `non_dimensional`
// each component is also given as Keane et al. (1991, Table 3) give them: forces over
// rho g V a / L, moments over rho g V a (V the displaced volume, L the vessel's length, per unit
// wave amplitude a), named NAME_Fx_nd ... NAME_Mz_nd.
struct CutRequest {
  Cut cut;
  std::vector<std::string> components = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  ModalValues modal_loads;
  std::optional<Vec3> moment_reference;
  bool non_dimensional = false;
};
const std::vector<std::string>& load_components();  // Fx ... Mz

// A stress point: the structural model's stress components (sxx, syy, szz, txy, tyz, tzx, Pa per
// unit modal amplitude) of each generalised mode there.
struct StressRequest {
  std::string name;
  ModalValues modal_stress;
};

struct ResponseRequests {
  std::vector<ResponsePoint> points;
  std::vector<CutRequest> cuts;
  std::vector<StressRequest> stresses;
  // For non-dimensional cut loads: the displaced volume (m^3) and the vessel's length (m).
  Real displaced_volume = 0, vessel_length = 0;
};

// Evaluates the requested responses for motions solved from `db` with `model` (at any speed, in
// any sea state): a cut's part hydrodynamics is prepared once per set of solved cases and reused.
// `db`, `model` and `mass_items` must outlive it.
class ResponseSet {
 public:
  ResponseSet(const HydroDatabase& db, const MotionModel& model, const std::vector<MassItem>& mass_items, ResponseRequests requests);
  // All the responses, or those of the motions and of the points, cuts and stresses some of
  // `wanted` belong to (NAME_...). InputError when a generalised mode lacks its modal values.
  // Safe to call from several threads at once.
  std::vector<NamedResponse> evaluate(const MotionRaos& motions, const std::vector<std::string>& wanted = {});
  // Drops what evaluate kept for the cases of `motions` (a search evaluates many once each).
  void forget(const MotionRaos& motions);
  const ResponseRequests& requests() const { return requests_; }

 private:
  const CutLoads* cut_loads(const MotionRaos& motions, size_t cut);
  const HydroDatabase& db_;
  const MotionModel& model_;
  const std::vector<MassItem>& mass_items_;
  ResponseRequests requests_;
  std::map<std::pair<const void*, size_t>, CutLoads> prepared_;  // its entries stay in place as it grows
  std::mutex prepared_lock_;
};

// RMS von Mises stress of a stress point per wave direction, in the sea state whose spectrum
// S(omega0) is given at the motions' wave frequencies: sqrt(tr(Q Sigma)) with the components'
// covariance (trapezoidal weights S d omega0; stress.hpp).
std::vector<Real> von_mises_rms_by_direction(const MotionRaos& motions, const StressRequest& point, const std::vector<Real>& spectrum);

}  // namespace seaload
