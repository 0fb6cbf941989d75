// Forward speed by the encounter-frequency method: the zero-speed Green function at the
// encounter frequency omega_e = omega0 - k0 U cos(beta), the m-terms of a uniform stream
// (m5 = n3, m6 = -n2; Salvesen, Tuck & Faltinsen 1970) and Tuck's theorem for the -U d/dx part of
// the pressure, Int n_k dphi/dx dS = Int m_k phi dS (waterline terms left out). Per unit
// displacement the force of mode j on mode k is then
//   F = -w^2 Z + i w U (Z T^T - T Z) - U^2 T Z T^T,   Z = -A0 + i B0 / w  (at w = omega_e),
// with T the m-term map (T53 = 1, T62 = -1), i.e. A35 = A35^0 - U/w^2 B33^0, B35 = B35^0 + U A33^0,
// A55 = A55^0 + U^2/w^2 A33^0, ...; the Froude-Krylov force is the zero-speed one of omega0 (the
// incident pressure does not depend on the frame) and the diffraction force
// F_k = F_k^0 - U rho Int m_k phi_D dS, i.e. F5 -= U/(i w) F3^0, F6 += U/(i w) F2^0.
// Generalised modes get no m-terms. Waves met at negative encounter frequency (following seas
// faster than the waves) are solved at |omega_e| with the wave direction turned by pi and the
// response conjugated back: Re{X e^{i omega_e t}} = Re{conj(X) e^{i |omega_e| t}}.
#pragma once
#include <memory>
#include <vector>

#include "seaload/bem/solver.hpp"
#include "seaload/core/names.hpp"
#include "seaload/response/motions.hpp"
#include "seaload/response/sectional_loads.hpp"

