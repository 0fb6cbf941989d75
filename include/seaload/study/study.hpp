// Study files (TOML, schema version 1): what vessel to analyse and how. load_study() validates
// everything up front; errors read "FILE:LINE:COL: message" and name the valid keys or range.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seaload/bem/solver.hpp"
#include "seaload/design/operability.hpp"
#include "seaload/design/search.hpp"
#include "seaload/design/short_term.hpp"
#include "seaload/environment/contour.hpp"
#include "seaload/environment/spectrum.hpp"
#include "seaload/environment/spreading.hpp"
#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/stats/long_term.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"
#include "seaload/response/flexible.hpp"
#include "seaload/response/forward_speed.hpp"
#include "seaload/response/named_responses.hpp"
#include "seaload/response/sectional_loads.hpp"
#include "seaload/structure/calculix.hpp"

namespace seaload {

constexpr int study_schema_version = 1;

// The vessel's mass model as the study gives it; the mass may be left to equal rho * volume.
struct MassModel {
  std::optional<Real> mass;              // kg
  Vec3 centre_of_gravity = Vec3::Zero();
  Mat3 inertia_about_cog = Mat3::Zero();
  std::optional<Vec3> radii_of_gyration; // m, about the CoG; sets the inertia once the mass is known
  std::vector<MassItem> items;           // when given, the totals come from them
};

struct VesselDefinition {
  std::string name;
  std::filesystem::path mesh_file;  // absolute; empty when the mesh is generated
  std::string generator;            // "", "sphere", "cylinder", "box" or "swath"
  SphereParameters sphere;
  CylinderParameters cylinder;
  BoxParameters box;
  SwathParameters swath;
  MeshDensity density;
  std::optional<MassModel> mass;
};

struct EnvironmentSettings {
  std::filesystem::path scatter;           // absolute; empty when none
  SpectrumFamily spectrum = SpectrumFamily::issc;  // for the sea states of the scatter diagram
  Real gamma = 3.3;
  std::string joint_model;                 // "", a predefined name, "fit" (to the scatter diagram) or a file
  std::filesystem::path joint_model_file;  // absolute, when a file
  ContourMethod contour_method = ContourMethod::iform;
  std::vector<Real> return_periods_years;  // contours to draw
  Real sea_state_hours = 0;                // 0: the scatter diagram's duration (3 h without one)
  std::optional<Spreading> spreading;      // short-crested seas when given
  int spreading_directions = 9;           // also written to the settings without spreading
  std::vector<SpectrumRequest> spectra;
};

struct StatisticsSettings {
  std::vector<std::filesystem::path> raos;  // absolute
  // The study's own responses (RAO table names), their RAOs solved in each sea state of the
  // scatter diagram (the drag linearized there); the response stage computes these.
  std::vector<std::string> responses;
  std::filesystem::path headings_file;      // empty: 12 headings, equally likely
  std::filesystem::path speeds_file;        // empty: the RAOs' speeds, equally likely
  DesignLevel level;                        // default: 1e-8 per cycle
};

// [hydrodynamics]: the panel solver's frequencies, headings and options (rho, g and the
// reference point come from [hydrostatics], the depth goes to Study::hydrostatics.water).
struct HydrodynamicsSettings {
  // A database from a file instead of the solver: ours or Capytaine's NetCDF (.nc), or WAMIT's
  // or HAMS's output (.1, with .3/.2 and .hst beside it; ULEN wamit_length). rotation_center: the
  // point its coefficients are about, required where the file does not say (Capytaine's files,
  // WAMIT without its .out log), checked where it does. frequency_column: what the first column
  // holds (default: WAMIT's period, or HAMS's ControlFile.in Output_frequency_type).
  std::filesystem::path database;
  Real wamit_length = 1.0;
  std::optional<Vec3> rotation_center;
  std::optional<FrequencyColumn> frequency_column;
  std::vector<Real> omega;                  // rad/s, increasing
  std::vector<Real> headings_deg = {180.0};
  bool lid = true;                          // irregular-frequency removal
  bool solver_surface = true;               // BemOptions::refine_waterline and mean_surface (false: the mesh's flat panels)
  bool symmetry = true;                     // symmetric sub-problems when the mesh allows
  BemFormulation formulation = BemFormulation::potential;
  Real max_memory_gib = 0;                  // 0: the available memory
  // The [speeds] above 0: by the encounter-frequency method, or by a translating-pulsating panel
  // solve per encounter frequency met (deep water; the source formulation, no lid, no fore-aft
  // symmetry of its own solver); compare_forward_speed: the other method too, drawn with it.
  ForwardSpeedMethod forward_speed = ForwardSpeedMethod::encounter;
  bool compare_forward_speed = false;
};

// [responses]: what transfer functions to compute from the database and the mass model.
struct ResponsesSettings {
  Real roll_damping_fraction = 0;      // linear roll damping added, as a fraction of critical
  Eigen::MatrixXd external_stiffness;  // 6 x 6 (moorings), empty: none
  Eigen::MatrixXd external_damping;    // 6 x 6, empty: none
  ResponseRequests requests;           // points, cuts (need [[vessel.mass.items]]), stresses (need [modes])
  // A stress point's sea state ([responses.stresses.sea_state]), by its name: the report gives the
  // RMS von Mises stress there.
  std::vector<std::pair<std::string, SpectrumRequest>> stress_sea_states;
  // A stress point of the [structure]'s model ('position'), by its name: its modal stresses are
  // those of the ccx result node nearest to it.
  std::vector<std::pair<std::string, Vec3>> stress_positions;
  // [[responses.von_mises_sea_states]]: the spatial mean of the stress points' RMS von Mises stress
  // against heading in each of these sea states, at every speed (a polar plot, Keane et al. Fig. 13).
  std::vector<SpectrumRequest> von_mises_sea_states;
};

// [viscous]: cross-flow drag by components, linearized in regular waves of an amplitude or in a
// sea state.
struct ViscousSettings {
  std::vector<DragComponent> components;  // none given: the whole hull with Cd 1.0 both ways
  Real strip_length = 0;                  // m; 0: a twentieth of the vessel's length
  DragLinearization::Kind linearization = DragLinearization::Kind::regular;
  Real wave_amplitude = 1.0;              // m, regular waves
  SpectrumRequest sea_state;              // sea_state linearization
};

// [modes]: generalised (flexible) modes: their shapes at the panel centroids (the mode-shape CSV
// of `seaload solve --modes`) and their structural generalised mass, stiffness and damping.
struct ModesSettings {
  std::filesystem::path shapes;  // absolute
  std::vector<StructuralMode> structure;  // in the order of the file's modes
};

// [structure]: the dry structure's modes from a CalculiX deck (ccx run by the study), mapped onto
// the panels as generalised modes 7, 8, ...: mass-normalised, a = 1, c = omega^2, b = 2 zeta omega.
struct StructureSettings {
  std::filesystem::path deck;           // absolute
  ModeRequest modes;                    // distortion modes, frequency range
  std::vector<Real> damping_ratio = {0.02};  // fraction of critical: one for every distortion mode, or one each
  std::optional<Real> mapping_distance; // m; default a tenth of the hull's length
  // [structure.reference]: published dry and wet natural frequencies (rad/s, modes 7, 8, ... in
  // order) shown beside the study's, a comparison.
  std::string reference_source;
  std::vector<Real> reference_dry, reference_wet;
};

// [design]: design-load tables of the study's own responses (their RAOs solved in each sea state).
struct DesignSettings {
  std::vector<std::string> responses;      // names as in raos/
  std::vector<SpectrumRequest> sea_states; // [[design.sea_states]]
  Real duration_hours = 0;                 // 0: [environment] sea_state_hours, else 3 h
  Real fractile = 0.9;                     // p of the p-fractile extreme
  // Long term (over [environment] scatter, RAOs per sea state): the design value at this
  // probability per cycle and at each return period; the contour-line method at each return
  // period ([environment] joint_model).
  Real probability = 1e-8;
  std::vector<Real> return_periods_years;
  // Response polar plots: the statistic of each response against heading (every step from 0 to
  // 180 deg, from the encounter-frequency grid), a curve per sea state and speed.
  std::vector<std::string> polars;
  DesignStatistic polar_statistic = DesignStatistic::rms;
  Real polar_heading_step_deg = 5;
  // [[design.maps]]: a response's statistic over the Hs-T plane ([environment] scatter's range
  // and period) at one of the study's headings and speeds.
  struct Map {
    std::string response;
    Real heading_deg = 0, speed_kn = 0;
    DesignStatistic statistic = DesignStatistic::significant;
  };
  std::vector<Map> maps;
};

// [operability]: the limiting Hs of each wave period of [environment] scatter and the operable
// share of its sea states, for criteria on the study's responses, at headings 0-180 deg and the
// speeds (transfer functions from the encounter-frequency grid, the drag linearized in each sea
// state).
struct OperabilitySettings {
  std::filesystem::path criteria_table;   // limits by category (criteria/), for the criteria with table_limit
  std::string category;                   // its row ("merchant ships")
  std::optional<Real> vessel_length;      // m, for length-dependent limits and Ochi's velocity; else the mesh's length
  std::vector<Real> speeds_kn;            // increasing; default the study's speeds
  std::vector<Real> speed_probabilities;  // one per speed, summing to 1; default equal
  Real heading_step_deg = 15;             // 0 to 180 deg
  struct Criterion {
    OperabilityCriterion criterion;  // its limit filled in at the run from table_limit when given
    std::string table_limit;         // the table's column, or empty (the criterion's own limit)
    std::optional<Real> threshold, threshold_velocity;  // else: a point's height, Ochi's velocity
    SourceLocation where;
  };
  std::vector<Criterion> criteria;
};

// [[search]]: the worst condition for one response, by NLopt over heading, speed and the sea
// state (on the environmental contour of a return period, parametrised by its angle; inside it,
// by the angle and the fraction of the way from the median sea state out to the contour; in the
// scatter diagram's populated region, by the period and the fraction of the way up the Hs of its
// class's populated cells; or one fixed sea state). The transfer functions at any heading and speed come from the study's
// encounter-frequency grid (interpolated, no panel solve), the drag linearized in each sea state.
enum class SearchSeaState { contour, inside_contour, scatter, fixed };
template <>
struct EnumNames<SearchSeaState> {
  static const std::vector<std::pair<SearchSeaState, const char*>>& list() {
    static const std::vector<std::pair<SearchSeaState, const char*>> v = {
        {SearchSeaState::contour, "contour"}, {SearchSeaState::inside_contour, "inside_contour"}, {SearchSeaState::scatter, "scatter"},
        {SearchSeaState::fixed, "fixed"}};
    return v;
  }
};
struct SearchSettings {
  std::string name, response;
  DesignStatistic statistic = DesignStatistic::mpm;  // extreme: the p-fractile extreme in the sea state's duration
  std::optional<Real> allowable;                     // given: the utilisation statistic / allowable is maximised
  SearchSeaState sea_state = SearchSeaState::contour;
  Real return_period_years = 0;                      // of the contour ([environment] joint_model, contour_method)
  SpectrumRequest fixed_sea_state;                   // [search.sea_state] for `fixed`
  Real heading_from_deg = 0, heading_to_deg = 180;
  Real speed_from_kn = 0, speed_to_kn = 0;           // default: the study's lowest and highest speeds
  Real duration_hours = 0;                           // 0: [environment] sea_state_hours, else 3 h
  Real fractile = 0.9;
  SearchOptions options;                             // algorithm, polish, evaluations, polish_evaluations
  SourceLocation where;
};

// [[checks]]: a named condition on the run's results, shown pass or fail with its margin
// (`seaload run` exits 3 when one fails). `result` is a path into summary.json's results: keys
// joined by dots, an array's entries chosen by [field=value] (or [index]); a path reaching an
// array without choosing takes every entry, so it may give several numbers, and each must hold.
struct CheckSettings {
  std::string name;
  std::string result;                // e.g. statistics.design_values[response=centreplane_Mx].design_value
  std::optional<Real> below, above;  // exactly one: every value < below, or every value > above
  SourceLocation where;              // of the check in the study file
};

struct Study {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::optional<VesselDefinition> vessel;
  std::optional<EnvironmentSettings> environment;
  std::optional<StatisticsSettings> statistics;
  std::optional<HydrodynamicsSettings> hydrodynamics;
  std::optional<ResponsesSettings> responses;
  std::vector<Real> speeds_kn = {0.0};       // [speeds] knots, increasing
  EncounterGridOptions encounter_grid;       // [speeds] encounter_grid, encounter_grid_tolerance
  std::optional<ViscousSettings> viscous;
  std::vector<Fin> fins;                     // [[fins]]
  std::optional<ModesSettings> modes;
  std::optional<StructureSettings> structure;
  std::optional<DesignSettings> design;
  std::optional<OperabilitySettings> operability;
  std::vector<SearchSettings> searches;  // [[search]]
  std::vector<CheckSettings> checks;   // [[checks]]
  HydrostaticsOptions hydrostatics;    // the water (rho, g; the depth of [hydrodynamics]) and the reference point
  bool reference_point_given = false;  // otherwise the CoG (or the origin without a mass model)
  // [[sweep]]: the variants, each the study with some values set (name, set = { "dotted.key" = value });
  // a variant has its name and what was set (key, value as written), and no variants of its own.
  std::vector<Study> variants;
  std::string variant_name;
  std::vector<std::pair<std::string, std::string>> variant_settings;
  nlohmann::json settings;             // every setting as resolved, defaults included: settings_json(*this)
};

Study load_study(const std::filesystem::path& file);

// The study's settings as JSON (summary.json), derived from the parsed settings: paths relative
// to the study file, every default written out.
nlohmann::json settings_json(const Study& study);

}  // namespace seaload
