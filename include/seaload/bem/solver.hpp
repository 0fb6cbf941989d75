// Frequency-domain radiation and diffraction by constant-strength panels with the free-surface
// Green function (infinite or finite depth), zero forward speed, time factor e^{+i omega t}. One LU
// factorisation per frequency (per symmetry sub-problem) serves all right-hand sides.
#pragma once
#include <complex>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "seaload/core/names.hpp"
#include "seaload/core/types.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/mesh/mesh.hpp"

namespace seaload {

// Source formulation: phi = sum sigma_j Int_j G, solved for the source densities from the normal
// velocities (Hess & Smith 1964). Potential formulation: Green's second identity,
// 2 pi phi_i - sum_j phi_j Int_j dG/dn_xi = -sum_j (dphi/dn)_j Int_j G, solved for the potentials
// directly. Measured on a sphere in unbounded fluid (A33 = 0.5 rho V; flat panels): source 3.9 % / 2.4 % high
// at 400 / 1600 panels (first order), potential 1.3 % / 0.35 % low (second order, the
// inscribed volume's deficit): the potential formulation is the default.
enum class BemFormulation { potential, source };
template <>
struct EnumNames<BemFormulation> {
  static const std::vector<std::pair<BemFormulation, const char*>>& list() {
    static const std::vector<std::pair<BemFormulation, const char*>> v = {{BemFormulation::potential, "potential"}, {BemFormulation::source, "source"}};
    return v;
  }
};

struct BemOptions {
  BemFormulation formulation = BemFormulation::potential;
  WaterProperties water;
  Vec3 reference_point = Vec3::Zero();  // rotation centre of modes 4-6
  std::vector<Real> headings_rad;       // diffraction problems (wave direction, docs/architecture.md)
  // Irregular frequencies removed by the extended boundary integral equation with an interior
  // free-surface lid (the mesh's lid panels, or made from the waterline when it has none).
  // Potential formulation only (the source formulation refuses it).
  bool remove_irregular_frequencies = true;
  // Solve a mesh symmetric about y = 0 and/or x = 0 as symmetric/antisymmetric sub-problems
  // (always for a half/quarter mesh; detected on a full mesh when true).
  bool use_symmetry = true;
  // The plane x = 0 among them (off for the translating-pulsating forward-speed solve: its Green
  // function is not symmetric fore and aft; a quarter mesh is then solved as a half).
  bool use_fore_aft_symmetry = true;
  // Refuse to start when the estimated memory exceeds this many bytes (0: the available RAM).
  double max_memory_bytes = 0;
  // Reference integration for error budgets (bench/bench_bem_accuracy): the Rankine parts by the
  // exact formulas and the wave part by 64 Gauss points on every panel pair, where production
  // takes one point beyond four panel diameters and four or 64 nearer (256 points change the
  // hemisphere's coefficients by less than 0.001 %). Some 20x slower.
  bool reference_quadrature = false;
  // The surface solved on (potential formulation; bem/solver_surface.hpp), from the smooth surface
  // through the mesh's vertices and their normals: the two rows of wall quads below the waterline
  // solved as two strips each across the depth (about 8 % more unknowns at 2300 panels), and every
  // panel corner moved to the smooth surface's mean height over its panels (no volume deficit).
  // Results stay per mesh panel, the forces integrated over the mesh's panels (as its hydrostatics).
  // Off, the mesh's flat panels are the surface, as in other constant-panel codes.
  bool refine_waterline = true;
  bool mean_surface = true;
};

// A generalised (flexible) mode: the displacement per unit modal amplitude at the body panel
// centroids, either in the order of BemSolver::panel_centroids() (points and field empty), at the
// given points, each panel taking the displacement of the point at its centroid, or as a field
// evaluated at any points (a structural model's mode mapped onto the surface).
struct GeneralizedMode {
  std::string name;
  std::vector<Vec3> points;
  std::vector<Vec3> displacement;
  std::function<std::vector<Vec3>(const std::vector<Vec3>&)> field = nullptr;
};

// Mode shapes from a CSV file: a header x,y,z,NAME_ux,NAME_uy,NAME_uz[,NAME2_ux,...] and one row
// per panel centroid of the full wetted mesh (m, m per unit modal amplitude). InputError naming
// the file and line for anything else.
std::vector<GeneralizedMode> read_mode_shapes_csv(const std::filesystem::path& file);

// A mode given at points or as a field, taken at the panel centroids (the point at each centroid,
// within 1e-6 of the body's size). InputError naming the mode and the centroid without a point.
std::vector<Vec3> displacement_at_panels(const GeneralizedMode& mode, const std::vector<Vec3>& centroids);

// A mode given as a field: its displacement gradient G_ab = d u_a / d x_b at the centroids (central
// differences, a step of 1e-5 of their extent), whose trace is the divergence Newman's restoring
// takes; empty for a mode given at points.
std::vector<Mat3> displacement_gradient_at_panels(const GeneralizedMode& mode, const std::vector<Vec3>& centroids);

// Where the time of one frequency went (seconds).
struct SolveTiming {
  double wave_term = 0, assembly = 0, factorization = 0, post_processing = 0;
  long long green_evaluations = 0;  // wave-term evaluations
};

// An incident regular wave of unit amplitude, as the body sees it: wavenumber k0, direction, and
// its frequency omega0 in the earth frame (its potential is (i g / omega0) e^{k0 z} e^{-i k0 x.d};
// a negative omega0 describes a wave met at negative encounter frequency, conjugated: see the
// response module). At zero speed omega0 is the solve frequency.
struct IncidentWave {
  Real wavenumber = 0;      // rad/m
  Real direction_rad = 0;   // docs/architecture.md convention
  Real omega0 = 0;          // rad/s
};

// The wave's potential at x, (i g / omega0) Z(z) e^{-i k0 (x cos b + y sin b)} with
// Z = cosh k0(z + h) / cosh k0 h (e^{k0 z} in deep water), z taken within [-h, 0]; `slope`, when
// given, receives (dZ/dz) / Z.
Complex incident_wave_potential(const IncidentWave& wave, const Vec3& x, Real gravity, Real water_depth, Real* slope = nullptr);

struct FrequencyResult {
  Real omega = 0;
  std::vector<IncidentWave> waves;    // the diffraction problems solved, in the order of the per-wave results
  Eigen::MatrixXd added_mass;         // dofs x dofs: A(k, j), force k per unit acceleration of mode j
  Eigen::MatrixXd radiation_damping;  // B(k, j)
  std::vector<Eigen::VectorXcd> froude_krylov;  // per heading (or incident wave), per unit wave amplitude, per dof
  std::vector<Eigen::VectorXcd> diffraction;    // with the pressure -i omega rho phi_D of the solve frequency
  std::vector<Eigen::VectorXcd> excitation;     // Froude-Krylov + diffraction
  std::vector<Eigen::VectorXcd> haskind;        // excitation from the radiation potentials (Haskind relation, zero speed)
  Eigen::MatrixXcd radiation_potential;   // body panels x dofs, per unit velocity
  Eigen::MatrixXcd diffraction_potential; // body panels x headings: the scattered potential
  Eigen::MatrixXcd incident_potential;    // body panels x headings: the incident wave's mean over each panel
  Eigen::MatrixXcd incident_moment;       // body panels x 3 headings: Int phi0 (x - c) dA, columns 3h..3h+2
  // With functionals l (rows over the body panels) asked for: body panels x functionals, psi with
  // l phi_D = psi^T dphi0/dn for the scattered potential phi_D of ANY incident wave phi0 at this
  // frequency (the transpose of the discrete solution map: exactly the direct solve's value).
  Eigen::MatrixXcd diffraction_adjoint;
  // With field points asked for: the radiation potentials there (points x dofs, per unit velocity)
  // and, as for the functionals, f (body panels x points) with phi_D(x) = f^T dphi0/dn the
  // scattered potential there of ANY incident wave at this frequency.
  Eigen::MatrixXcd field_radiation, field_diffraction;
  // From the translating-pulsating solve: the pressures its forces integrate, -rho (i w + W . grad) phi,
  // at the body panels: of the radiation potentials per unit displacement (panels x dofs) and of
  // the scattered waves (panels x waves).
  Eigen::MatrixXcd radiation_pressure, diffraction_pressure;
  SolveTiming timing;
};

class BemSolver {
 public:
  // The wetted mesh (a full mesh, or a half/quarter mesh with its symmetry flags), in metres.
  // The frequency-independent Rankine influence matrices are computed here, once.
  BemSolver(const Mesh& wetted, const BemOptions& options, std::vector<GeneralizedMode> modes = {});
  ~BemSolver();
  BemSolver(const BemSolver&) = delete;
  BemSolver& operator=(const BemSolver&) = delete;

