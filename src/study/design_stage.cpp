// The [design] stage: design-load tables of the study's responses, short-term in each listed sea
// state (RAOs solved there, the drag linearized in it) at every heading and speed.
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "seaload/bem/solver.hpp"
#include "seaload/core/files.hpp"
#include "seaload/response/sectional_loads.hpp"
#include "seaload/mesh/io.hpp"
#include "seaload/design/design_wave.hpp"
#include "seaload/design/contour_line.hpp"
#include "seaload/design/short_term.hpp"
#include "seaload/environment/contour.hpp"
#include "seaload/mesh/operations.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

namespace {

ShortTermDesignOptions short_term_options(const StudyContext& ctx) {
  const DesignSettings& d = *ctx.study.design;
  ShortTermDesignOptions o;
  o.duration_hours = d.duration_hours > 0 ? d.duration_hours : ctx.study.environment && ctx.study.environment->sea_state_hours > 0
                                                                   ? ctx.study.environment->sea_state_hours
                                                                   : 3.0;
  o.fractile = d.fractile;
  o.gravity = ctx.database->water.gravity;
  return o;
}

std::vector<ShortTermDesignRow> short_term_rows(StudyContext& ctx) {
  const DesignSettings& d = *ctx.study.design;
  const ShortTermDesignOptions o = short_term_options(ctx);
  std::vector<ShortTermDesignRow> rows;
  prepare_sea_state_motions(ctx);
  for (const SpectrumRequest& r : d.sea_states) {
    const SpectrumPtr sea = make_spectrum(r);
    std::vector<Real> ordinates;
    for (Real w : ctx.database->omega) ordinates.push_back(sea->density(w));
    for (const ShortTermDesignRow& row : short_term_design_rows(transfer_functions_in_sea_state(ctx, ordinates, d.responses), *sea,
                                                                 sea->description(), o))
      rows.push_back(row);
  }
  ctx.results["design"]["short_term_duration_hours"] = o.duration_hours;
  return rows;
}

std::string contributions_text(const std::vector<Contribution>& list, size_t top) {
  std::string out;
  for (size_t k = 0; k < list.size() && k < top; ++k)
    out += (out.empty() ? "" : "; ") + list[k].what + " " + format_number(100 * list[k].fraction, 3) + " %";
  return out;
}

nlohmann::json contributions_json(const std::vector<Contribution>& list) {
  nlohmann::json out = nlohmann::json::array();
  for (const Contribution& c : list) {
    nlohmann::json j = {{"what", c.what}, {"fraction", c.fraction}};
    for (const auto& [key, v] : {std::pair{"hs_m", c.hs}, {"period_s", c.period}, {"heading_deg", c.heading_deg}, {"speed_kn", c.speed_kn}})
      if (!std::isnan(v)) j[key] = v;
    out.push_back(j);
  }
  return out;
}

// The long-term design values of each response at the probability and return periods, with the
// shares of their exceedances by sea state, heading and speed; the values by (response, years).
std::map<std::pair<std::string, Real>, Real> long_term_part(StudyContext& ctx, const std::map<std::string, std::string>& units) {
  const DesignSettings& d = *ctx.study.design;
  std::vector<std::vector<LongTermCase>> cases = long_term_cases_of_responses(ctx, d.responses);
  nlohmann::json& results = ctx.results["design"]["long_term"];
  results = nlohmann::json::array();
  Table table{{{"response", ""}, {"level", ""}, {"probability per cycle", ""}, {"design value", ""}, {"dominant sea states", ""},
               {"headings", ""}, {"speeds", ""}},
              {}};
  std::map<std::pair<std::string, Real>, Real> by_return_period;
  for (size_t k = 0; k < d.responses.size(); ++k) {
    const LongTermStatistics st(std::move(cases[k]), ctx.sea_state_hours);
    std::vector<std::pair<std::string, Real>> levels = {{"probability " + format_number(d.probability, 3), d.probability}};
    for (Real years : d.return_periods_years) levels.push_back({format_number(years) + " years", 1 / st.cycles(years)});
    for (size_t l = 0; l < levels.size(); ++l) {
      const auto& [level, q] = levels[l];
      const Real x = st.value_at_probability(q);
      if (l > 0) by_return_period[{d.responses[k], d.return_periods_years[l - 1]}] = x;
      const auto sea_states = st.dominant_sea_states(x, 5), headings = st.by_heading(x), speeds = st.by_speed(x);
      const Contribution governing = st.by_heading_and_speed(x).front();
      nlohmann::json j = {{"response", d.responses[k]}, {"unit", units.at(d.responses[k])}, {"probability", q}, {"design_value", x},
                          {"dominant_sea_states", contributions_json(sea_states)}, {"headings", contributions_json(headings)},
                          {"speeds", contributions_json(speeds)},
                          {"governing", {{"heading_deg", governing.heading_deg}, {"speed_kn", governing.speed_kn}, {"share", governing.fraction}}}};
      if (l > 0) j["return_period_years"] = d.return_periods_years[l - 1];
      results.push_back(j);
      table.rows.push_back({d.responses[k], level, format_number(q, 3), Html{html_label(format_number(x, 4) + " " + units.at(d.responses[k]))},
                            contributions_text(sea_states, 3), contributions_text(headings, 3), contributions_text(speeds, 3)});
    }
  }
  write_file_atomically(ctx.report.file("design_long_term.csv"), [&](std::ostream& os) {
    os << "response,unit,return_period_years,probability_per_cycle,design_value,dominant_sea_state,dominant_sea_state_share\n" << std::setprecision(10);
    for (const auto& j : results)
      os << j["response"].get<std::string>() << "," << j["unit"].get<std::string>() << ","
         << (j.contains("return_period_years") ? j["return_period_years"].dump() : "") << "," << j["probability"] << ","
         << j["design_value"] << ",\"" << (j["dominant_sea_states"].empty() ? "" : j["dominant_sea_states"][0]["what"].get<std::string>())
         << "\"," << (j["dominant_sea_states"].empty() ? 0.0 : j["dominant_sea_states"][0]["fraction"].get<Real>()) << "\n";
  });
  ctx.page.heading("Design loads, long term");
  ctx.page.paragraph(HtmlText("Over the scatter diagram, every sea state's RAOs solved in it (the drag linearized there), the "
                              "headings and speeds weighted as the long-term statistics weigh them: the level exceeded with the "
                              "probability per response cycle, and for each return period Q = 1 / (cycles in the period); the shares "
                              "of the exceedances of the design value by sea state, heading and speed. Also ")
                     << html_link("design_long_term.csv", "design_long_term.csv") << ".");
  ctx.page.table(table);
  return by_return_period;
}

// The contour-line method at each return period beside the long-term values.
void contour_line_part(StudyContext& ctx, const std::map<std::string, std::string>& units,
                       const std::map<std::pair<std::string, Real>, Real>& long_term) {
  const DesignSettings& d = *ctx.study.design;
  const EnvironmentSettings& env = *ctx.study.environment;
  ShortTermDesignOptions o = short_term_options(ctx);
  const LongTermSetup setup = long_term_setup(ctx);
  prepare_sea_state_motions(ctx);
  nlohmann::json& results = ctx.results["design"]["contour_line"];
  results = nlohmann::json::array();
  Table table{{{"response", ""}, {"return period", "years"}, {"contour-line value", ""}, {"Hs", "m"}, {"T", "s"}, {"heading", "deg"},
               {"speed", "kn"}, {"long-term value", ""}, {"ratio", ""}},
              {}};
  for (Real years : d.return_periods_years) {
    const EnvironmentalContour contour = environmental_contour(*ctx.joint_model, years, ctx.sea_state_hours, env.contour_method, 180);
    const auto values = contour_line_values(contour.points, ctx.joint_model->period_kind, setup,
                                            [&](const WaveSpectrum& sea) { return transfer_functions_in_sea_state(ctx, sea, d.responses); }, o);
    for (const ContourLineValue& v : values) {
      const auto it = long_term.find({v.response, years});
      nlohmann::json j = {{"response", v.response}, {"unit", units.at(v.response)}, {"return_period_years", years}, {"value", v.value},
                          {"hs_m", v.hs}, {"period_s", v.period}, {"heading_deg", v.heading_deg}, {"speed_kn", v.speed_kn}};
      if (it != long_term.end()) j["ratio_to_long_term"] = v.value / it->second;
      results.push_back(j);
      table.rows.push_back({v.response, format_number(years), Html{html_label(format_number(v.value, 4) + " " + units.at(v.response))},
                            format_number(v.hs, 3), format_number(v.period, 3), format_number(v.heading_deg, 4), format_number(v.speed_kn, 3),
                            it == long_term.end() ? HtmlText("") : Html{html_label(format_number(it->second, 4) + " " + units.at(v.response))},
                            it == long_term.end() ? "" : format_number(v.value / it->second, 3)});
    }
  }
  ctx.page.heading("Design loads, contour-line method");
  ctx.page.paragraph("The largest " + format_number(o.fractile, 3) + "-fractile short-term extreme in " + format_number(o.duration_hours) +
                     " hours over the sea states of each return period's " + std::string(enum_name(env.contour_method)) +
                     " contour (180 points), the study's headings and speeds, each sea state's RAOs solved in it; beside the "
                     "long-term value of the same return period and their ratio. The contour-line value meets every sea state at "
                     "its worst heading and speed, the long-term value weighs the headings and speeds by their probabilities "
                     "(a ratio above 1), while the contour leaves out the other sea states' share of the exceedances (below 1).");
  ctx.page.table(table);
}

// Response polar plots: each response's statistic against heading from 0 to 180 deg (the
// encounter-frequency grid's transfer functions), a curve per sea state and speed, mirrored to
// the other side for a hull symmetric about its centreplane.
void polars_part(StudyContext& ctx, const std::map<std::string, std::string>& units) {
  const DesignSettings& d = *ctx.study.design;
  const HydroDatabase& db = *ctx.database;
  const ShortTermDesignOptions o = short_term_options(ctx);
  std::vector<Real> heading_deg, heading_rad;
  for (Real h = 0; h <= 180 + 1e-9; h += d.polar_heading_step_deg) heading_deg.push_back(std::min(h, 180.0)), heading_rad.push_back(std::min(h, 180.0) * pi / 180);
  if (heading_deg.back() < 180) heading_deg.push_back(180), heading_rad.push_back(pi);
  std::map<std::string, std::vector<Curve>> curves;
  std::map<std::string, std::string> plot_units;
  nlohmann::json& results = ctx.results["design"]["polars"];
  results = nlohmann::json::array();
  for (size_t v = 0; v < ctx.study.speeds_kn.size(); ++v) {
    const Real speed_kn = ctx.study.speeds_kn[v];
    SeaStateMotions in_sea(ctx.grid->motions(db.omega, heading_rad, speed_kn * metres_per_second_per_knot), *ctx.model);
    for (size_t k = 0; k < d.sea_states.size(); ++k) {
      const SpectrumPtr sea = make_spectrum(d.sea_states[k]);
      for (const TransferFunction& tf : transfer_functions_at_speed(ctx, in_sea, *sea, d.polars, heading_deg, speed_kn, "[design] polars")) {
        const std::string& name = tf.name();
        Curve c{sea->description() + ", " + format_number(speed_kn, 3) + " kn", heading_deg, std::vector<Real>(heading_deg.size(), 0.0),
                static_cast<int>(k), speed_line_style(v)};
        for (const ShortTermDesignRow& row : short_term_design_rows({tf}, *sea, sea->description(), o)) {
          const size_t h = static_cast<size_t>(std::find(heading_deg.begin(), heading_deg.end(), row.heading_deg) - heading_deg.begin());
          c.y[h] = statistic_of(row, d.polar_statistic);
        }
        results.push_back({{"response", name}, {"unit", units.count(name) ? units.at(name) : response_unit(ctx, name)},
                           {"sea_state", sea->description()}, {"speed_kn", speed_kn}, {"heading_deg", heading_deg}, {"value", c.y}});
        // Plotted in the response's plot unit (MN m rather than N m).
        const auto [plot_unit, scale] = response_plot_unit(ctx, name);
        for (Real& y : c.y) y *= scale;
        plot_units[name] = plot_unit;
        curves[name].push_back(c);
      }
    }
  }
  const bool mirror = mirrored_about_centreplane(ctx);
  const std::string statistic = statistic_name(d.polar_statistic, o.fractile);
  ctx.page.heading("Response polar plots");
  ctx.page.paragraph("The " + statistic + " of each response against heading (0 following seas, 180 head seas at the top, every " +
                     format_number(d.polar_heading_step_deg) + " deg; transfer functions from the encounter-frequency grid, the drag "
                     "linearized in each sea state), a curve per sea state and speed" +
                     (mirror ? ", mirrored to the port side (the hull and its mass are symmetric about the centreplane)." : "."));
  for (const std::string& name : d.polars) {
    const std::string file = "design_polar_" + name + ".png";
    plot_polar(curves[name], statistic + " of " + name, statistic + " (" + plot_units[name] + ")", mirror, ctx.report.file(file));
    ctx.page.figure(file, "polar plot of " + name);
  }
}

// A map's statistic at (Hs, T): the response's transfer functions in that sea state at the map's
// heading and speed (0 where it vanishes).
Real map_value(StudyContext& ctx, const DesignSettings::Map& map, const LongTermSetup& setup, const ShortTermDesignOptions& o, Real hs,
               Real period) {
  const SpectrumPtr sea = sea_state_spectrum(setup, hs, period, ctx.scatter->period_kind);
  for (const ShortTermDesignRow& row : short_term_design_rows(transfer_functions_in_sea_state(ctx, *sea, {map.response}), *sea, "", o))
    if (std::abs(row.heading_deg - map.heading_deg) < 1e-6 && std::abs(row.speed_kn - map.speed_kn) < 1e-6) return statistic_of(row, map.statistic);
  return 0;
}

// Hs-T maps: each map's statistic on a 24 x 24 grid over the scatter diagram's range, its counts
// and the environmental contours drawn over it, and the largest value over the populated cells.
void maps_part(StudyContext& ctx) {
  const DesignSettings& d = *ctx.study.design;
  const ScatterDiagram& sd = *ctx.scatter;
  const ShortTermDesignOptions o = short_term_options(ctx);
  const LongTermSetup setup = long_term_setup(ctx);
  prepare_sea_state_motions(ctx);
  const std::vector<Real> hs_edges = sd.hs_edges(), period_edges = sd.period_edges();
  nlohmann::json& results = ctx.results["design"]["maps"];
  results = nlohmann::json::array();
  ctx.page.heading("Hs–" + std::string(period_name(sd.period_kind)) + " maps");
  for (size_t k = 0; k < d.maps.size(); ++k) {
    const DesignSettings::Map& map = d.maps[k];
    if (std::find(ctx.study.speeds_kn.begin(), ctx.study.speeds_kn.end(), map.speed_kn) == ctx.study.speeds_kn.end())
      throw InputError("[[design.maps]] " + map.response + ": speed_kn " + format_number(map.speed_kn) + " is not one of the study's speeds");
    const auto& headings = ctx.database->wave_direction;
    if (std::none_of(headings.begin(), headings.end(), [&](Real h) { return std::abs(h * 180 / pi - map.heading_deg) < 1e-6; }))
      throw InputError("[[design.maps]] " + map.response + ": heading_deg " + format_number(map.heading_deg) + " is not one of the study's headings");
    MapPlot plot;
    const int n = 24;
    for (int j = 0; j < n; ++j) plot.period.push_back(period_edges.front() + (period_edges.back() - period_edges.front()) * j / (n - 1));
    for (int i = 0; i < n; ++i) plot.hs.push_back(std::max(0.25, hs_edges.front()) + (hs_edges.back() - std::max(0.25, hs_edges.front())) * i / (n - 1));
    plot.value.assign(n, std::vector<Real>(n, 0.0));
    std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic) collapse(2)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        try {
          plot.value[i][j] = map_value(ctx, map, setup, o, plot.hs[i], plot.period[j]);
        } catch (...) {
#pragma omp critical
          failure = std::current_exception();
        }
      }
    if (failure) std::rethrow_exception(failure);
    // The largest over the populated cells, at their mid-points.
    Real largest = 0, hs_at = 0, t_at = 0;
    for (int i = 0; i < sd.counts.rows(); ++i)
      for (int j = 0; j < sd.counts.cols(); ++j)
        if (sd.counts(i, j) > 0) {
          const Real v = map_value(ctx, map, setup, o, sd.hs[i], sd.period[j]);
          if (v > largest) largest = v, hs_at = sd.hs[i], t_at = sd.period[j];
        }
    const std::string unit = response_unit(ctx, map.response), statistic = statistic_name(map.statistic, o.fractile);
    const auto [plot_unit, scale] = response_plot_unit(ctx, map.response);
    for (auto& row : plot.value)
      for (Real& v : row) v *= scale;
    plot.value_label = statistic + " of " + map.response + " (" + plot_unit + ")";
    plot.scatter_hs_edges = hs_edges;
    plot.scatter_period_edges = period_edges;
    for (int i = 0; i < sd.counts.rows(); ++i) {
      plot.scatter_counts.emplace_back();
      for (int j = 0; j < sd.counts.cols(); ++j) plot.scatter_counts.back().push_back(sd.counts(i, j));
    }
    plot.overlays = ctx.contours;
    const std::string where = format_number(map.heading_deg, 4) + " deg, " + format_number(map.speed_kn, 3) + " kn";
    plot.labels = {statistic + " of " + map.response + " at " + where + " (counts: the scatter diagram)",
                   std::string(period_name(sd.period_kind)) + " (s)", "Hs (m)"};
    const std::string file = "design_map_" + std::to_string(k + 1) + "_" + map.response + ".png";
    plot_map(plot, ctx.report.file(file));
    results.push_back({{"response", map.response}, {"unit", unit}, {"statistic", statistic}, {"heading_deg", map.heading_deg},
                       {"speed_kn", map.speed_kn}, {"largest_over_populated_cells", largest}, {"hs_m", hs_at}, {"period_s", t_at},
                       {"plot", file}});
    ctx.page.paragraph("The " + statistic + " of " + map.response + " at " + where + " over the scatter diagram's range (" +
                       format_number(n * n) + " sea states, each one's RAOs solved in it), its counts and the environmental contours "
                       "over it; the largest over the populated cells " + format_number(largest, 4) + " " + unit + " at Hs " +
                       format_number(hs_at, 3) + " m, " + period_name(sd.period_kind) + " " + format_number(t_at, 3) + " s.");
    ctx.page.figure(file, "map of " + map.response);
  }
}