namespace seaload {

// Encounter frequencies below this are solved at it (the quasi-static limit; rad/s).
constexpr Real minimum_encounter_frequency = 0.01;

struct Encounter {
  Real omega_e = 0;     // signed encounter frequency, rad/s
  Real solve_omega = 0; // |omega_e|, at least minimum_encounter_frequency
  IncidentWave wave;    // as the body meets it at solve_omega (turned by pi and omega0 negated when omega_e < 0)
  bool conjugated = false;
};

Encounter encounter(Real omega0, Real heading_rad, Real speed, Real gravity, Real water_depth);

// A one-point spike of a transfer function at speed met near a resonance of the zero-speed problem.
struct ResonanceSpike {
  size_t frequency = 0, heading = 0;  // indices into omega0 and the headings
  Real encounter_omega = 0;           // rad/s, the solve frequency |omega_e| met there
  Complex pole;                       // rad/s: the resonance's frequency and (|imaginary part|) half-width
  Real over_neighbours = 0;           // the spike's amplitude over the larger of its two neighbours'
};

// The encounter-frequency method evaluates the zero-speed problem at the encounter frequency, so it
// meets that problem's resonances (a twin hull's waves trapped between the hulls at rest, the
// poles of its encounter-frequency grid), which forward speed sweeps away. The one-point spikes
// of a transfer function at speed U (value[frequency](heading), omega0 increasing): amplitudes
// above 5 % of its largest and 1.5 times the larger of their neighbours' whose encounter frequency
// lies within three half-widths, plus half the step to the neighbouring frequencies met, of a
// narrow pole (half-width below a tenth of its frequency); each with the nearest such pole.
std::vector<ResonanceSpike> resonance_spikes(const std::vector<Real>& omega0, const std::vector<Real>& headings_rad, Real speed, Real gravity,
                                             Real water_depth, const std::vector<Eigen::VectorXcd>& value, const std::vector<Complex>& poles);

// Added mass and damping at speed U (m/s) from the zero-speed ones at the encounter frequency w.
void forward_speed_radiation(const Eigen::MatrixXd& a0, const Eigen::MatrixXd& b0, Real w, Real speed, Eigen::MatrixXd& a,
                             Eigen::MatrixXd& b);

// The diffraction force at speed from the zero-speed one (pressure -i w rho phi_D) at w.
Eigen::VectorXcd forward_speed_diffraction(const Eigen::VectorXcd& diffraction0, Real w, Real speed);

// How the panel problems of the waves met at speed are solved. `exact`: once per distinct
// encounter frequency. `interpolated`: on a grid of encounter frequencies met; at each node the
// radiation problems and the transposed (adjoint) problems of the functionals the responses need
// of the scattered wave (the body's diffraction force, each cut's part: encounter_grid_functionals)
// are solved, so any wave's value of them is a dot product with its normal velocity, exactly the
// direct solve's (FrequencyResult::diffraction_adjoint); added mass, damping, radiation potentials
// and adjoints are interpolated to each wave's frequency by Lagrange's cubic with the resonances'
// poles divided out (the operator depends smoothly on the solve frequency except near the
// resonances; the poles from an AAA rational fit of the radiation coefficients over all nodes).
// Every node is a frequency met and a wave met at a node takes that node's solution, so the grid
// never solves more than the exact method, and when the waves meet no more distinct frequencies
// than the initial grid, the grid is those frequencies and both methods agree.
enum class EncounterGridMethod { interpolated, exact };
template <>
struct EnumNames<EncounterGridMethod> {
  static const std::vector<std::pair<EncounterGridMethod, const char*>>& list() {
    static const std::vector<std::pair<EncounterGridMethod, const char*>> v = {{EncounterGridMethod::interpolated, "interpolated"},
                                                                             {EncounterGridMethod::exact, "exact"}};
    return v;
  }
};

struct EncounterGridOptions {
  EncounterGridMethod method = EncounterGridMethod::interpolated;
  // The grid starts with the frequencies met nearest `initial_nodes` evenly spaced points over
  // their range; around every node where leaving it out changes the radiation force
  // w^2 dA - i w dB by more than `tolerance` of the equations of motion's scale there
  // (sqrt(S_kk S_jj), S_kk = w^2 (M_kk + |A_kk|) + w |B_kk| + |C_kk|), the frequency met nearest
  // each neighbouring interval's midpoint is added, until none is or `max_nodes` are solved.
  Real tolerance = 1e-2;
  int initial_nodes = 17;
  int max_nodes = 400;
  // No two nodes closer than the wave frequencies' largest step over this (narrower features are
  // the poles' to carry).
  Real finest_fraction = 32;
  // The interpolation error measured after the refinement at this many frequencies met between
  // nodes (solved, compared with the grid's prediction there, then kept as nodes).
  int check_frequencies = 4;
};

// What a run of solve_motions_at_speeds did: the panel solves and where the time went.
struct EncounterGridReport {
  std::vector<Real> nodes;        // rad/s, increasing: the encounter frequencies solved
  int panel_solves = 0;           // factorisations of its own (the seed's not counted)
  int waves = 0;                  // distinct waves met per speed, summed over the speeds
  int frequencies = 0;            // distinct encounter frequencies met: the exact method's panel solves
  int refinements = 0;            // rounds of refinement
  int seeded_nodes = 0;           // nodes taken from the seed's solves (no panel solve of their own)
  // The largest change at a node left out, of the equations of motion's scale: the refinement's
  // indicator. It stays large next to a resonance narrower than the finest spacing, where the
  // interpolation leans on the poles; the error against the exact solve is measured in bench/.
  Real leave_one_out_error = 0;
  // The interpolation error measured at check_frequencies (before they became nodes): the
  // radiation force's change in the leave-one-out's measure, and the largest |d psi| / |psi| over
  // the functionals' adjoints (any wave's functional error over the largest value a wave of the
  // same normal-velocity norm can give, by Cauchy-Schwarz).
  std::vector<Real> check_frequencies;
  Real check_radiation_error = 0, check_diffraction_error = 0;
  std::vector<Complex> poles;     // rad/s: the resonances divided out of the interpolation
  double panel_seconds = 0, interpolation_seconds = 0, motion_seconds = 0;
};

// The functionals the grid evaluates on every wave's scattered potential (rows over the solver's
// panels): the area-weighted normal velocities of the dofs (the diffraction force), then 6 per
// cut (its part's area-weighted generalised normals about the reference point), so the cuts'
// loads at speed need no solve per wave. Solves that seed a grid must be given the same.
Eigen::MatrixXd encounter_grid_functionals(const BemSolver& solver, const std::vector<Cut>& cuts = {});

// The field points the grid evaluates every wave's scattered and radiated potentials at for the
// disturbed free surface at points (x, y) of the mean free surface: (x - d, y, 0), (x, y, 0),
// (x + d, y, 0) each, d a 500th of the body's size (for the convective part -U dphi/dx of the
// elevation at speed). Solves that seed a grid with surface points must be given the same.
std::vector<Vec3> encounter_grid_field_points(const BemSolver& solver, const std::vector<Vec3>& surface_points);

// The panel solves of the encounter frequencies that waves of frequencies omega0 from the
// headings meet at the speeds (m/s, may be 0), and from them the motions at any heading and speed
// whose encounter frequencies lie within the nodes' range: a search or a polar plot over heading
// and speed costs no panel solve. The model's matrices are about the solver's reference point;
// the solver must outlive the grid. `seed`: solves of this solver with
// encounter_grid_functionals(solver, cuts) the interpolated grid takes as nodes without solving
// them again (e.g. the database's). `cuts`: the cuts whose loads (CutLoads) the motions must carry.
// `surface_points`: the points of the mean free surface whose disturbed elevation (the scattered
// and radiated waves') the motions must carry, for points' disturbed relative motion at speed.
class EncounterGrid {
 public:
  EncounterGrid(const BemSolver& solver, const std::vector<Real>& omega0, const std::vector<Real>& headings_rad,
                const std::vector<Real>& speeds, const MotionModel& model, const EncounterGridOptions& options = {},
                const std::vector<FrequencyResult>& seed = {}, const std::vector<Cut>& cuts = {},
                const std::vector<Vec3>& surface_points = {});
  ~EncounterGrid();
  EncounterGrid(const EncounterGrid&) = delete;
  EncounterGrid& operator=(const EncounterGrid&) = delete;

