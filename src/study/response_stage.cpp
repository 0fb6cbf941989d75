// The [responses] stage: the motions from the hydrodynamic database and the mass model at every
// speed, the motions of points, relative motions, sectional loads and stresses, as RAO tables
// (the statistics' layout), plots against frequency and wavelength, and their peaks in summary.json.
#include <algorithm>
#include <cmath>
#include <array>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/response/forward_speed.hpp"
#include "seaload/stats/transfer_function.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

namespace {

// A response at every speed it was computed for.
struct ResponseOverSpeeds {
  NamedResponse first;  // name and units (and the values at speeds_kn[0])
  std::vector<Real> speeds_kn;
  std::vector<std::vector<Eigen::VectorXcd>> value;  // [speed][frequency](direction)
};

void check_database(const Study& st, const HydroDatabase& db) {
  if (!db.panels.empty()) return;
  const std::string file = st.hydrodynamics->database.string();
  if (!st.responses->requests.cuts.empty()) throw InputError("[[responses.cuts]] need the panel pressures of a database seaload solved; " + file + " has none");
  if (st.viscous) throw InputError("[viscous] needs the panels of a database seaload solved; " + file + " has none");
  if (st.speeds_kn.back() > 0)
    throw InputError("[speeds] above 0 need the panel solver (forward speed solves at the encounter frequencies): remove 'database' from [hydrodynamics]");
  if (!st.searches.empty())
    throw InputError("[[search]] '" + st.searches.front().name + "' needs the panel solver (transfer functions at any heading and speed): "
                     "remove 'database' from [hydrodynamics]");
}

MotionModelSettings motion_model_settings(const StudyContext& ctx) {
  const Study& st = ctx.study;
  const ResponsesSettings& rs = *st.responses;
  MotionModelSettings s;
  s.mass = *ctx.mass;
  s.structure = ctx.structural_modes;
  s.mode_shapes = ctx.modes;
  s.external_stiffness = rs.external_stiffness;
  s.external_damping = rs.external_damping;
  s.roll_damping_fraction = rs.roll_damping_fraction;
  if (st.viscous) {
    const ViscousSettings& vs = *st.viscous;
    s.drag = vs.components;
    s.strip_length = vs.strip_length;
    s.linearization.kind = vs.linearization;
    s.linearization.wave_amplitude = vs.wave_amplitude;
    if (vs.linearization == DragLinearization::Kind::sea_state) {
      const SpectrumPtr sea = make_spectrum(vs.sea_state);
      for (Real w : ctx.database->omega) s.linearization.spectrum.push_back(sea->density(w));
    }
  }
  s.fins = st.fins;
  return s;
}

// The generalised modes' dry and wet natural frequencies: dry sqrt(c / a) of the structure, wet
// where omega^2 (a + A(omega)) = c + C (the mode's own row: its couplings left out), above the
// database's frequencies with A(infinity).
void generalized_mode_frequencies(const StudyContext& ctx, nlohmann::json& r) {
  const HydroDatabase& db = *ctx.database;
  const MotionModel& model = *ctx.model;
  if (db.dofs.size() <= 6) return;
  Table table{{{"mode", ""}, {"dry", "rad/s"}, {"wet", "rad/s"}, {"wet / dry", ""}, {"added mass from", ""}}, {}};
  const StructureSettings* reference = ctx.study.structure && !ctx.study.structure->reference_source.empty() ? &*ctx.study.structure : nullptr;
  if (reference) table.columns.insert(table.columns.end(), {{"reference dry", "rad/s"}, {"reference wet", "rad/s"}});
  for (size_t k = 6; k < db.dofs.size(); ++k) {
    const StructuralMode& s = ctx.structural_modes.at(k - 6);
    const Real dry = std::sqrt(s.stiffness / s.mass);
    const long i = static_cast<long>(k);
    Real wet = 0;
    std::string basis = "A(ω)";
    try {
      wet = natural_frequency(db, model, static_cast<int>(k));
    } catch (const NumericalError&) {
      const bool above = model.stiffness(i, i) > db.omega.back() * db.omega.back() * (model.mass(i, i) + db.added_mass.back()(i, i));
      if (!above || db.infinite_frequency_added_mass.rows() != static_cast<long>(db.dofs.size())) throw;
      wet = std::sqrt(model.stiffness(i, i) / (model.mass(i, i) + db.infinite_frequency_added_mass(i, i)));
      basis = "A(∞)";
    }
    r["generalized_modes"].push_back({{"mode", db.dofs[k]}, {"dry_natural_frequency_rad_s", dry}, {"wet_natural_frequency_rad_s", wet},
                                      {"added_mass_from", basis == "A(ω)" ? "database" : "infinite_frequency"}});
    table.rows.push_back({db.dofs[k], format_number(dry, 4), format_number(wet, 4), format_number(wet / dry, 3), basis});
    if (reference)
      for (const std::vector<Real>* values : {&reference->reference_dry, &reference->reference_wet})
        table.rows.back().push_back(k - 6 < values->size() ? format_number((*values)[k - 6], 4) : std::string("–"));
  }
  ctx.page.heading("Generalised modes: dry and wet natural frequencies", 3);
  ctx.page.paragraph(HtmlText("Wet: ω² (a + A(ω)) = c + C of each mode's own row (structural a, c; A, C of the water, Newman's restoring), "
                              "with the added mass at infinite frequency where that root lies above the database's ")
                     << format_number(db.omega.back(), 3) << " rad/s."
                     << (reference ? " Reference: " + reference->reference_source + " (a comparison)." : std::string()));
  ctx.page.table(table);
}

void model_results(const StudyContext& ctx, nlohmann::json& r) {
  const HydroDatabase& db = *ctx.database;
  if (!ctx.model->drag.empty()) r["drag_strips"] = ctx.model->drag.size();
  for (int k : {2, 3, 4}) {
    try {
      r["natural_period_s"][db.dofs[k]] = 2 * pi / natural_frequency(db, *ctx.model, k);
    } catch (const NumericalError& e) {
      r["natural_period_s"][db.dofs[k]] = e.what();
    }
  }
  if (ctx.study.responses->roll_damping_fraction > 0) r["added_roll_damping"] = ctx.model->damping(3, 3);
  generalized_mode_frequencies(ctx, r);
}

// The headings (rad) and speeds (m/s) the encounter-frequency grid covers: the study's (0 to 180
// deg with polars), and the ends of every search's ranges (with beam seas when inside them: the encounter frequencies met
// between the ends lie between theirs and the wave frequencies').
std::pair<std::vector<Real>, std::vector<Real>> grid_waves(const Study& st, const HydroDatabase& db) {
  std::vector<Real> headings = db.wave_direction, speeds = moving_speeds(st);
  // The polars' and the operability's 0 to 180 deg (their speeds lie within the study's).
  if ((st.design && !st.design->polars.empty()) || st.operability) headings.insert(headings.end(), {0.0, pi / 2, pi});
  for (const SearchSettings& s : st.searches) {
    for (Real deg : {s.heading_from_deg, s.heading_to_deg}) headings.push_back(deg * pi / 180);
    if (s.heading_from_deg < 90 && s.heading_to_deg > 90) headings.push_back(pi / 2);
    for (Real kn : {s.speed_from_kn, s.speed_to_kn}) speeds.push_back(kn * metres_per_second_per_knot);
  }
  if (speeds.empty()) speeds.push_back(0.0);  // a study at rest: the grid's waves met at their own frequencies
  for (std::vector<Real>* v : {&headings, &speeds}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  return {headings, speeds};
}

// The motions at the study's speeds above 0 by the encounter-frequency method, from one
// encounter-frequency grid (kept for the searches when the study has any).
std::vector<MotionRaos> encounter_motions(StudyContext& ctx, nlohmann::json& r) {
  const HydroDatabase& db = *ctx.database;
  std::vector<MotionRaos> at_speed;
  if (!ctx.solver) ctx.solver = std::make_unique<BemSolver>(*ctx.mesh, bem_options(ctx.study), ctx.modes);
  // The grid's seed comes from the hydrodynamics stage when it solved; a cached database (or one
  // read from a file) has no factorisations, so its frequencies are solved here the same way:
  // the grid, and so the results, do not depend on the cache.
  if (ctx.grid_seed.empty() && ctx.study.encounter_grid.method == EncounterGridMethod::interpolated)
    solve_database(*ctx.solver, db.omega, grid_functionals(ctx.study, *ctx.solver), &ctx.grid_seed, grid_field_points(ctx.study, *ctx.solver));
  const auto [headings, speeds] = grid_waves(ctx.study, db);
  ctx.grid = std::make_unique<EncounterGrid>(*ctx.solver, db.omega, headings, speeds, *ctx.model, ctx.study.encounter_grid, ctx.grid_seed,
                                             study_cuts(ctx.study), study_surface_points(ctx.study));
  ctx.grid_seed.clear();
  EncounterGridReport grid = ctx.grid->report();
  for (Real U : moving_speeds(ctx.study)) at_speed.push_back(ctx.grid->motions(db.omega, db.wave_direction, U, &grid));
  if (!keeps_encounter_grid(ctx.study)) {
    ctx.grid.reset();
    ctx.solver.reset();  // its matrices are not needed after the grid
  }
  nlohmann::json poles = nlohmann::json::array();
  for (Complex p : grid.poles) poles.push_back({p.real(), p.imag()});
  r["encounter_grid"] = {{"method", enum_name(ctx.study.encounter_grid.method)},
                         {"panel_solves", grid.panel_solves},
                         {"waves", grid.waves},
                         {"encounter_frequencies", grid.frequencies},
                         {"nodes_rad_s", grid.nodes},
                         {"refinements", grid.refinements},
                         {"database_nodes", grid.seeded_nodes},
                         {"poles_rad_s", poles},
                         {"leave_one_out_error", grid.leave_one_out_error},
                         {"check_frequencies_rad_s", grid.check_frequencies},
                         {"check_radiation_error", grid.check_radiation_error},
                         {"check_diffraction_error", grid.check_diffraction_error},
                         {"seconds", {{"panel_solves", grid.panel_seconds}, {"interpolation", grid.interpolation_seconds},
                                      {"equations_of_motion", grid.motion_seconds}}}};
  return at_speed;
}

// The same by the translating-pulsating source: a solver of its own (the source formulation for
// the struts, no lid, no fore-aft symmetry) on the database's panels.
std::vector<MotionRaos> translating_pulsating_motions(StudyContext& ctx, nlohmann::json& r) {
  const HydroDatabase& db = *ctx.database;
  BemOptions options = bem_options(ctx.study);
  options.formulation = BemFormulation::source;
  options.remove_irregular_frequencies = false;
  options.use_fore_aft_symmetry = false;
  const BemSolver solver(*ctx.mesh, options, ctx.modes);
  TranslatingPulsatingReport report;
  std::vector<MotionRaos> at_speed;
  for (Real U : moving_speeds(ctx.study))
    at_speed.push_back(solve_motions_translating_pulsating(solver, db.omega, db.wave_direction, U, *ctx.model, &report, db.panels.centroid));
  r["translating_pulsating"] = {{"panel_solves", report.panel_solves},
                                {"panels", solver.panel_centroids().size()},
                                {"seconds", {{"panel_solves", report.panel_seconds}, {"equations_of_motion", report.motion_seconds}}}};
  return at_speed;
}

// The motions at every speed: zero speed from the database, the others by the study's
// forward-speed method; returns those of the other method when the study compares them.
std::vector<MotionRaos> solve_motions_over_speeds(StudyContext& ctx, nlohmann::json& r) {
  const HydrodynamicsSettings& h = *ctx.study.hydrodynamics;
  const bool translating_pulsating = h.forward_speed == ForwardSpeedMethod::translating_pulsating;
  std::vector<MotionRaos> encounter, translating;
  if (uses_encounter_grid(ctx.study)) encounter = encounter_motions(ctx, r);
  if (translating_pulsating || h.compare_forward_speed) translating = translating_pulsating_motions(ctx, r);
  std::vector<MotionRaos>& at_speed = translating_pulsating ? translating : encounter;
  auto next = at_speed.begin();
  for (Real speed_kn : ctx.study.speeds_kn) {
    MotionRaos motions = speed_kn == 0 ? solve_motions(*ctx.database, *ctx.model) : std::move(*next++);
    r["drag_iterations"][format_number(speed_kn, 4) + " kn"] = motions.drag_iterations;
    ctx.motions_by_speed.push_back(std::move(motions));
  }
  return h.compare_forward_speed ? std::move(translating_pulsating ? encounter : translating) : std::vector<MotionRaos>();
}

// Every response over the speeds, in the order first met.
std::vector<ResponseOverSpeeds> responses_over_speeds(StudyContext& ctx) {
  std::vector<ResponseOverSpeeds> out;
  for (size_t v = 0; v < ctx.motions_by_speed.size(); ++v)
    for (NamedResponse& x : ctx.responses->evaluate(ctx.motions_by_speed[v])) {
      auto it = std::find_if(out.begin(), out.end(), [&](const ResponseOverSpeeds& o) { return o.first.name == x.name; });
      if (it == out.end()) it = out.insert(out.end(), {x, {}, {}});
      it->speeds_kn.push_back(ctx.study.speeds_kn[v]);
      it->value.push_back(std::move(x.value));
    }
  return out;
}

// The RMS von Mises stress of the stress points that have a sea state, per speed and heading.
void von_mises_part(StudyContext& ctx, nlohmann::json& r) {
  const ResponsesSettings& rs = *ctx.study.responses;
  if (rs.stress_sea_states.empty()) return;
  const std::vector<Real>& directions = ctx.database->wave_direction;
  Table table{{{"point", ""}, {"sea state", ""}, {"speed", "kn"}, {"heading", "deg"}, {"RMS von Mises", "MPa"}}, {}};
  for (size_t v = 0; v < ctx.motions_by_speed.size(); ++v)
    for (const StressRequest& p : ctx.responses->requests().stresses)
      for (const auto& [name, sea_state] : rs.stress_sea_states) {
        if (name != p.name) continue;
        const SpectrumPtr sea = make_spectrum(sea_state);
        std::vector<Real> ordinates;
        for (Real w : ctx.database->omega) ordinates.push_back(sea->density(w));
        const std::vector<Real> rms = von_mises_rms_by_direction(ctx.motions_by_speed[v], p, ordinates);
        const Real speed_kn = ctx.study.speeds_kn[v];
        for (size_t h = 0; h < rms.size(); ++h) {
          r["von_mises_rms"][p.name].push_back({{"speed_kn", speed_kn}, {"heading_deg", directions[h] * 180 / pi}, {"rms_pa", rms[h]}});
          table.rows.push_back({p.name, sea->description(), format_number(speed_kn, 4), format_number(directions[h] * 180 / pi, 4),
                                format_number(1e-6 * rms[h], 4)});
        }
      }
  ctx.page.heading("Von Mises stress", 3);
  ctx.page.paragraph("RMS von Mises stress in each stress point's sea state, sqrt(tr(Q Σ)) from the covariance Σ of the six stress "
                     "components over the wave spectrum (Segalman et al. 2000), not the RAO of an equivalent stress.");
  ctx.page.table(table);
}

// Keane et al.'s Fig. 13 (seed 001): the spatial mean of the stress points' RMS von Mises stress
// against heading, a curve per sea state ([[responses.von_mises_sea_states]]) and speed.
void von_mises_polar(StudyContext& ctx, nlohmann::json& r) {
  const ResponsesSettings& rs = *ctx.study.responses;
  if (rs.von_mises_sea_states.empty()) return;
  const std::vector<StressRequest>& points = ctx.responses->requests().stresses;
  std::vector<size_t> order(ctx.database->wave_direction.size());
  for (size_t h = 0; h < order.size(); ++h) order[h] = h;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ctx.database->wave_direction[a] < ctx.database->wave_direction[b]; });
  Table table{{{"sea state", ""}, {"speed", "kn"}, {"heading", "deg"}, {"spatial mean", "MPa"}, {"largest", "MPa"}, {"at", ""}}, {}};
  std::vector<Curve> curves;
  for (size_t s = 0; s < rs.von_mises_sea_states.size(); ++s) {
    const SpectrumPtr sea = make_spectrum(rs.von_mises_sea_states[s]);
    std::vector<Real> ordinates;
    for (Real w : ctx.database->omega) ordinates.push_back(sea->density(w));
    for (size_t v = 0; v < ctx.motions_by_speed.size(); ++v) {
      const Real speed_kn = ctx.study.speeds_kn[v];
      std::vector<Real> mean(order.size(), 0.0), largest(order.size(), 0.0);
      std::vector<std::string> at(order.size());
      for (const StressRequest& p : points) {
        const std::vector<Real> rms = von_mises_rms_by_direction(ctx.motions_by_speed[v], p, ordinates);
        for (size_t h = 0; h < rms.size(); ++h) {
          mean[h] += rms[h] / static_cast<Real>(points.size());
          if (rms[h] > largest[h]) largest[h] = rms[h], at[h] = p.name;
        }
      }
      Curve c{format_number(speed_kn, 4) + " kn, " + sea->description(), {}, {}, static_cast<int>(s), speed_line_style(v)};
      for (size_t h : order) {
        const Real heading_deg = ctx.database->wave_direction[h] * 180 / pi;
        c.x.push_back(heading_deg);
        c.y.push_back(1e-6 * mean[h]);
        r["von_mises_spatial_mean"].push_back({{"sea_state", sea->description()}, {"speed_kn", speed_kn}, {"heading_deg", heading_deg},
                                               {"mean_rms_pa", mean[h]}, {"largest_rms_pa", largest[h]}, {"largest_at", at[h]}});
        table.rows.push_back({sea->description(), format_number(speed_kn, 4), format_number(heading_deg, 4), format_number(1e-6 * mean[h], 4),
                              format_number(1e-6 * largest[h], 4), at[h]});
      }
      curves.push_back(c);
    }
  }
  const bool mirror = mirrored_about_centreplane(ctx);
  plot_polar(curves, "Spatial mean RMS von Mises stress over " + std::to_string(points.size()) + " points", "RMS von Mises (MPa)", mirror,
             ctx.report.file("von_mises_polar.png"));
  ctx.page.heading("Von Mises stress against heading", 3);
  ctx.page.paragraph("The mean over the " + std::to_string(points.size()) +
                     " stress points of their RMS von Mises stress (as Keane et al., Fig. 13), a curve per sea state (colour) and speed "
                     "(line style)" + std::string(mirror ? ", mirrored to the port side." : "."));
  ctx.page.figure("von_mises_polar.png", "spatial mean RMS von Mises stress against heading");
  ctx.page.table(table);
}