// Equivalent design waves (design/design_wave.hpp) of the long-term and contour-line design values
// at their governing heading and speed, from the study's RAOs there (the drag linearized as
// [viscous] says, as in the RAO tables); the responses in each wave with their phases relative to
// the design response's maximum; and for the waves of the largest return period the panel
// pressures at the instant of that maximum as a structural load case (CSV, VTK).
void design_waves_part(StudyContext& ctx, const std::map<std::string, std::string>& units) {
  const DesignSettings& d = *ctx.study.design;
  const HydroDatabase& db = *ctx.database;
  struct Wanted {
    std::string method, response;
    Real value, heading_deg, speed_kn, years;
  };
  std::vector<Wanted> wanted;
  const nlohmann::json& design = ctx.results["design"];
  for (const auto& j : design.value("long_term", nlohmann::json::array()))
    wanted.push_back({j.contains("return_period_years") ? "long term, " + format_number(j["return_period_years"].get<Real>()) + " years"
                                                        : "long term, probability " + format_number(j["probability"].get<Real>(), 3),
                      j["response"], j["design_value"], j["governing"]["heading_deg"], j["governing"]["speed_kn"],
                      j.value("return_period_years", 0.0)});
  for (const auto& j : design.value("contour_line", nlohmann::json::array()))
    wanted.push_back({"contour line, " + format_number(j["return_period_years"].get<Real>()) + " years", j["response"], j["value"], j["heading_deg"],
                      j["speed_kn"], j["return_period_years"]});
  if (wanted.empty()) return;
  const Real largest_years = d.return_periods_years.empty() ? 0 : *std::max_element(d.return_periods_years.begin(), d.return_periods_years.end());
  // The responses of every speed, evaluated once.
  std::map<size_t, std::vector<NamedResponse>> by_speed;
  auto responses_at = [&](size_t v) -> const std::vector<NamedResponse>& {
    auto it = by_speed.find(v);
    if (it == by_speed.end()) it = by_speed.emplace(v, ctx.responses->evaluate(ctx.motions_by_speed[v], d.responses)).first;
    return it->second;
  };
  Mesh full = expand_symmetry(*ctx.mesh);
  full.lid_faces.clear();
  nlohmann::json& results = ctx.results["design"]["design_waves"];
  results = nlohmann::json::array();
  Table table{{{"design value", ""}, {"response", ""}, {"value", ""}, {"heading", "deg"}, {"speed", "kn"}, {"period", "s"}, {"wavelength", "m"},
               {"amplitude", "m"}, {"H/λ", ""}, {"load case", ""}},
              {}};
  std::ostringstream responses_csv;
  responses_csv << "wave,response,unit,amplitude,phase_deg,value_at_maximum\n" << std::setprecision(10);
  for (size_t k = 0; k < wanted.size(); ++k) {
    const Wanted& w = wanted[k];
    const size_t v = static_cast<size_t>(std::find(ctx.study.speeds_kn.begin(), ctx.study.speeds_kn.end(), w.speed_kn) - ctx.study.speeds_kn.begin());
    const auto hit = std::find_if(db.wave_direction.begin(), db.wave_direction.end(), [&](Real b) { return std::abs(b * 180 / pi - w.heading_deg) < 1e-6; });
    if (v >= ctx.study.speeds_kn.size() || hit == db.wave_direction.end()) continue;  // not a solved condition (cannot happen)
    const size_t h = static_cast<size_t>(hit - db.wave_direction.begin());
    const std::vector<NamedResponse>& all = responses_at(v);
    const auto design_response = std::find_if(all.begin(), all.end(), [&](const NamedResponse& r) { return r.name == w.response; });
    std::vector<Real> amplitude;
    for (const Eigen::VectorXcd& x : design_response->value) amplitude.push_back(std::abs(x[static_cast<long>(h)]));
    const DesignWave wave = equivalent_design_wave(db.omega, amplitude, w.value, db.water.gravity, db.water.depth);
    const Complex at_maximum = std::polar(1.0, -std::arg(design_response->value[wave.frequency_index][static_cast<long>(h)]));
    const std::string id = "wave " + std::to_string(k + 1);
    nlohmann::json j = {{"wave", k + 1}, {"design_value", w.method}, {"response", w.response}, {"unit", units.at(w.response)}, {"value", w.value},
                        {"heading_deg", w.heading_deg}, {"speed_kn", w.speed_kn}, {"omega_rad_s", wave.omega}, {"period_s", wave.period_s},
                        {"wavelength_m", wave.wavelength_m}, {"amplitude_m", wave.amplitude_m}, {"steepness", wave.steepness},
                        {"breaks", wave.breaks}, {"responses", nlohmann::json::array()}};
    for (const NamedResponse& r : all) {
      if (!units.count(r.name)) continue;  // evaluated beside the design's responses (its cut's other components)
      const Complex x = wave.amplitude_m * r.value[wave.frequency_index][static_cast<long>(h)] * at_maximum;
      j["responses"].push_back({{"response", r.name}, {"amplitude", std::abs(x)}, {"phase_deg", std::arg(x) * 180 / pi}, {"value_at_maximum", x.real()}});
      responses_csv << k + 1 << "," << r.name << "," << units.at(r.name) << "," << std::abs(x) << "," << std::arg(x) * 180 / pi << ","
                    << x.real() << "\n";
    }
    // The load case, for the largest return period's values: at speed the scattered wave on the
    // panels from one panel solve at the wave's encounter frequency.
    std::string load_case;
    if (w.years == largest_years && largest_years > 0 && !db.panels.empty() && db.dofs.size() == 6) {
      if (w.speed_kn > 0 && !ctx.solver) ctx.solver = std::make_unique<BemSolver>(*ctx.mesh, bem_options(ctx.study), ctx.modes);
      const Eigen::VectorXcd p =
          wave.amplitude_m * at_maximum * panel_pressures(db, ctx.motions_by_speed[v], wave.frequency_index, h, ctx.solver.get());
      const std::string stem = "design_wave_" + std::to_string(k + 1) + "_" + w.response;
      const PanelPotentials& pp = db.panels;
      write_file_atomically(ctx.report.file(stem + "_pressure.csv"), [&](std::ostream& os) {
        os << "panel,x_m,y_m,z_m,nx,ny,nz,area_m2,pressure_amplitude_pa,pressure_phase_deg,pressure_at_maximum_pa\n" << std::setprecision(10);
        for (size_t i = 0; i < pp.area.size(); ++i)
          os << i + 1 << "," << pp.centroid[i].x() << "," << pp.centroid[i].y() << "," << pp.centroid[i].z() << "," << pp.normal[i].x() << ","
             << pp.normal[i].y() << "," << pp.normal[i].z() << "," << pp.area[i] << "," << std::abs(p[static_cast<long>(i)]) << ","
             << std::arg(p[static_cast<long>(i)]) * 180 / pi << "," << p[static_cast<long>(i)].real() << "\n";
      });
      // VTK cell data on the full wetted mesh: each face takes the database panel at its centroid.
      std::vector<Real> at_maximum_pa(full.faces.size()), amplitude_pa(full.faces.size());
      const Real tolerance = 1e-6 * (1 + bounding_box(full).max.norm());
      for (size_t i = 0; i < full.faces.size(); ++i) {
        const Vec3 c = panel_geometry(full, full.faces[i]).centroid;
        size_t best = 0;
        for (size_t q = 1; q < pp.centroid.size(); ++q)
          if ((pp.centroid[q] - c).squaredNorm() < (pp.centroid[best] - c).squaredNorm()) best = q;
        if ((pp.centroid[best] - c).norm() > tolerance) throw Error("design wave pressures: a mesh panel has no database panel at its centroid");
        at_maximum_pa[i] = p[static_cast<long>(best)].real();
        amplitude_pa[i] = std::abs(p[static_cast<long>(best)]);
      }
      write_file_atomically(ctx.report.file(stem + ".vtk"),
                            [&](std::ostream& os) { write_vtk(full, os, {{"pressure_at_maximum_pa", at_maximum_pa}, {"pressure_amplitude_pa", amplitude_pa}}); });
      j["pressure_csv"] = stem + "_pressure.csv";
      j["pressure_vtk"] = stem + ".vtk";
      load_case = stem;
    }
    results.push_back(j);
    HtmlText link = load_case.empty() ? HtmlText("")
                                      : HtmlText(html_link(load_case + "_pressure.csv", "CSV")) << ", " << html_link(load_case + ".vtk", "VTK");
    table.rows.push_back({w.method, w.response, Html{html_label(format_number(w.value, 4) + " " + units.at(w.response))}, format_number(w.heading_deg, 4),
                          format_number(w.speed_kn, 3), format_number(wave.period_s, 4), format_number(wave.wavelength_m, 4),
                          format_number(wave.amplitude_m, 4), format_number(wave.steepness, 3) + (wave.breaks ? " (breaks: above 1/7)" : ""), link});
  }
  write_file_atomically(ctx.report.file("design_waves.csv"), [&](std::ostream& os) {
    os << "wave,design_value,response,unit,value,heading_deg,speed_kn,omega_rad_s,period_s,wavelength_m,amplitude_m,steepness,breaks\n"
       << std::setprecision(10);
    for (const auto& j : results)
      os << j["wave"] << ",\"" << j["design_value"].get<std::string>() << "\"," << j["response"].get<std::string>() << ","
         << j["unit"].get<std::string>() << "," << j["value"] << "," << j["heading_deg"] << "," << j["speed_kn"] << "," << j["omega_rad_s"] << ","
         << j["period_s"] << "," << j["wavelength_m"] << "," << j["amplitude_m"] << "," << j["steepness"] << "," << (j["breaks"].get<bool>() ? 1 : 0) << "\n";
  });
  write_file_atomically(ctx.report.file("design_wave_responses.csv"), [&](std::ostream& os) { os << responses_csv.str(); });
  ctx.page.heading("Equivalent design waves", 3);
  ctx.page.paragraph(HtmlText("For each design value, the regular wave at its governing heading and speed (the long-term value's "
                              "largest share of exceedances, the contour-line value's own) at the frequency where the response's RAO "
                              "peaks there, its amplitude the design value over that RAO (the study's RAOs, the drag linearized as "
                              "[viscous] says); H/λ above 1/7 would break. The other responses in each wave, with their phases "
                              "relative to the design response's maximum, are in ")
                     << html_link("design_wave_responses.csv", "design_wave_responses.csv") << "; the waves in "
                     << html_link("design_waves.csv", "design_waves.csv")
                     << ". For the largest return period's waves, the panel pressures (incident, scattered, radiated "
                        "and the hydrostatic change as the hull moves; at speed −ρ(iω_e − U ∂/∂x) of the potentials, "
                        "∂/∂x fitted over each panel's neighbours) at the instant of the maximum are a structural load case: "
                        "with the hull's weight and inertia they integrate to the cut loads at rest; at speed the cut loads take "
                        "the −U∂/∂x part by Tuck's theorem (a slender-hull approximation), so there the two differ as far as the "
                        "hull is not slender.");
  ctx.page.table(table);
}