  // Motions at speed U (m/s) in waves of frequencies omega0 from the headings, no panel solve;
  // MotionRaos::encounter_frequency holds omega_e. InputError when a wave is met outside the
  // nodes' range. `timing` (when given) gains the interpolation and equations-of-motion seconds.
  MotionRaos motions(const std::vector<Real>& omega0, const std::vector<Real>& headings_rad, Real speed,
                     EncounterGridReport* timing = nullptr) const;
  // What the construction did (nodes, poles, panel solves and their time, the error indicator).
  const EncounterGridReport& report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The grid of the waves and speeds, and the motions at each of those speeds.
std::vector<MotionRaos> solve_motions_at_speeds(const BemSolver& solver, const std::vector<Real>& omega0,
                                                const std::vector<Real>& headings_rad, const std::vector<Real>& speeds,
                                                const MotionModel& model, const EncounterGridOptions& grid = {},
                                                EncounterGridReport* report = nullptr, const std::vector<FrequencyResult>& seed = {},
                                                const std::vector<Cut>& cuts = {}, const std::vector<Vec3>& surface_points = {});

// A study's forward-speed method: the encounter-frequency method above, or the Neumann-Kelvin
// problem with the translating-pulsating source (solve_motions_translating_pulsating).
enum class ForwardSpeedMethod { encounter, translating_pulsating };
template <>
struct EnumNames<ForwardSpeedMethod> {
  static const std::vector<std::pair<ForwardSpeedMethod, const char*>>& list() {
    static const std::vector<std::pair<ForwardSpeedMethod, const char*>> v = {{ForwardSpeedMethod::encounter, "encounter"},
                                                                            {ForwardSpeedMethod::translating_pulsating, "translating-pulsating"}};
    return v;
  }
};

struct TranslatingPulsatingReport {
  int panel_solves = 0;  // one per distinct encounter frequency met
  double panel_seconds = 0, motion_seconds = 0;
};

// Motions at speed U (m/s) by the Neumann-Kelvin problem with the translating-pulsating source
// and the uniform stream's m-terms (m5 = U n3, m6 = -U n2; Sun, Yao & Ye 2018):
// BemSolver::solve_translating_pulsating once per distinct encounter frequency met, the waves met
// there diffracted in the same solve, so the added mass, damping and exciting forces are the
// speed's own, not corrections of the zero-speed ones; the cases carry the panel pressures for
// CutLoads and panel_pressures. The solver: deep water, use_fore_aft_symmetry = false, the source
// formulation for a surface-piercing body. Waves met at negative encounter frequency are solved
// turned and conjugated back as above. `report` (when given) gains the solves and their time.
// `panel_centroids`: the database's panels (e.g. solved with the fore-aft symmetry, whose panel
// order differs), the order the cases' panel values take; empty: the solver's.
MotionRaos solve_motions_translating_pulsating(const BemSolver& solver, const std::vector<Real>& omega0,
                                               const std::vector<Real>& headings_rad, Real speed, const MotionModel& model,
                                               TranslatingPulsatingReport* report = nullptr,
                                               const std::vector<Vec3>& panel_centroids = {});

// One speed (the grid's defaults).
MotionRaos solve_motions_at_speed(const BemSolver& solver, const std::vector<Real>& omega0, const std::vector<Real>& headings_rad,
                                  Real speed, const MotionModel& model, const EncounterGridOptions& grid = {},
                                  const std::vector<Cut>& cuts = {});

}  // namespace seaload