// The headings a plot shows: all of up to 7, else those nearest 0, 45, 90, 135 and 180 deg (the
// CSV has every heading; 13 curves per speed are no longer told apart).
std::vector<size_t> plotted_headings(const std::vector<Real>& heading_deg) {
  std::vector<size_t> out;
  if (heading_deg.size() <= 7) {
    for (size_t h = 0; h < heading_deg.size(); ++h) out.push_back(h);
    return out;
  }
  for (Real target : {0.0, 45.0, 90.0, 135.0, 180.0}) {
    const auto nearest = std::min_element(heading_deg.begin(), heading_deg.end(),
                                          [&](Real a, Real b) { return std::abs(a - target) < std::abs(b - target); });
    const size_t h = static_cast<size_t>(nearest - heading_deg.begin());
    if (std::find(out.begin(), out.end(), h) == out.end()) out.push_back(h);
  }
  return out;
}

// The speeds a plot shows, each in its own line style: all of up to 4, else the first, the last
// and two evenly between.
std::vector<size_t> plotted_speeds(size_t count) {
  std::vector<size_t> out;
  for (size_t k = 0; k < std::min<size_t>(count, 4); ++k) out.push_back(count <= 4 ? k : k * (count - 1) / 3);
  return out;
}

// One response's RAO table, its plots (amplitude and phase against omega and lambda/L, a colour
// per heading and a line style per speed) and its largest peak at each speed; returns its row of
// the page's table.
std::vector<HtmlText> write_response(StudyContext& ctx, const ResponseOverSpeeds& over, const std::vector<Real>& heading_deg,
                                     const std::vector<Real>& lambda_over_l, nlohmann::json& r) {
  const NamedResponse& resp = over.first;
  const std::vector<Real>& omega = ctx.database->omega;
  const Real max_lambda_over_l = 10;  // the long-wave end, where responses only follow the wave, is left out
  TransferFunction::Grid amplitude(over.speeds_kn.size()), phase(over.speeds_kn.size());
  nlohmann::json peaks = nlohmann::json::array();
  std::string peak_text;
  for (size_t s = 0; s < over.speeds_kn.size(); ++s) {
    Real largest = -1;
    std::string largest_text;
    for (size_t h = 0; h < heading_deg.size(); ++h) {
      std::vector<Real> a, p;
      for (size_t f = 0; f < omega.size(); ++f) {
        a.push_back(std::abs(over.value[s][f][h]));
        p.push_back(std::arg(over.value[s][f][h]) * 180 / pi);
      }
      const size_t peak = std::max_element(a.begin(), a.end()) - a.begin();
      peaks.push_back({{"speed_kn", over.speeds_kn[s]}, {"heading_deg", heading_deg[h]}, {"amplitude", a[peak]}, {"omega", omega[peak]},
                       {"lambda_over_L", lambda_over_l[peak]}});
      if (a[peak] > largest) {
        largest = a[peak];
        largest_text = format_number(resp.plot_scale * a[peak], 4) + " at " + format_number(lambda_over_l[peak], 3) + " (" +
                       format_number(heading_deg[h], 4) + "°, " + format_number(over.speeds_kn[s], 4) + " kn)";
      }
      amplitude[s].push_back(a);
      phase[s].push_back(p);
    }
    peak_text += (peak_text.empty() ? "" : "; ") + largest_text;
  }
  const std::string csv = "raos/" + resp.name + ".csv", png = "raos/" + resp.name + ".png";
  write_transfer_function(ctx.report.file(csv), TransferFunction(resp.name, omega, heading_deg, over.speeds_kn, amplitude, phase));
  r["raos"][resp.name] = {{"unit", resp.unit}, {"file", csv}, {"peaks", peaks}};
  // A non-dimensional load is its dimensional one scaled (NAME_Mx_nd = NAME_Mx / rho g V): its table alone.
  const bool non_dimensional = resp.name.size() > 3 && resp.name.compare(resp.name.size() - 3, 3, "_nd") == 0;
  if (non_dimensional) return {resp.name, Html{html_label(resp.plot_unit)}, peak_text, html_link(csv, csv), HtmlText("as its dimensional one")};
  std::vector<Curve> by_omega, by_lambda, phase_omega, phase_lambda, legend;
  const std::vector<size_t> headings_shown = plotted_headings(heading_deg), speeds_shown = plotted_speeds(over.speeds_kn.size());
  for (size_t c = 0; c < headings_shown.size(); ++c)
    legend.push_back({"heading " + format_number(heading_deg[headings_shown[c]], 4) + " deg", {}, {}, static_cast<int>(c), 1});
  for (size_t k = 0; k < speeds_shown.size(); ++k)
    legend.push_back({format_number(over.speeds_kn[speeds_shown[k]], 4) + " kn", {}, {}, -1, speed_line_style(k)});
  for (size_t k = 0; k < speeds_shown.size(); ++k)
    for (size_t c = 0; c < headings_shown.size(); ++c) {
      const size_t s = speeds_shown[k], h = headings_shown[c];
      Curve amplitude_omega{"", omega, {}, static_cast<int>(c), speed_line_style(k)};
      Curve phase_w = amplitude_omega, amplitude_lambda = amplitude_omega, phase_l = amplitude_omega;
      amplitude_lambda.x.clear();
      phase_l.x.clear();
      for (size_t f = 0; f < omega.size(); ++f) {
        amplitude_omega.y.push_back(resp.plot_scale * amplitude[s][h][f]);
        phase_w.y.push_back(phase[s][h][f]);
        if (lambda_over_l[f] <= max_lambda_over_l) {
          amplitude_lambda.x.push_back(lambda_over_l[f]);
          amplitude_lambda.y.push_back(amplitude_omega.y.back());
          phase_l.x.push_back(lambda_over_l[f]);
          phase_l.y.push_back(phase[s][h][f]);
        }
      }
      by_omega.push_back(std::move(amplitude_omega));
      phase_omega.push_back(std::move(phase_w));
      by_lambda.push_back(std::move(amplitude_lambda));
      phase_lambda.push_back(std::move(phase_l));
    }
  plot_amplitude_and_phase({{"wave frequency ω (rad/s)", by_omega, phase_omega}, {"wavelength / vessel length λ/L (-)", by_lambda, phase_lambda}},
                           ctx.study.vessel->name + ": " + resp.name, "amplitude (" + resp.plot_unit + ")", ctx.report.file(png), legend);
  return {resp.name, Html{html_label(resp.plot_unit)}, peak_text, html_link(csv, csv), html_link(png, "plot")};
}

