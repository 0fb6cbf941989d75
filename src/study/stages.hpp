// The stages of a study run, in data-flow order: vessel -> environment -> hydrodynamics ->
// responses -> statistics, then the report (runner.cpp). They share one context: each stage
// reads what the earlier ones left there, adds its own, writes its files into the report folder
// and its section of the page, its results into summary.json's "results" and the input files it
// read (with their hashes) into "inputs".
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seaload/environment/joint_model.hpp"
#include "seaload/environment/scatter.hpp"
#include "seaload/bem/solver.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/report/page.hpp"
#include "seaload/report/plot.hpp"
#include "seaload/report/report_dir.hpp"
#include "seaload/response/motion_model.hpp"
#include "seaload/response/named_responses.hpp"
#include "seaload/response/sea_state.hpp"
#include "seaload/stats/long_term.hpp"
#include "seaload/structure/calculix.hpp"
#include "seaload/study/runner.hpp"

namespace seaload::detail {

struct StudyContext {
  StudyContext(const Study& s, const RunOptions& o, ReportDirectory& r, ReportPage& p) : study(s), options(o), report(r), page(p) {}
  const Study& study;
  const RunOptions& options;
  ReportDirectory& report;
  ReportPage& page;
  nlohmann::json results = nlohmann::json::object();
  nlohmann::json inputs = nlohmann::json::array();
  // An input file, with its SHA-256, in summary.json.
  void input(const std::filesystem::path& file, const std::string& role);