// The governing sea states of the design values on the scatter diagram: each response's dominant
// sea state of its long-term values (the cell with the largest share of the exceedances) and the
// contour-line method's sea states, a colour per response.
void governing_sea_states_part(StudyContext& ctx) {
  const DesignSettings& d = *ctx.study.design;
  ScatterPlot plot = scatter_plot(ctx, "Governing sea states of the design values (occurrences: the scatter diagram)");
  const nlohmann::json& results = ctx.results["design"];
  for (size_t k = 0; k < d.responses.size(); ++k) {
    const std::string& name = d.responses[k];
    Curve long_term{name + ", long term", {}, {}, static_cast<int>(k), 1, 4, 1.3};
    Curve contour{name + ", contour line", {}, {}, static_cast<int>(k), 1, 2, 1.3};
    for (const auto& j : results.value("long_term", nlohmann::json::array()))
      if (j["response"] == name && !j["dominant_sea_states"].empty()) {
        long_term.x.push_back(j["dominant_sea_states"][0]["period_s"]);
        long_term.y.push_back(j["dominant_sea_states"][0]["hs_m"]);
      }
    for (const auto& j : results.value("contour_line", nlohmann::json::array()))
      if (j["response"] == name) contour.x.push_back(j["period_s"]), contour.y.push_back(j["hs_m"]);
    for (Curve* c : {&long_term, &contour})
      if (!c->x.empty()) plot.overlays.push_back(*c);
  }
  plot.legend_beside = true;
  plot_scatter_diagram(plot, ctx.report.file("design_governing_sea_states.png"));
  ctx.page.heading("Governing sea states", 3);
  ctx.page.paragraph("Each response's dominant sea state of its long-term design values (circles: the scatter diagram's cell with the "
                     "largest share of the exceedances at each level) and the sea states of its contour-line values (crosses), over "
                     "the scatter diagram and the environmental contours.");
  ctx.page.figure("design_governing_sea_states.png", "governing sea states");
}

}  // namespace