// compare_forward_speed: heave, pitch and the cuts' loads at each speed above 0 by both
// forward-speed methods, a figure per speed (a frame per response, a colour per heading, a line
// style per method), their CSV, and per response and heading each method's peak and their
// largest difference over the frequencies.
void write_forward_speed_comparison(StudyContext& ctx, std::vector<MotionRaos>& compared, const std::vector<Real>& heading_deg,
                                    nlohmann::json& r) {
  const ForwardSpeedMethod mine = ctx.study.hydrodynamics->forward_speed;
  const ForwardSpeedMethod other = mine == ForwardSpeedMethod::encounter ? ForwardSpeedMethod::translating_pulsating : ForwardSpeedMethod::encounter;
  const std::string method[2] = {enum_name(mine), enum_name(other)};
  std::vector<std::string> names = {"heave", "pitch"};
  for (const CutRequest& c : ctx.study.responses->requests.cuts)
    for (const std::string& component : c.components) names.push_back(c.cut.name + "_" + component);
  const std::vector<Real>& omega = ctx.database->omega;
  const std::vector<size_t> headings_shown = plotted_headings(heading_deg);
  ctx.page.heading("Forward speed: the two methods");
  ctx.page.paragraph(HtmlText("Heave, pitch and the sectional loads at each speed above 0 by the study's forward-speed method (" + method[0] +
                              ", solid) and by the other (" + method[1] +
                              ", dashed), with the same mass model, drag and fins. The encounter-frequency method takes the zero-speed Green "
                              "function at the encounter frequency with the uniform stream's m-terms; the translating-pulsating source solves the "
                              "Neumann-Kelvin problem itself (the speed's own waves, Brard's waterline integral for the struts). Per response and "
                              "heading each method's peak and their largest difference over the frequencies as a share of the study's method's peak:"));
  Table table{{{"response", ""}, {"speed", "kn"}, {"heading", "deg"}, {"peak, " + method[0], ""}, {"peak, " + method[1], ""},
               {"largest difference / peak", "%"}},
              {}};
  std::filesystem::create_directories(ctx.report.file("forward_speed"));
  size_t k = 0;
  for (size_t v = 0; v < ctx.study.speeds_kn.size(); ++v) {
    if (ctx.study.speeds_kn[v] == 0) continue;
    const std::string speed = format_number(ctx.study.speeds_kn[v], 4);
    const std::vector<NamedResponse> by[2] = {ctx.responses->evaluate(ctx.motions_by_speed[v], names), ctx.responses->evaluate(compared[k++], names)};
    std::vector<CurvePanel> panels;
    std::ostringstream csv;
    csv << "response,unit,speed_kn,heading_deg,omega";
    for (const std::string& m : method) csv << ",amplitude_" << m << ",phase_deg_" << m;
    csv << "\n" << std::setprecision(8);
    // Each response by both methods and its largest amplitude; those that vanish by symmetry (below
    // 1e-6 of the largest of their unit) are left out.
    std::vector<std::array<const NamedResponse*, 2>> responses;
    std::map<std::string, Real> largest_of_unit;
    for (const std::string& name : names) {
      std::array<const NamedResponse*, 2> x;
      for (int m = 0; m < 2; ++m) x[m] = &*std::find_if(by[m].begin(), by[m].end(), [&](const NamedResponse& n) { return n.name == name; });
      responses.push_back(x);
      for (const Eigen::VectorXcd& value : x[0]->value) largest_of_unit[x[0]->unit] = std::max(largest_of_unit[x[0]->unit], value.cwiseAbs().maxCoeff());
    }
    for (const std::array<const NamedResponse*, 2>& x : responses) {
      Real largest = 0;
      for (const Eigen::VectorXcd& value : x[0]->value) largest = std::max(largest, value.cwiseAbs().maxCoeff());
      if (largest < 1e-6 * largest_of_unit[x[0]->unit]) continue;
      const std::string& name = x[0]->name;
      CurvePanel panel{{name, "wave frequency ω (rad/s)", "amplitude (" + x[0]->plot_unit + ")"}, {}};
      for (size_t h = 0; h < heading_deg.size(); ++h) {
        const long column = static_cast<long>(h);
        Real peak[2] = {0, 0}, difference = 0;
        for (size_t f = 0; f < omega.size(); ++f) {
          csv << name << "," << x[0]->unit << "," << speed << "," << heading_deg[h] << "," << omega[f];
          for (int m = 0; m < 2; ++m) {
            const Complex value = x[m]->value[f][column];
            peak[m] = std::max(peak[m], std::abs(value));
            csv << "," << std::abs(value) << "," << std::arg(value) * 180 / pi;
          }
          csv << "\n";
          difference = std::max(difference, std::abs(std::abs(x[0]->value[f][column]) - std::abs(x[1]->value[f][column])));
        }
        const Real share = peak[0] > 0 ? 100 * difference / peak[0] : 0;
        // A row per heading where the response does not vanish by symmetry.
        if (std::max(peak[0], peak[1]) >= 1e-6 * largest_of_unit[x[0]->unit]) {
          r["forward_speed_comparison"].push_back({{"response", name}, {"speed_kn", ctx.study.speeds_kn[v]}, {"heading_deg", heading_deg[h]},
                                                   {"peak_" + method[0], peak[0]}, {"peak_" + method[1], peak[1]},
                                                   {"largest_difference_percent", share}});
          table.rows.push_back({name, speed, format_number(heading_deg[h], 4),
                                format_number(x[0]->plot_scale * peak[0], 4) + " " + x[0]->plot_unit,
                                format_number(x[1]->plot_scale * peak[1], 4) + " " + x[1]->plot_unit, format_number(share, 3)});
        }
        const auto shown = std::find(headings_shown.begin(), headings_shown.end(), h);
        if (shown == headings_shown.end()) continue;
        for (int m = 0; m < 2; ++m) {
          Curve curve{"", omega, {}, static_cast<int>(shown - headings_shown.begin()), m == 0 ? 1 : 3};
          for (size_t f = 0; f < omega.size(); ++f) curve.y.push_back(x[m]->plot_scale * std::abs(x[m]->value[f][column]));
          panel.curves.push_back(std::move(curve));
        }
      }
      panels.push_back(std::move(panel));
    }
    std::vector<Curve> legend;
    for (size_t c = 0; c < headings_shown.size(); ++c)
      legend.push_back({"heading " + format_number(heading_deg[headings_shown[c]], 4) + " deg", {}, {}, static_cast<int>(c), 1});
    for (int m = 0; m < 2; ++m) legend.push_back({method[m], {}, {}, -1, m == 0 ? 1 : 3});
    const std::string stem = "forward_speed/methods_" + speed + "kn";
    write_file_atomically(ctx.report.file(stem + ".csv"), [&](std::ostream& os) { os << csv.str(); });
    plot_curve_panels(panels, 4, ctx.study.vessel->name + " at " + speed + " kn: " + method[0] + " (solid) and " + method[1] + " (dashed)",
                      legend, ctx.report.file(stem + ".png"));
    ctx.page.figure(stem + ".png", "heave, pitch and sectional loads at " + speed + " kn by both forward-speed methods");
    ctx.page.paragraph(HtmlText("Both methods' amplitudes and phases: ") << html_link(stem + ".csv", stem + ".csv") << ".");
  }
  ctx.page.table(table);
}