  // The incident waves over the body, independent of the solve frequency: per wave the mean
  // potential over each panel (incident_potential), its first moment (incident_moment) and the
  // Froude-Krylov force, as FrequencyResult holds them (its other members empty).
  FrequencyResult incident_integrals(const std::vector<IncidentWave>& waves) const;

  FrequencyResult solve(Real omega) const;  // the options' headings
  // Radiation at omega and diffraction of the given waves (a forward-speed run: the encounter
  // frequency and the waves met at it), one factorisation for all. The incident-wave integrals
  // (incident potential and moment, Froude-Krylov, excitation, Haskind) of the first
  // `incident_waves` waves only (every wave's when negative): the others get their diffraction
  // potential and force alone.
  // `functionals` (rows over the body panels, e.g. area-weighted normals of a part): their
  // diffraction_adjoint at omega. `field_points` (in the fluid): field_radiation and field_diffraction.
  FrequencyResult solve(Real omega, const std::vector<IncidentWave>& waves, int incident_waves = -1,
                        const Eigen::MatrixXd& functionals = Eigen::MatrixXd(), const std::vector<Vec3>& field_points = {}) const;

  // Forward speed by the Neumann-Kelvin linearisation (the free-surface condition about the
  // uniform stream) with the translating-pulsating source (green/translating_pulsating.hpp), for
  // the body moving at `speed` (m/s) in +x and oscillating at the encounter frequency omega_e:
  // radiation with the m-terms of the steady flow W in the body condition, dphi_j/dn =
  // i omega_e n_j + m_j, (m1, m2, m3) = -(n . grad) W, (m4, m5, m6) = -(n . grad)((x - r) x W)
  // (Ogilvie & Tuck 1969), and diffraction of the waves met at omega_e (IncidentWave::omega0 their
  // frequency in the earth frame); forces from the pressure -rho (i omega_e + W . grad) phi, the
  // gradient from the potentials' surface gradient and the normal velocity, so added mass, damping
  // and the diffraction force are the speed's own; Froude-Krylov from the incident wave's pressure
  // -rho (i omega0 + (W + U x) . grad) phi0 (for the double-body flow its convection by the steady
  // disturbance too).
  // `steady`: W the uniform stream -U x (m5 = U n3, m6 = -U n2, the others 0), or the
  // double-body flow past the body (rigid free surface), whose m-terms couple the translations too.
  // Deep water, a solver built with use_fore_aft_symmetry = false, the lid not used. Submerged
  // bodies in either formulation; a surface-piercing one in the source formulation, with Brard's
  // waterline integral (InputError in the potential formulation); the double-body flow in the
  // potential formulation.
  enum class SteadyFlow { uniform_stream, double_body };
  FrequencyResult solve_translating_pulsating(Real omega_e, Real speed, const std::vector<IncidentWave>& waves,
                                              SteadyFlow steady = SteadyFlow::uniform_stream) const;

