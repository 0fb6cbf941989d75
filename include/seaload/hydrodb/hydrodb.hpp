// The hydrodynamic database: added mass, damping and exciting forces over frequency and wave
// direction, and its NetCDF-4 file in Capytaine's dataset layout. Time factor e^{+i omega t}.
#pragma once
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "seaload/core/names.hpp"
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
  bool rotation_center_stated = true;          // false: the file did not say (Capytaine's files); origin assumed
  std::string source = "seaload panel solver"; // provenance, written into files
  // False when a file gives only the total exciting force (WAMIT's .3): it is held as
  // `diffraction`, the Froude-Krylov part zero, and written as excitation_force alone.
  bool froude_krylov_known = true;
  std::vector<Real> omega;                     // rad/s
  std::vector<Real> wave_direction;            // rad (docs/architecture.md convention)
  std::vector<std::string> dofs;               // surge, sway, heave, roll, pitch, yaw, then generalised modes
  // Per frequency, dofs x dofs: (k, j) = force on dof k per unit acceleration / velocity of dof j.
  std::vector<Eigen::MatrixXd> added_mass, radiation_damping;
  // Per frequency, wave directions x dofs, per unit wave amplitude.
  std::vector<Eigen::MatrixXcd> froude_krylov, diffraction;
  // dofs x dofs when known (empty otherwise).
  Eigen::MatrixXd hydrostatic_stiffness, inertia_matrix;
  // The added mass in the limits omega -> 0 and omega -> infinity (dofs x dofs) when a file gives
  // them (WAMIT's and HAMS's limit rows), empty otherwise.
  Eigen::MatrixXd zero_frequency_added_mass, infinite_frequency_added_mass;
  PanelPotentials panels;  // when the database keeps them


  Eigen::MatrixXcd excitation(size_t frequency) const { return froude_krylov[frequency] + diffraction[frequency]; }
  // InputError naming what does not fit (sizes, sorting).
  void check(const std::string& source) const;
};

// The database with the given wave directions (rad, each one it has), in that order.
HydroDatabase with_wave_directions(const HydroDatabase& db, const std::vector<Real>& directions_rad);

// Rigid-body dof names as seaload says them (surge ... yaw), whatever the case or a body prefix
// ("Heave", "HEAVE", "body__Heave" -> "heave"); other names unchanged.
std::string canonical_dof_name(const std::string& name);
// The name Capytaine gives a dof ("heave" -> "Heave"); generalised modes unchanged.
std::string capytaine_dof_name(const std::string& name);

// Writes NetCDF-4 (atomically): dimensions omega, wave_direction, radiating_dof, influenced_dof,
// complex (re, im); variables added_mass and radiation_damping (omega, radiating_dof,
// influenced_dof), Froude_Krylov_force, diffraction_force and excitation_force (complex, omega,
// wave_direction, influenced_dof), hydrostatic_stiffness and inertia_matrix (influenced_dof,
// radiating_dof) when known; the panel data when kept (seaload's own variables, outside
// Capytaine's layout: dimensions panel and xyz; panel_centroid, panel_normal (panel, xyz),
// panel_area (panel), panel_second_moment (panel, xyz, xyz), and complex radiation_potential
// (complex, omega, radiating_dof, panel), incident_potential and diffraction_potential (complex,
// omega, wave_direction, panel), incident_moment (complex, omega, wave_direction, panel, xyz));
// scalar variables rho, g, water_depth, forward_speed (0) and body_name and coordinates freq,
// period, wavenumber, wavelength along omega as Capytaine writes them, so that Capytaine's and
// WEC-Sim's readers open it unchanged: dof names as Capytaine's (Surge ... Yaw), wave directions
// increasing, and the values in Capytaine's time convention e^{-i omega t} (conjugated on
// writing; seaload works in e^{+i omega t} inside), as the attribute time_convention says;
// attributes rotation_center and source.
void write_hydrodb_netcdf(const std::filesystem::path& path, const HydroDatabase& db);

// Reads our files and Capytaine's, NetCDF-3 or -4: dofs as strings or character arrays, matched
// by name (rigid ones in the order surge ... yaw, any case, a single body's prefix dropped; several
// bodies refused), rho, g, water_depth as scalar variables or attributes, a non-zero forward_speed
// refused, values conjugated unless the file says exp(+i omega t), frequencies with NaN values
// dropped with a warning naming them. Capytaine's files do not record the rotation centre:
// rotation_center_stated is false then. InputError naming the file and the missing or malformed
// variable.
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
// What the first column of the files holds: WAMIT's period (s) or, for HAMS, its
// Output_frequency_type (ControlFile.in): 1 deep-water wavenumber, 2 finite-depth wavenumber
// (rad/m), 3 frequency (rad/s), 4 period (s), 5 wavelength (m).
enum class FrequencyColumn { period, deep_water_wavenumber, wavenumber, omega, wavelength };
template <>
struct EnumNames<FrequencyColumn> {
  static const std::vector<std::pair<FrequencyColumn, const char*>>& list() {
    static const std::vector<std::pair<FrequencyColumn, const char*>> v = {
        {FrequencyColumn::period, "period"}, {FrequencyColumn::deep_water_wavenumber, "deep_water_wavenumber"},
        {FrequencyColumn::wavenumber, "wavenumber"}, {FrequencyColumn::omega, "omega"}, {FrequencyColumn::wavelength, "wavelength"}};
    return v;
  }
};
struct WamitOptions {
  Real length = 1.0;  // ULEN, m
  WaterProperties water;
  FrequencyColumn frequency_column = FrequencyColumn::period;
};
// What WAMIT's log STEM.out says of the run (when it is beside the numeric files) or HAMS's
// ControlFile.in: gravity, ULEN, depth, the body's origin, the number of bodies, and the body's
// mass properties as the log lists them (non-dimensional: volume / ULEN^3, centre of gravity and
// radii of gyration about the body's axes / ULEN); unset when not said.
struct WamitRunSettings {
  std::optional<Real> gravity, length, depth, volume;
  std::optional<Vec3> origin, centre_of_gravity;
  std::optional<Mat3> radii_of_gyration;
  int bodies = 1;
  std::optional<FrequencyColumn> frequency_column;
};
WamitRunSettings read_wamit_run_settings(const std::filesystem::path& numeric_file);
// Several bodies (NBODY > 1 in the log) are refused, as are more than six modes without a log
// to tell bodies from generalised modes. The exciting force is the total one
// (froude_krylov_known false). With the log's mass properties, the inertia matrix WAMIT used
// about the body's origin: mass rho V, the centre of gravity's couplings and I_ij = m r_ij |r_ij|
// (WAMIT's radii of gyration XPRDCT).
HydroDatabase read_wamit(const std::filesystem::path& file, const WamitOptions& options = {});

// Writes STEM.1, STEM.3 and STEM.hst (when the restoring is known) in WAMIT's layout and
// non-dimensionalisation with ULEN `length` (a header line, periods, the PER = -1/0 rows of the
// limit added masses when known), which read_wamit reads back.
void write_wamit(const std::filesystem::path& stem, const HydroDatabase& db, Real length = 1.0);

// The same database as CSV tables (atomically): radiation.csv with columns
// omega,radiating_dof,influenced_dof,added_mass,radiation_damping and excitation.csv with
// omega,heading_deg,dof,froude_krylov_re,froude_krylov_im,diffraction_re,diffraction_im,excitation_re,excitation_im.
void write_radiation_csv(const std::filesystem::path& path, const HydroDatabase& db);
void write_excitation_csv(const std::filesystem::path& path, const HydroDatabase& db);

}  // namespace seaload