// Where a study by the encounter-frequency method meets the zero-speed problem's narrow
// resonances: every response's one-point spikes at speed met at one (resonance_spikes); and the
// grid's measured interpolation error where it exceeds its tolerance. Into summary.json
// (results.responses.encounter_method_warnings) and, when there are any, a table on the page.
void encounter_method_warnings(StudyContext& ctx, const std::vector<ResponseOverSpeeds>& responses, const std::vector<Real>& heading_deg,
                               nlohmann::json& r) {
  if (!r.contains("encounter_grid") || ctx.study.hydrodynamics->forward_speed != ForwardSpeedMethod::encounter) return;
  const nlohmann::json& grid = r["encounter_grid"];
  const HydroDatabase& db = *ctx.database;
  std::vector<Complex> poles;
  for (const nlohmann::json& p : grid["poles_rad_s"]) poles.emplace_back(p[0].get<Real>(), p[1].get<Real>());
  nlohmann::json warnings = nlohmann::json::array();
  // The page's rows: one per (speed, heading, frequency) with the responses that spike there.
  struct Place {
    Real omega_e;
    Complex pole;
    std::vector<std::string> responses;
    Real largest_ratio = 0;
  };
  std::map<std::tuple<Real, Real, Real>, Place> places;
  for (const ResponseOverSpeeds& over : responses)
    for (size_t s = 0; s < over.speeds_kn.size(); ++s) {
      if (over.speeds_kn[s] == 0) continue;
      for (const ResonanceSpike& spike : resonance_spikes(db.omega, db.wave_direction, over.speeds_kn[s] * metres_per_second_per_knot,
                                                          db.water.gravity, db.water.depth, over.value[s], poles)) {
        const Real heading = heading_deg[spike.heading], omega = db.omega[spike.frequency];
        warnings.push_back({{"response", over.first.name}, {"speed_kn", over.speeds_kn[s]}, {"heading_deg", heading}, {"omega_rad_s", omega},
                            {"encounter_omega_rad_s", spike.encounter_omega}, {"resonance_rad_s", spike.pole.real()},
                            {"half_width_rad_s", spike.pole.imag()}, {"spike_over_larger_neighbour", spike.over_neighbours}});
        Place& place = places.try_emplace({over.speeds_kn[s], heading, omega}, Place{spike.encounter_omega, spike.pole, {}}).first->second;
        place.responses.push_back(over.first.name);
        place.largest_ratio = std::max(place.largest_ratio, spike.over_neighbours);
      }
    }
  const Real tolerance = ctx.study.encounter_grid.tolerance;
  const size_t spikes = warnings.size();
  std::string over_tolerance;  // the grid's measured errors above its tolerance
  for (const char* key : {"check_radiation_error", "check_diffraction_error"})
    if (grid[key].get<Real>() > tolerance) {
      warnings.push_back({{"grid", key}, {"error", grid[key]}, {"tolerance", tolerance}});
      over_tolerance += (over_tolerance.empty() ? "" : ", ") + std::string(key) + " " + format_number(grid[key].get<Real>(), 3);
    }
  r["encounter_method_warnings"] = warnings;
  if (warnings.empty()) return;
  ctx.page.heading("Where the encounter-frequency method is not to be trusted", 3);
  HtmlText text("The encounter-frequency method evaluates the zero-speed problem at the encounter frequency, so it meets the zero-speed "
                "problem's resonances, which forward speed sweeps away (a SWATH's waves trapped between the hulls at rest: the poles of "
                "the encounter-frequency grid, with their half-widths). ");
  Table table{{{"speed", "kn"}, {"heading", "deg"}, {"ω₀", "rad/s"}, {"ω_e met", "rad/s"}, {"resonance at rest", "rad/s"}, {"its half-width", "rad/s"},
               {"responses with a spike there", ""}, {"largest spike / larger neighbour", ""}},
              {}};
  for (const auto& [key, place] : places) {
    std::string names;
    for (size_t k = 0; k < place.responses.size() && k < 8; ++k) names += (k ? ", " : "") + place.responses[k];
    if (place.responses.size() > 8) names += " and " + format_number(place.responses.size() - 8) + " more";
    table.rows.push_back({format_number(std::get<0>(key), 4), format_number(std::get<1>(key), 4), format_number(std::get<2>(key), 4),
                          format_number(place.omega_e, 4), format_number(place.pole.real(), 4), format_number(place.pole.imag(), 2), names,
                          format_number(place.largest_ratio, 3)});
  }
  if (spikes > 0)
    text << HtmlText(format_number(spikes) + " one-point spikes at speed (above 5 % of the response's largest and 1.5 times the "
                     "larger neighbour) are met at one of them (within three half-widths, plus half the step to the neighbouring "
                     "frequencies met) and are to be read as the method's, not the ship's; the translating-pulsating source (")
         << Html{"<code>forward_speed = \"translating-pulsating\"</code>"} << HtmlText(") has no such resonance. ");
  if (!over_tolerance.empty())
    text << HtmlText("The grid's interpolation error measured between its nodes exceeds its tolerance " + format_number(tolerance, 3) + ": " +
                     over_tolerance + ".");
  ctx.page.paragraph(text);
  if (!table.rows.empty()) ctx.page.table(table);
  if (spikes > 0) ctx.page.paragraph(HtmlText("Each spike, response by response, in summary.json (results.responses.encounter_method_warnings)."));
}