  // vessel
  std::optional<Mesh> mesh;
  std::optional<Hydrostatics> hydrostatics;
  std::optional<MassProperties> mass;
  std::optional<Stability> stability;
  // environment
  std::optional<ScatterDiagram> scatter;  // read once, here
  Real sea_state_hours = 3;
  std::optional<JointModel> joint_model;
  std::vector<Curve> contours;  // x = period (s), y = Hs (m)
  // structure: the generalised modes ([modes]' shapes, or the [structure]'s ccx modes as fields
  // over the surface) and their structural mass, stiffness and damping
  std::vector<GeneralizedMode> modes;
  std::vector<StructuralMode> structural_modes;
  std::shared_ptr<const DryModes> dry_modes;  // with [structure]: ccx's modes and stresses
  Real mapping_distance = 0;                  // m, the farthest a panel or point may be from it
  // hydrodynamics
  std::optional<HydroDatabase> database;
  // From the hydrodynamics stage to the response stage's encounter-frequency grid (released there):
  std::unique_ptr<BemSolver> solver;       // the database's, when this run solved it
  std::vector<FrequencyResult> grid_seed;  // its solves, with the grid's functionals' adjoints (at speed)
  // From the response stage to the design and search stages (keeps_encounter_grid): the grid and
  // the solver it refers to.
  std::unique_ptr<EncounterGrid> grid;
  // responses
  std::optional<MotionModel> model;
  std::unique_ptr<ResponseSet> responses;
  std::vector<MotionRaos> motions_by_speed;  // at study.speeds_kn
  std::vector<SeaStateMotions> sea_state_motions;  // per speed, made when first needed
};

void run_vessel_stage(StudyContext& ctx);
void run_environment_stage(StudyContext& ctx);
void run_structure_stage(StudyContext& ctx);
void run_hydrodynamics_stage(StudyContext& ctx);
void run_response_stage(StudyContext& ctx);
void run_statistics_stage(StudyContext& ctx);
void run_design_stage(StudyContext& ctx);
void run_operability_stage(StudyContext& ctx);
void run_search_stage(StudyContext& ctx);
// The study's [[sweep]] variants, each run into variants/NAME/, compared; returns how many of
// their checks failed.
int run_sweep_stage(StudyContext& ctx);
// The study's [[checks]] on the results so far; returns how many failed.
int run_checks_stage(StudyContext& ctx);

// Whether the hull and its mass are symmetric about the centreplane (y = 0): polar plots and
// operability over 0-180 deg then stand for both sides.
bool mirrored_about_centreplane(const StudyContext& ctx);

// The scatter diagram's plot (counts in their cells, the environmental contours over it).
ScatterPlot scatter_plot(const StudyContext& ctx, const std::string& title);

// The report's front page as a certification summary from the run's results: the inputs with their
// hashes, the conventions, the design loads, the checks, the operability and the searches.
void write_front_page(const StudyContext& ctx, ReportPage& front);

// The per-sea-state motions of every speed (ctx.sea_state_motions), made once.
void prepare_sea_state_motions(StudyContext& ctx);

// The named responses' transfer functions over the study's speeds in the sea state whose spectrum
// is given at the wave frequencies, the drag linearized there (headings increasing, as transfer
// functions take them). InputError naming a response the study does not have. After
// prepare_sea_state_motions; safe to call from several threads at once.
std::vector<TransferFunction> transfer_functions_in_sea_state(StudyContext& ctx, const std::vector<Real>& spectrum,
                                                              const std::vector<std::string>& names);
// The same for a spectrum.
std::vector<TransferFunction> transfer_functions_in_sea_state(StudyContext& ctx, const WaveSpectrum& sea, const std::vector<std::string>& names);
// The named responses' transfer functions from motions at one speed (`speed_kn`, the headings
// the motions were solved at, given in degrees as they were asked for) with the drag linearized
// in the sea state; InputError naming `what` (the section asking) for a response the study lacks.
std::vector<TransferFunction> transfer_functions_at_speed(StudyContext& ctx, SeaStateMotions& motions, const WaveSpectrum& sea,
                                                          const std::vector<std::string>& names, const std::vector<Real>& heading_deg,
                                                          Real speed_kn, const std::string& what,
                                                          const SourceLocation& where = {});
// The spectrum family, spreading and, when [statistics] gives a file, the heading probabilities
// (else empty: each RAO's own, uniform_headings) of the study.
LongTermSetup long_term_setup(StudyContext& ctx);
// The long-term cases of the study's responses over the scatter diagram, their RAOs solved in each
// sea state (the drag linearized there), the speeds' probabilities from [statistics] or equal.
std::vector<std::vector<LongTermCase>> long_term_cases_of_responses(StudyContext& ctx, const std::vector<std::string>& responses);
// The line style of the k-th speed in the report's plots (PLplot's: solid, long dashes, ...).
int speed_line_style(size_t k);
// The response's own unit: its RAO's "per metre of wave amplitude" dropped ("" when unknown).
std::string response_unit(StudyContext& ctx, const std::string& name);
// The unit its plots show (MN m for N m ...) and the factor from its own unit to it.
std::pair<std::string, Real> response_plot_unit(StudyContext& ctx, const std::string& name);

// The panel solver's options of the study's [hydrodynamics] and [hydrostatics].
BemOptions bem_options(const Study& study);
// The study's non-zero speeds (m/s).
std::vector<Real> moving_speeds(const Study& study);
// Whether the study needs the encounter-frequency grid (a speed above 0 by the encounter-frequency
// method or compared with it, a [[search]] or polars),
// and whether the grid outlives the response stage (searches and polars use it).
bool uses_encounter_grid(const Study& study);
bool keeps_encounter_grid(const Study& study);
// The encounter-frequency grid's functionals and field points for the study (the solver's dofs,
// the study's cuts, the surface points of its disturbed point quantities: encounter_grid_functionals,
// encounter_grid_field_points), what the database's solves give the grid as its seed.
Eigen::MatrixXd grid_functionals(const Study& study, const BemSolver& solver);
std::vector<Vec3> grid_field_points(const Study& study, const BemSolver& solver);
std::vector<Cut> study_cuts(const Study& study);
std::vector<Vec3> study_surface_points(const Study& study);
// The panels of `faces` as polygons (the mesh plots).
std::vector<Polygon3> mesh_polygons(const Mesh& mesh, const std::vector<Face>& faces);
// Everything a solved database depends on, hashed: the build, the study's settings of the solve
// (settings_json's hydrodynamics and hydrostatics parts), the generalised modes (their names and
// displacements at the panels) and the mesh.
std::string hydrodynamics_cache_key(const Study& study, const Mesh& mesh, const std::vector<GeneralizedMode>& modes = {});

}  // namespace seaload::detail