  // The incident waves' normal velocity dphi0/dn at the body panels' centroids (panels x waves):
  // minus the diffraction problems' right-hand side.
  Eigen::MatrixXcd incident_normal_velocity(const std::vector<IncidentWave>& waves) const;

  // The potentials at points in the fluid off the body (on or below the free surface) from a
  // solve's body values at omega: Green's representation over the body's panels with the
  // free-surface Green function, 4 pi phi(x) = Int_S (phi dG/dn_xi - G dphi/dn) dS, for
  // `potential` (body panels x problems, e.g. radiation_potential) and the same problems' normal
  // velocities dphi/dn (dof_normals; minus incident_normal_velocity for the scattered wave).
  // points x problems. The free-surface elevation of a potential is -(i omega / g) phi at z = 0.
  Eigen::MatrixXcd field_potential(Real omega, const std::vector<Vec3>& points, const Eigen::MatrixXcd& potential,
                                   const Eigen::MatrixXcd& normal_velocity) const;

  // Added mass in the limits omega -> 0 (rigid free surface, dphi/dz = 0; deep water only: in
  // finite depth the heave added mass grows like ln(1/omega), InputError) and omega -> infinity
  // (phi = 0 on the free surface; in finite depth with the sea bed's images).
  Eigen::MatrixXd zero_frequency_added_mass() const;
  Eigen::MatrixXd infinite_frequency_added_mass() const;