void write_responses(StudyContext& ctx, std::vector<MotionRaos>& compared, nlohmann::json& r) {
  const HydroDatabase& db = *ctx.database;
  std::vector<Real> heading_deg, lambda_over_l;
  for (Real b : db.wave_direction) heading_deg.push_back(b * 180 / pi);
  const Real length = waterline_length(*ctx.mesh);
  for (Real w : db.omega) lambda_over_l.push_back(2 * pi / wavenumber(w, db.water.gravity, db.water.depth) / length);
  ctx.page.heading("Responses");
  const Html omega_e{"ω<sub>e</sub>"};
  ctx.page.paragraph(HtmlText("Transfer functions per metre of wave amplitude against the wave frequency ")
                     << Html{"ω<sub>0</sub>"} << ", phases relative to the incident wave at the origin (time factor "
                     << Html{"e<sup>+iω<sub>e</sub>t</sup>"} << " at the encounter frequency " << omega_e
                     << "; a response lags the wave by -phase). "
                     << (ctx.study.hydrodynamics->forward_speed == ForwardSpeedMethod::encounter
                             ? HtmlText("Forward speed by the encounter-frequency method (zero-speed Green function at ")
                                   << omega_e << ", m-terms and Tuck's theorem, for the whole body and for each cut's part alike). "
                             : HtmlText("Forward speed by the translating-pulsating source (the Neumann-Kelvin problem at ")
                                   << omega_e << ", the uniform stream's m-terms, Brard's waterline integral; the cuts integrate its panel pressures). ")
                     << HtmlText("Motions about " +
                              ctx.study.settings["hydrostatics"]["reference_point"].dump() +
                              " m, sectional loads in body axes on the part the cut's normal points to. Wavelength λ against the vessel's "
                              "length L = " + format_number(length, 4) + " m. The plots show up to 7 headings (of more, those nearest 0, 45, 90, 135 and 180°) and 4 speeds; each "
                              "table has them all, in the statistics' RAO layout, and all of them, complex, are in ")
                     << html_link("raos/raos.nc", "raos/raos.nc") << ".");
  if (r.contains("encounter_grid")) {
    const nlohmann::json& g = r["encounter_grid"];
    ctx.page.paragraph(HtmlText("At speed: " + format_number(g["panel_solves"].get<int>()) + " panel solves for " +
                                format_number(g["waves"].get<int>()) + " waves met at " + format_number(g["encounter_frequencies"].get<int>()) +
                                " distinct encounter frequencies (" + g["method"].get<std::string>() +
                                (g["method"] == "interpolated" ? " on the encounter-frequency grid, " + format_number(g["poles_rad_s"].size()) +
                                                                     " poles of its rational fit divided out" : "") +
                                "; nodes, poles and times in summary.json)."));
  }
  std::filesystem::create_directories(ctx.report.file("raos"));
 
  const std::vector<ResponseOverSpeeds> responses = responses_over_speeds(ctx);
  Table table{{{"response", ""}, {"unit", ""}, {"largest peak at each speed: amplitude at λ/L (heading, speed)", ""}, {"table", ""}, {"plots", ""}}, {}};
  std::vector<RaoSeries> series;
  for (const ResponseOverSpeeds& over : responses) {
    table.rows.push_back(write_response(ctx, over, heading_deg, lambda_over_l, r));
    series.push_back({over.first.name, over.first.unit, over.speeds_kn, over.value});
  }
  write_rao_netcdf(ctx.report.file("raos/raos.nc"), db.omega, heading_deg, ctx.study.speeds_kn, series);
  ctx.page.table(table);
  encounter_method_warnings(ctx, responses, heading_deg, r);
  von_mises_part(ctx, r);
  von_mises_polar(ctx, r);
  for (const char* dof : {"heave", "pitch", "roll"}) ctx.page.figure(std::string("raos/") + dof + ".png", std::string(dof) + " RAO");
  // The first two generalised modes' principal coordinates (Keane et al. Fig. 6: |p7|, |p8|).
  for (size_t k = 6; k < std::min<size_t>(8, db.dofs.size()); ++k)
    ctx.page.figure("raos/" + db.dofs[k] + ".png", "principal coordinate of " + db.dofs[k]);
  for (const CutRequest& c : ctx.study.responses->requests.cuts)
    if (std::find(c.components.begin(), c.components.end(), "Mx") != c.components.end())
      ctx.page.figure("raos/" + c.cut.name + "_Mx.png", c.cut.name + " Mx RAO");
  if (!compared.empty()) write_forward_speed_comparison(ctx, compared, heading_deg, r);
}

}  // namespace