bool mirrored_about_centreplane(const StudyContext& ctx) {
  const Vec3& cog = ctx.mass->centre_of_gravity;
  return (ctx.mesh->symmetry.about_y0 || detect_symmetry(*ctx.mesh).about_y0) && std::abs(cog.y()) < 1e-6 * (1 + cog.norm());
}

void run_design_stage(StudyContext& ctx) {
  const DesignSettings& d = *ctx.study.design;
  const std::vector<ShortTermDesignRow> rows = short_term_rows(ctx);
  const std::string p = format_number(d.fractile, 3);
  nlohmann::json& results = ctx.results["design"]["short_term"];
  results = nlohmann::json::array();
  Table table{{{"response", ""}, {"unit", ""}, {"sea state", ""}, {"heading", "deg"}, {"speed", "kn"}, {"RMS", ""}, {"significant", ""},
               {"Tz", "s"}, {"MPM", ""}, {p + "-fractile extreme", ""}},
              {}};
  std::map<std::string, std::string> units;  // each response's, found once
  for (const std::string& name : d.responses) units[name] = response_unit(ctx, name);
  for (const ShortTermDesignRow& r : rows) {
    const std::string& unit = units[r.response];
    const ShortTermStatistics& s = r.statistics;
    results.push_back({{"response", r.response}, {"unit", unit}, {"sea_state", r.sea_state}, {"heading_deg", r.heading_deg}, {"speed_kn", r.speed_kn},
                       {"rms", s.rms}, {"significant_amplitude", s.significant_amplitude}, {"tz_s", s.tz}, {"cycles", s.cycles},
                       {"most_probable_maximum", s.most_probable_maximum}, {"fractile_extreme", r.fractile_extreme}});
    table.rows.push_back({r.response, Html{html_label(unit)}, r.sea_state, format_number(r.heading_deg, 4), format_number(r.speed_kn, 4),
                          format_number(s.rms, 4), format_number(s.significant_amplitude, 4), format_number(s.tz, 4),
                          format_number(s.most_probable_maximum, 4), format_number(r.fractile_extreme, 4)});
  }
  write_file_atomically(ctx.report.file("design_short_term.csv"), [&](std::ostream& os) {
    os << "response,unit,sea_state,heading_deg,speed_kn,rms,significant_amplitude,tz_s,cycles,most_probable_maximum,fractile_extreme_p"
       << p << "\n" << std::setprecision(10);
    for (const auto& j : results)
      os << j["response"].get<std::string>() << "," << j["unit"].get<std::string>() << ",\"" << j["sea_state"].get<std::string>() << "\","
         << j["heading_deg"] << "," << j["speed_kn"] << "," << j["rms"] << "," << j["significant_amplitude"] << "," << j["tz_s"] << ","
         << j["cycles"] << "," << j["most_probable_maximum"] << "," << j["fractile_extreme"] << "\n";
  });
  ctx.page.heading("Design loads, short term");
  ctx.page.paragraph(HtmlText("In each sea state (its RAOs solved there, the drag linearized in it) over " +
                              format_number(ctx.results["design"]["short_term_duration_hours"].get<Real>()) +
                              " hours: RMS, significant amplitude 2√m0, zero-crossing period Tz = 2π√(m0/m2) in encounter frequency, "
                              "the most probable maximum √(2 m0 ln N) and the level the largest of the N = D/Tz maxima stays below with "
                              "probability " + p + "; values in the response's unit per sea state. Also ")
                     << html_link("design_short_term.csv", "design_short_term.csv") << ".");
  ctx.page.table(table);
  std::map<std::pair<std::string, Real>, Real> long_term;
  if (ctx.scatter) long_term = long_term_part(ctx, units);
  if (!d.return_periods_years.empty() && ctx.joint_model) contour_line_part(ctx, units, long_term);
  if (ctx.scatter) governing_sea_states_part(ctx);
  design_waves_part(ctx, units);
  if (!d.polars.empty()) polars_part(ctx, units);
  if (!d.maps.empty()) maps_part(ctx);
}

}  // namespace seaload::detail