  // Radiation damping from the far field: B(k, j) = rho omega K / (4 pi) Re Int_0^2pi H_k conj(H_j) dtheta
  // with the Kochin functions H_j(theta) = Int_S (phi_j dpsi/dn - psi n_j) dS,
  // psi = e^{K z} e^{i K (x cos theta + y sin theta)} (deep water).
  Eigen::MatrixXd far_field_damping(const FrequencyResult& result) const;

  const BemOptions& options() const;
  // dof names: surge, sway, heave, roll, pitch, yaw, then the generalised modes.
  const std::vector<std::string>& dof_names() const;
  // The modes' normal velocity at the body panels (panels x dofs): the radiation conditions.
  const Eigen::MatrixXd& dof_normals() const;
  // The full body surface the results refer to: panel centroids, unit normals (into the fluid), areas.
  const std::vector<Vec3>& panel_centroids() const;
  const std::vector<Vec3>& panel_normals() const;
  const std::vector<Real>& panel_areas() const;
  // Int (x - c)(x - c)^T dA over each of those panels about its centroid c (for exact integrals
  // of linear-times-linear fields, as in sectional restoring moments).
  std::vector<Mat3> panel_second_moments() const;
  int lid_panel_count() const;       // on the full surface
  int symmetry_subproblems() const;  // 1, 2 or 4
  int unknowns_per_subproblem() const;  // body unknowns (a waterline strip each) and lid panels of one sub-problem
  double memory_estimate_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Estimated peak memory of a solve with `base_unknowns` unknowns per sub-problem (body + lid
// panels of the stored part) and `subproblems` symmetry sub-problems.
double bem_memory_estimate(long long base_unknowns, int subproblems);

// The database of a run: the results of increasing frequencies, with the solver's dof names,
// headings, density, gravity and reference point, and the panels with their potentials. Each
// result's first waves are the options' headings; any waves after them are left out.
HydroDatabase make_hydro_database(const BemSolver& solver, const BemOptions& options, const std::vector<FrequencyResult>& results);

// The database of the solver at the increasing frequencies `omega` (rad/s), one solve each, the
// frequencies solved shown as progress: what `seaload solve` and a study's [hydrodynamics] run.
// With `results`, it receives every solve, with the diffraction_adjoint of `functionals` when
// given (e.g. the encounter-frequency grid's nodes at the database's frequencies) and the field
// values of `field_points`.
HydroDatabase solve_database(const BemSolver& solver, const std::vector<Real>& omega, const Eigen::MatrixXd& functionals = Eigen::MatrixXd(),
                             std::vector<FrequencyResult>* results = nullptr, const std::vector<Vec3>& field_points = {});

// One frequency on a mesh: BemSolver(mesh, options).solve(omega).
FrequencyResult solve_frequency(const Mesh& mesh, Real omega, const BemOptions& options);

}  // namespace seaload