int speed_line_style(size_t k) {
  constexpr int styles[4] = {1, 3, 2, 5};  // solid, long dashes, short dashes, dash-dot
  return styles[k % 4];
}

// With [structure]: the stress points' modal stresses at the ccx result node nearest each one's
// position, and where the study gives none, the cuts' modal loads (the section through the model's
// shells) and the points' modal displacements (rigidly with the nearest beam section, or on the
// nearest shell element).
void modal_values_from_structure(const StudyContext& ctx, ResponseRequests& requests, nlohmann::json& r) {
  const DryModes& dry = *ctx.dry_modes;
  std::vector<size_t> distortion;
  for (size_t m = 0; m < dry.modes.size(); ++m)
    if (!dry.modes[m].rigid) distortion.push_back(m);
  for (const auto& [name, position] : ctx.study.responses->stress_positions) {
    size_t best = 0;
    for (size_t q = 1; q < dry.result_position.size(); ++q)
      if ((dry.result_position[q] - position).squaredNorm() < (dry.result_position[best] - position).squaredNorm()) best = q;
    const Real distance = (dry.result_position[best] - position).norm();
    if (!(distance <= ctx.mapping_distance))
      throw InputError("[[responses.stresses]] '" + name + "': its position is " + format_number(distance, 4) +
                       " m from the nearest node of the structural model, farther than the mapping distance " + format_number(ctx.mapping_distance, 4) + " m");
    auto request = std::find_if(requests.stresses.begin(), requests.stresses.end(), [&](const StressRequest& s) { return s.name == name; });
    for (size_t k = 0; k < distortion.size(); ++k) request->modal_stress.push_back({ctx.modes[k].name, dry.modes[distortion[k]].stress[best]});
    const Vec3& at = dry.result_position[best];
    r["stress_points"].push_back({{"name", name}, {"node_position", {at.x(), at.y(), at.z()}}, {"distance_m", distance}});
  }
  // Cuts: each mode's section load from the model's stresses (about the cut's point).
  for (CutRequest& c : requests.cuts) {
    if (!c.modal_loads.empty()) continue;
    std::vector<Vec6> loads;
    try {
      loads = modal_section_loads(dry, c.cut.plane, c.cut.bounds, c.cut.plane.point);
    } catch (const InputError& e) {
      throw InputError("[[responses.cuts]] '" + c.cut.name + "': " + e.message());
    }
    for (size_t k = 0; k < distortion.size(); ++k) c.modal_loads.push_back({ctx.modes[k].name, loads[distortion[k]]});
  }
  for (ResponsePoint& p : requests.points) {
    if (!p.modal_displacement.empty()) continue;
    for (size_t k = 0; k < distortion.size(); ++k) {
      try {
        p.modal_displacement.push_back({ctx.modes[k].name, mode_displacement_at(dry, distortion[k], {p.position}, ctx.mapping_distance)[0]});
      } catch (const InputError& e) {
        throw InputError("[[responses.points]] '" + p.name + "': " + e.message() + " (give its modal_displacement)");
      }
    }
  }
}

