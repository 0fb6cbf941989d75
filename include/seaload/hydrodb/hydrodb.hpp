// The hydrodynamic database: added mass, damping and exciting forces over frequency and wave
// direction, and its NetCDF-4 file in Capytaine's dataset layout. Time factor e^{+i omega t}.
#pragma once
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

// The body surface's panels and the potentials on them, for pressures and sectional loads.
// Optional: empty when a database comes without them (Capytaine's files).
struct PanelPotentials {
  std::vector<Vec3> centroid, normal;  // m; unit normals into the fluid
  std::vector<Real> area;              // m^2
  std::vector<Mat3> second_moment;     // Int (x - c)(x - c)^T dA over each panel about its centroid, m^4
  // Per frequency: panels x dofs (radiation, per unit velocity of the dof) and panels x wave
  // directions (incident, as its mean over each panel, and scattered, per unit wave amplitude),
  // m^2/s; and panels x 3 wave directions, Int phi_incident (x - c) dA (columns 3h..3h+2, m^5/s),
  // for the Froude-Krylov moments.
  std::vector<Eigen::MatrixXcd> radiation, incident, diffraction, incident_moment;
  bool empty() const { return area.empty(); }
};

struct HydroDatabase {
  WaterProperties water;                       // what it was solved in
  Vec3 rotation_center = Vec3::Zero();         // m, reference point of the rotational modes
  std::vector<Real> omega;                     // rad/s
  std::vector<Real> wave_direction;            // rad (docs/architecture.md convention)
  std::vector<std::string> dofs;               // surge, sway, heave, roll, pitch, yaw, then generalised modes
  // Per frequency, dofs x dofs: (k, j) = force on dof k per unit acceleration / velocity of dof j.
  std::vector<Eigen::MatrixXd> added_mass, radiation_damping;
  // Per frequency, wave directions x dofs, per unit wave amplitude.
  std::vector<Eigen::MatrixXcd> froude_krylov, diffraction;
  // dofs x dofs when known (empty otherwise).
  Eigen::MatrixXd hydrostatic_stiffness, inertia_matrix;
  PanelPotentials panels;  // when the database keeps them


  Eigen::MatrixXcd excitation(size_t frequency) const { return froude_krylov[frequency] + diffraction[frequency]; }
  // InputError naming what does not fit (sizes, sorting).
  void check(const std::string& source) const;
};

// Writes NetCDF-4 (atomically): dimensions omega, wave_direction, radiating_dof, influenced_dof,
// complex (re, im); variables added_mass and radiation_damping (omega, radiating_dof,
// influenced_dof), Froude_Krylov_force, diffraction_force and excitation_force (complex, omega,
// wave_direction, influenced_dof), hydrostatic_stiffness and inertia_matrix (influenced_dof,
// radiating_dof) when known; the panel data when kept (seaload's own variables, outside
// Capytaine's layout: dimensions panel and xyz; panel_centroid, panel_normal (panel, xyz),
// panel_area (panel), panel_second_moment (panel, xyz, xyz), and complex radiation_potential
// (complex, omega, radiating_dof, panel), incident_potential and diffraction_potential (complex,
// omega, wave_direction, panel), incident_moment (complex, omega, wave_direction, panel, xyz));
// attributes rho, g, water_depth, rotation_center and
// time_convention = "exp(+i omega t)".
void write_hydrodb_netcdf(const std::filesystem::path& path, const HydroDatabase& db);

// Reads our files and Capytaine's (whose forces are exp(-i omega t): conjugated here; rho, g and
// water_depth may be scalar variables there). InputError naming the file and the missing or
// malformed variable.
HydroDatabase read_hydrodb_netcdf(const std::filesystem::path& path);

// Transfer functions for a NetCDF file of RAOs: one response per metre of wave amplitude,
// value[speed][frequency](heading), at `speeds_kn` (a subset of the file's speeds).
struct RaoSeries {
  std::string name;  // a NetCDF variable name: letters, digits, '_'
  std::string unit;  // SI per metre of wave amplitude
  std::vector<Real> speeds_kn;
  std::vector<std::vector<Eigen::VectorXcd>> value;
};

// Writes (atomically) dimensions omega (rad/s), heading_deg, speed_kn and complex (re, im), and one
// variable per response (complex, speed_kn, heading_deg, omega) with its units; NaN at speeds the
// response lacks; time_convention = "exp(+i omega_e t)".
void write_rao_netcdf(const std::filesystem::path& path, const std::vector<Real>& omega, const std::vector<Real>& heading_deg,
                      const std::vector<Real>& speeds_kn, const std::vector<RaoSeries>& responses);

// WAMIT's output files STEM.1 (added mass, damping), STEM.3 (exciting forces; STEM.2 when there
// is no .3) and STEM.hst (restoring, optional), given any of them; dimensional with these values
// (WAMIT's files do not hold them). The exciting force comes as the diffraction force with a zero
// Froude-Krylov part. InputError naming the file and line.
struct WamitOptions {
  Real length = 1.0;  // ULEN, m
  WaterProperties water;
};
HydroDatabase read_wamit(const std::filesystem::path& file, const WamitOptions& options = {});

// The same database as CSV tables (atomically): radiation.csv with columns
// omega,radiating_dof,influenced_dof,added_mass,radiation_damping and excitation.csv with
// omega,heading_deg,dof,froude_krylov_re,froude_krylov_im,diffraction_re,diffraction_im,excitation_re,excitation_im.
void write_radiation_csv(const std::filesystem::path& path, const HydroDatabase& db);
void write_excitation_csv(const std::filesystem::path& path, const HydroDatabase& db);

}  // namespace seaload