void run_response_stage(StudyContext& ctx) {
  const Study& st = ctx.study;
  check_database(st, *ctx.database);
  ctx.model = build_motion_model(*ctx.database, *ctx.mesh, motion_model_settings(ctx));
  ResponseRequests requests = st.responses->requests;
  nlohmann::json& r = ctx.results["responses"];
  if (ctx.dry_modes) modal_values_from_structure(ctx, requests, r);
  // Points measured against the disturbed surface: its scattered and radiated waves there, from
  // the panel solver (the database's own, or made again for a cached one).
  for (ResponsePoint& p : requests.points)
    if (std::any_of(p.quantities.begin(), p.quantities.end(), [](const std::string& q) { return q.rfind("disturbed_", 0) == 0; })) {
      if (!ctx.solver) ctx.solver = std::make_unique<BemSolver>(*ctx.mesh, bem_options(st), ctx.modes);
      p.disturbed = disturbed_surface(*ctx.solver, *ctx.database, p.position);
    }
  requests.displaced_volume = ctx.hydrostatics->volume;
  requests.vessel_length = waterline_length(*ctx.mesh);
  ctx.responses = std::make_unique<ResponseSet>(*ctx.database, *ctx.model, st.vessel->mass->items, requests);
  model_results(ctx, r);
  std::vector<MotionRaos> compared = solve_motions_over_speeds(ctx, r);
  write_responses(ctx, compared, r);
}

}  // namespace seaload::detail
