// The [responses] stage: motions from the hydrodynamic database and the mass model, the motions
// of points, relative motions and sectional loads at cuts, as RAO tables (the statistics'
// layout), plots against frequency and wavelength, and their peaks in summary.json.
#include <algorithm>
#include <cmath>
#include <memory>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"
#include "seaload/report/plot.hpp"
#include "seaload/response/forward_speed.hpp"
#include "seaload/response/sectional_loads.hpp"
#include "seaload/response/sea_state.hpp"
#include "seaload/response/stress.hpp"
#include "seaload/environment/scatter.hpp"
#include "seaload/stats/long_term.hpp"
#include "seaload/stats/transfer_function.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

namespace {

// A response per metre of wave amplitude, value[f](h), with its SI unit and the unit it is plotted in.
struct NamedResponse {
  std::string name, unit, plot_unit;
  Real plot_scale = 1;  // plotted value = plot_scale x SI value
  std::vector<Eigen::VectorXcd> value;  // [frequency](direction)
};

// A response at every speed it was computed for.
struct ResponseOverSpeeds {
  NamedResponse first;                          // name and units (and the values at speeds_kn[0])
  std::vector<Real> speeds_kn;
  std::vector<std::vector<Eigen::VectorXcd>> value;  // [speed][frequency](direction)
};

const char* const component_names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

std::vector<NamedResponse> motion_responses(const MotionRaos& m) {
  std::vector<NamedResponse> out;
  for (size_t k = 0; k < m.dofs.size(); ++k) {
    const bool rotation = k >= 3 && k < 6;
    NamedResponse r{m.dofs[k], rotation ? "rad/m" : "m/m", rotation ? "deg/m" : "m/m", rotation ? 180 / pi : 1.0, {}};
    for (const auto& xi : m.motion) r.value.push_back(xi.col(k));
    out.push_back(r);
  }
  return out;
}

// (i omega_e)^order per wave direction: the factor of a time derivative of that order.
Eigen::VectorXcd time_derivative(const MotionRaos& m, size_t f, int order) {
  Eigen::VectorXcd d(m.wave_direction.size());
  for (size_t h = 0; h < m.wave_direction.size(); ++h) d[h] = std::pow(Complex(0, encounter_frequency(m, f, h)), order);
  return d;
}

// The values of every generalised mode of the motions, in their order, from a by-name list.
template <class Value>
std::vector<Value> per_mode(const std::vector<std::pair<std::string, Value>>& values, const MotionRaos& m, const std::string& where) {
  std::vector<Value> out;
  for (size_t k = 6; k < m.dofs.size(); ++k) {
    auto it = std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.first == m.dofs[k]; });
    if (it == values.end()) throw InputError(where + " gives no values for generalised mode '" + m.dofs[k] + "'");
    out.push_back(it->second);
  }
  for (const auto& [name, v] : values)
    if (std::find(m.dofs.begin() + 6, m.dofs.end(), name) == m.dofs.end())
      throw InputError(where + " gives values for '" + name + "', which is not one of the study's generalised modes");
  return out;
}

std::vector<NamedResponse> point_responses(const MotionRaos& m, const ResponsePoint& p, Real g, Real depth) {
  std::vector<NamedResponse> out;
  // A flexible body's points move with its modes too.
  const std::vector<Vec3> modal = per_mode(p.modal_displacement, m, "[[responses.points]] '" + p.name + "'");
  const char* axes[3] = {"x", "y", "z"};
  for (const std::string& q : p.quantities) {
    if (q == "relative_motion" || q == "relative_velocity") {
      const bool velocity = q == "relative_velocity";
      NamedResponse r{p.name + "_" + q, velocity ? "m/s/m" : "m/m", velocity ? "m/s/m" : "m/m", 1.0, {}};
      for (size_t f = 0; f < m.omega.size(); ++f)
        r.value.push_back(relative_vertical_motion(m, f, p.position, g, depth, modal).cwiseProduct(time_derivative(m, f, velocity ? 1 : 0)));
      out.push_back(r);
      continue;
    }
    // motion u, velocity i omega u, acceleration -omega^2 u.
    const int order = q == "motion" ? 0 : q == "velocity" ? 1 : 2;
    const char* units[3] = {"m/m", "m/s/m", "m/s2/m"};
    const char* plot_units[3] = {"m/m", "m/s/m", "m/s#u2#d/m"};
    for (int a = 0; a < 3; ++a) {
      NamedResponse r{p.name + "_" + q + "_" + axes[a], units[order], plot_units[order], 1.0, {}};
      for (size_t f = 0; f < m.omega.size(); ++f)
        r.value.push_back(point_displacement(m, f, p.position, modal).col(a).cwiseProduct(time_derivative(m, f, order)));
      out.push_back(r);
    }
  }
  return out;
}

// Per frequency, directions x 6: from the modal summation of the given values.
std::vector<Eigen::MatrixXcd> modal_rao(const MotionRaos& m, const std::vector<Vec6>& values, const std::string& what) {
  std::vector<Eigen::MatrixXcd> out;
  for (size_t f = 0; f < m.omega.size(); ++f) {
    const std::vector<StressVector> sum = modal_summation(m, f, values, what);
    Eigen::MatrixXcd rows(sum.size(), 6);
    for (size_t h = 0; h < sum.size(); ++h) rows.row(h) = sum[h].transpose();
    out.push_back(rows);
  }
  return out;
}

// `prepared`: the cut's pressure-integration loads for the motions' cases (rigid bodies only).
std::vector<NamedResponse> cut_responses(const MotionRaos& m, const CutRequest& cut, const CutLoads* prepared) {
  // A flexible body's loads by modal summation (the rigid-body Newton of a part misses the elastic
  // inertia); a rigid one's by pressure integration over the part.
  const std::string what = "[[responses.cuts]] '" + cut.cut.name + "'";
  const std::vector<Eigen::MatrixXcd> loads = prepared ? prepared->loads(m) : modal_rao(m, per_mode(cut.modal_loads, m, what), what);
  std::vector<NamedResponse> out;
  for (int c = 0; c < 6; ++c) {
    if (std::find(cut.components.begin(), cut.components.end(), component_names[c]) == cut.components.end()) continue;
    const bool moment = c >= 3;
    NamedResponse r{cut.cut.name + "_" + component_names[c], moment ? "N m/m" : "N/m", moment ? "MN m/m" : "MN/m", 1e-6, {}};
    for (const auto& l : loads) r.value.push_back(l.col(c));
    out.push_back(r);
  }
  return out;
}

const char* const stress_names[6] = {"sxx", "syy", "szz", "txy", "tyz", "tzx"};

std::vector<NamedResponse> stress_responses(const MotionRaos& m, const StressRequest& point) {
  const std::string what = "[[responses.stresses]] '" + point.name + "'";
  const std::vector<Eigen::MatrixXcd> sigma = modal_rao(m, per_mode(point.modal_stress, m, what), what);
  std::vector<NamedResponse> out;
  for (int c = 0; c < 6; ++c) {
    NamedResponse r{point.name + "_" + stress_names[c], "Pa/m", "MPa/m", 1e-6, {}};
    for (const auto& s : sigma) r.value.push_back(s.col(c));
    out.push_back(r);
  }
  return out;
}

// RMS von Mises stress in the point's sea state per wave direction: sqrt(tr(Q Sigma)) with the
// components' covariance over the wave frequencies (trapezoidal weights S(omega0) d omega0).
std::vector<Real> von_mises_rms_by_direction(const MotionRaos& m, const StressRequest& point) {
  const SpectrumPtr sea = requested_spectrum(*point.sea_state);
  const std::string what = "[[responses.stresses]] '" + point.name + "'";
  const std::vector<Vec6> values = per_mode(point.modal_stress, m, what);
  std::vector<Real> weight = trapezoidal_weights(m.omega);
  for (size_t f = 0; f < weight.size(); ++f) weight[f] *= sea->density(m.omega[f]);
  std::vector<std::vector<StressVector>> by_frequency;
  for (size_t f = 0; f < m.omega.size(); ++f) by_frequency.push_back(modal_summation(m, f, values, what));
  std::vector<Real> out;
  for (size_t h = 0; h < m.wave_direction.size(); ++h) {
    std::vector<StressVector> rao;
    for (const auto& s : by_frequency) rao.push_back(s[h]);
    out.push_back(von_mises_rms(rao, weight));
  }
  return out;
}

std::string heading_label(Real deg) { return "heading " + format_number(deg, 4) + " deg"; }

// Long-term design values of the study's own responses ([statistics] responses) with their RAOs
// solved in each sea state of the scatter diagram: the drag linearized there (SeaStateMotions,
// cached per sea state), each sea state's share of the cases that of its cell.
std::string long_term_per_sea_state(const Study& st, const std::vector<MotionRaos>& motions_by_speed, const MotionModel& model,
                                    const std::vector<Real>& heading_deg,
                                    const std::function<std::vector<NamedResponse>(const MotionRaos&, const std::vector<std::string>&)>& responses_of,
                                    ReportDirectory& report, nlohmann::json& results) {
  const StatisticsSettings& s = *st.statistics;
  const ScatterDiagram sd = read_scatter_diagram(st.environment->scatter);
  const Real hours = st.environment->sea_state_hours > 0 ? st.environment->sea_state_hours : sd.duration_hours;
  LongTermSetup setup = long_term_setup(st);  // the headings filled from the first transfer function when not given
  setup.speeds = speed_probabilities(st, st.speeds_kn);
  const std::vector<Real>& omega = motions_by_speed.front().omega;
  std::vector<SeaStateMotions> seas;
  for (const MotionRaos& m : motions_by_speed) seas.emplace_back(m, model);
  // The transfer functions take their headings increasing.
  std::vector<size_t> order(heading_deg.size());
  for (size_t h = 0; h < order.size(); ++h) order[h] = h;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return heading_deg[a] < heading_deg[b]; });
  std::vector<Real> sorted_headings;
  for (size_t h : order) sorted_headings.push_back(heading_deg[h]);
  std::vector<std::vector<LongTermCase>> cases(s.responses.size());
  std::vector<std::string> units(s.responses.size());
  for (int i = 0; i < sd.counts.rows(); ++i)
    for (int j = 0; j < sd.counts.cols(); ++j) {
      if (sd.counts(i, j) <= 0) continue;
      // The cell's spectrum, as the long-term cases evaluate it, at the wave frequencies.
      const SpectrumPtr sea = sea_state_spectrum(setup, sd.hs[i], sd.period[j], sd.period_kind);
      std::vector<Real> ordinates;
      for (Real w : omega) ordinates.push_back(sea->density(w));
      // Every asked-for response over the speeds in this sea state.
      std::vector<TransferFunction::Grid> amplitude(s.responses.size(), TransferFunction::Grid(seas.size())),
          phase(s.responses.size(), TransferFunction::Grid(seas.size()));
      for (size_t v = 0; v < seas.size(); ++v) {
        const std::vector<NamedResponse> all = responses_of(seas[v].in_sea_state(ordinates), s.responses);
        for (size_t k = 0; k < s.responses.size(); ++k) {
          auto it = std::find_if(all.begin(), all.end(), [&](const NamedResponse& n) { return n.name == s.responses[k]; });
          if (it == all.end()) throw InputError("[statistics] responses: the study has no response '" + s.responses[k] + "' (its RAO tables are named as in raos/)");
          // The response's own unit: its RAO's per metre of wave amplitude dropped.
          units[k] = it->unit.size() > 2 && it->unit.compare(it->unit.size() - 2, 2, "/m") == 0 ? it->unit.substr(0, it->unit.size() - 2) : it->unit;
          for (size_t h : order) {
            std::vector<Real> a, p;
            for (const Eigen::VectorXcd& x : it->value) {
              a.push_back(std::abs(x[h]));
              p.push_back(std::arg(x[h]) * 180 / pi);
            }
            amplitude[k][v].push_back(a);
            phase[k][v].push_back(p);
          }
        }
      }
      // This cell alone, then weighted by its probability.
      ScatterDiagram cell = sd;
      cell.hs = {sd.hs[i]};
      cell.period = {sd.period[j]};
      cell.counts = Eigen::MatrixXd::Ones(1, 1);
      for (size_t k = 0; k < s.responses.size(); ++k) {
        const TransferFunction tf(s.responses[k], omega, sorted_headings, st.speeds_kn, amplitude[k], phase[k]);
        if (setup.headings.empty()) setup.headings = uniform_headings(tf);
        for (LongTermCase c : long_term_cases(tf, cell, setup)) {
          c.probability *= sd.probability(i, j);
          cases[k].push_back(c);
        }
      }
    }
  std::vector<std::vector<std::string>> rows;
  results = nlohmann::json::array();
  for (size_t k = 0; k < s.responses.size(); ++k) {
    const LongTermStatistics lt(cases[k], hours);
    const Real q = s.probability ? *s.probability : 1 / lt.cycles(*s.return_period_years);
    const Real x = lt.value_at_probability(q);
    rows.push_back({s.responses[k], format_number(x, 5), units[k], format_number(q, 3)});
    results.push_back({{"response", s.responses[k]}, {"design_value", x}, {"unit", units[k]}, {"probability", q}});
  }
  int solved = 0;
  for (const SeaStateMotions& m : seas) solved += m.solves();
  write_file_atomically(report.file("longterm_per_sea_state.csv"), [&](std::ostream& os) {
    os << "response,design_value,probability_per_cycle\n" << std::setprecision(10);
    for (const auto& j : results) os << j["response"].get<std::string>() << "," << j["design_value"] << "," << j["probability"] << "\n";
  });
  return "<h2>Long-term statistics, RAOs per sea state</h2>\n<p>Design values of the study's own responses over the scatter "
         "diagram with the drag linearized in each sea state (" + format_number(solved) + " sea states solved over " +
         format_number(seas.size()) + " speed(s)), per cycle; <a href=\"longterm_per_sea_state.csv\">longterm_per_sea_state.csv</a>.</p>\n" +
         html_table({"response", "design value", "unit", "probability per cycle"}, rows);
}

}  // namespace

StageOutput run_response_stage(const Study& st, const Mesh& mesh, const HydroDatabase& db, const RunSummary& summary,
                               ReportDirectory& report) {
  const ResponsesSettings& rs = *st.responses;
  if (db.dofs.size() < 6) throw InputError("[responses] need the six rigid-body modes in the database; it has " + std::to_string(db.dofs.size()));
  const size_t flexible = db.dofs.size() - 6;
  if (flexible > 0 && (!st.modes || st.modes->structure.size() != flexible))
    throw InputError("[responses] with the database's " + std::to_string(flexible) +
                     " generalised mode(s) need their structural mass and stiffness: [modes] with the same modes");
  const MassProperties mass = resolve_mass(*st.vessel->mass, *summary.hydrostatics);
  MotionModel model;
  model.mass = Eigen::MatrixXd::Zero(db.dofs.size(), db.dofs.size());
  model.mass.topLeftCorner<6, 6>() = rigid_body_mass_matrix(mass, db.rotation_center);
  // The restoring the pressure integration assumes (so the sectional loads balance); for a database
  // read from a file, the hydrostatics of the vessel's mesh about the database's reference point.
  if (db.panels.empty()) {
    if (!rs.cuts.empty()) throw InputError("[[responses.cuts]] need the panel pressures of a database seaload solved; " + st.hydrodynamics->database.string() + " has none");
    if (st.viscous) throw InputError("[viscous] needs the panels of a database seaload solved; " + st.hydrodynamics->database.string() + " has none");
    if (st.speeds_kn.back() > 0) throw InputError("[speeds] above 0 need the panel solver (forward speed solves at the encounter frequencies): remove 'database' from [hydrodynamics]");
    HydrostaticsOptions ho = st.hydrostatics;
    ho.reference_point = db.rotation_center;
    model.stiffness = Eigen::MatrixXd::Zero(db.dofs.size(), db.dofs.size());
    model.stiffness.topLeftCorner<6, 6>() = compute_stability(compute_hydrostatics(mesh, ho), mass).restoring;
  } else {
    model.stiffness = panel_restoring_matrix(db, mass);
  }
  model.damping = Eigen::MatrixXd::Zero(db.dofs.size(), db.dofs.size());
  if (flexible > 0) {
    // Structural generalised mass, stiffness and damping, and Newman's generalised restoring.
    ModeShapesAtPanels shapes;
    for (const GeneralizedMode& m : study_modes(st)) shapes.displacement.push_back(displacement_at_panels(m, db.panels.centroid));
    model.stiffness += generalized_restoring(db.panels, shapes, db.rotation_center, db.water_density, db.gravity);
    for (size_t k = 0; k < flexible; ++k) {
      const StructuralMode& sm = st.modes->structure[k];
      if (sm.name != db.dofs[6 + k]) throw InputError("[modes]: mode " + std::to_string(k + 1) + " is '" + sm.name + "', the database's '" + db.dofs[6 + k] + "'");
      model.mass(6 + k, 6 + k) += sm.mass;
      model.stiffness(6 + k, 6 + k) += sm.stiffness;
      model.damping(6 + k, 6 + k) += sm.damping;
    }
  }
  if (rs.external_stiffness.size()) model.stiffness.topLeftCorner<6, 6>() += rs.external_stiffness;
  if (rs.external_damping.size()) model.damping.topLeftCorner<6, 6>() += rs.external_damping;
  // Wavelengths and the vessel's length (the wetted surface's extent in x) for lambda / L.
  Real xmin = 1e300, xmax = -1e300;
  for (const Vec3& v : mesh.vertices) xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x());
  const Real length = xmax - xmin;
  StageOutput out;
  nlohmann::json& r = out.results["responses"];
  if (st.viscous) {
    const ViscousSettings& vs = *st.viscous;
    const Real strip = vs.strip_length > 0 ? vs.strip_length : length / 20;
    for (const DragComponent& c : vs.components)
      for (const DragStrip& s : drag_strips(db.panels, c, strip)) model.drag.push_back(s);
    model.linearization.kind = vs.linearization;
    model.linearization.wave_amplitude = vs.wave_amplitude;
    if (vs.linearization == DragLinearization::Kind::sea_state) {
      const SpectrumPtr sea = requested_spectrum(vs.sea_state);
      for (Real w : db.omega) model.linearization.spectrum.push_back(sea->density(w));
    }
    r["drag_strips"] = model.drag.size();
  }
  model.fins = st.fins;
  for (int k : {2, 3, 4}) {
    try {
      const Real wn = natural_frequency(db, model, k);
      r["natural_period_s"][db.dofs[k]] = 2 * pi / wn;
    } catch (const NumericalError& e) {
      r["natural_period_s"][db.dofs[k]] = e.what();
    }
  }
  if (rs.roll_damping_fraction > 0) {
    Real critical = 0;
    try {
      critical = critical_damping(db, model, 3);
    } catch (const NumericalError& e) {
      throw InputError(std::string("[responses] roll_damping_fraction: ") + e.what() + "; widen the [hydrodynamics] frequencies");
    }
    model.damping(3, 3) += rs.roll_damping_fraction * critical;
    r["added_roll_damping"] = model.damping(3, 3);
  }
  // Zero speed from the database (sectional loads need its panel pressures); other speeds by
  // solving at their encounter frequencies.
  std::vector<ResponseOverSpeeds> responses;
  auto add = [&](std::vector<NamedResponse> list, Real speed_kn) {
    for (NamedResponse& x : list) {
      auto it = std::find_if(responses.begin(), responses.end(), [&](const ResponseOverSpeeds& o) { return o.first.name == x.name; });
      if (it == responses.end()) it = responses.insert(responses.end(), {x, {}, {}});
      it->speeds_kn.push_back(speed_kn);
      it->value.push_back(std::move(x.value));
    }
  };
  // The cuts' part hydrodynamics, prepared once per set of solved cases (a speed) and cut.
  std::map<std::pair<const void*, size_t>, CutLoads> prepared_cuts;
  auto cut_loads = [&](const MotionRaos& motions, size_t k) -> const CutLoads* {
    if (motions.dofs.size() > 6) return nullptr;
    const auto key = std::make_pair(static_cast<const void*>(motions.solved.get()), k);
    auto it = prepared_cuts.find(key);
    if (it == prepared_cuts.end()) it = prepared_cuts.emplace(key, CutLoads(db, motions, model, st.vessel->mass->items, rs.cuts[k].cut)).first;
    return &it->second;
  };
  // The responses the study asks for, from the motions at one speed: all of them, or those of the
  // points, cuts and stresses some of `wanted` belong to (NAME_...).
  auto responses_of = [&](const MotionRaos& motions, const std::vector<std::string>& wanted) {
    auto asked = [&](const std::string& name) {
      return wanted.empty() || std::any_of(wanted.begin(), wanted.end(), [&](const std::string& w) { return w.rfind(name + "_", 0) == 0; });
    };
    std::vector<NamedResponse> list = motion_responses(motions);
    auto append = [&](std::vector<NamedResponse> more) { list.insert(list.end(), more.begin(), more.end()); };
    for (const ResponsePoint& p : rs.points)
      if (asked(p.name)) append(point_responses(motions, p, db.gravity, db.water_depth));
    for (size_t k = 0; k < rs.cuts.size(); ++k)
      if (asked(rs.cuts[k].cut.name)) append(cut_responses(motions, rs.cuts[k], cut_loads(motions, k)));
    for (const StressRequest& p : rs.stresses)
      if (asked(p.name)) append(stress_responses(motions, p));
    return list;
  };
  std::unique_ptr<BemSolver> solver;
  std::vector<std::vector<std::string>> von_mises_rows;
  std::vector<MotionRaos> motions_by_speed;
  for (Real speed_kn : st.speeds_kn) {
    MotionRaos motions;
    if (speed_kn == 0) {
      motions = solve_motions(db, model);
    } else {
      if (!solver) solver = std::make_unique<BemSolver>(mesh, bem_options(st), study_modes(st));
      motions = solve_motions_at_speed(*solver, db.omega, db.wave_direction, speed_kn * metres_per_second_per_knot, model);
    }
    r["drag_iterations"][format_number(speed_kn, 4) + " kn"] = motions.drag_iterations;
    add(responses_of(motions, {}), speed_kn);
    for (const StressRequest& p : rs.stresses) {
      if (!p.sea_state) continue;
      const std::vector<Real> rms = von_mises_rms_by_direction(motions, p);
      for (size_t h = 0; h < rms.size(); ++h) {
        r["von_mises_rms"][p.name].push_back({{"speed_kn", speed_kn}, {"heading_deg", db.wave_direction[h] * 180 / pi}, {"rms_pa", rms[h]}});
        von_mises_rows.push_back({p.name, requested_spectrum(*p.sea_state)->description(), format_number(speed_kn, 4),
                                  format_number(db.wave_direction[h] * 180 / pi, 4), format_number(1e-6 * rms[h], 4)});
      }
    }
    motions_by_speed.push_back(std::move(motions));
  }
  std::vector<Real> heading_deg;
  for (Real b : db.wave_direction) heading_deg.push_back(b * 180 / pi);
  const std::string per_sea_state_html =
      st.statistics && !st.statistics->responses.empty()
          ? long_term_per_sea_state(st, motions_by_speed, model, heading_deg, responses_of, report, r["long_term_per_sea_state"])
          : "";

  std::vector<Real> lambda_over_l;
  for (Real w : db.omega) lambda_over_l.push_back(2 * pi / wavenumber(w, db.gravity, db.water_depth) / length);
  const Real max_lambda_over_l = 10;

  std::ostringstream html;
  html << "<h2>Responses</h2>\n<p>Transfer functions per metre of wave amplitude against the wave frequency &omega;<sub>0</sub>, "
          "phases relative to the incident wave at the origin (time factor e<sup>+i&omega;<sub>e</sub>t</sup> at the encounter "
          "frequency; a response lags the wave by -phase). Forward speed by the encounter-frequency method (zero-speed Green "
          "function at &omega;<sub>e</sub>, m-terms and Tuck's theorem, for the whole body and for each cut's part alike). Motions about "
       << html_escape(st.settings["hydrostatics"]["reference_point"].dump()) << " m, sectional loads in body axes on the part "
          "the cut's normal points to. Wavelength &lambda; against the vessel's length L = "
       << format_number(length, 4) << " m. Each table is in the statistics' RAO layout; all of them, complex, in "
          "<a href=\"raos/raos.nc\">raos/raos.nc</a>.</p>\n";
  std::filesystem::create_directories(report.file("raos"));
  std::vector<std::vector<std::string>> rows;
  for (const ResponseOverSpeeds& over : responses) {
    const NamedResponse& resp = over.first;
    TransferFunction::Grid amplitude(over.speeds_kn.size()), phase(over.speeds_kn.size());
    std::vector<Curve> by_omega, by_lambda, phase_omega, phase_lambda;
    nlohmann::json peaks = nlohmann::json::array();
    for (size_t s = 0; s < over.speeds_kn.size(); ++s)
      for (size_t h = 0; h < heading_deg.size(); ++h) {
        std::vector<Real> a, p, plotted;
        for (size_t f = 0; f < db.omega.size(); ++f) {
          a.push_back(std::abs(over.value[s][f][h]));
          p.push_back(std::arg(over.value[s][f][h]) * 180 / pi);
          plotted.push_back(resp.plot_scale * a.back());
        }
        const size_t peak = std::max_element(a.begin(), a.end()) - a.begin();
        peaks.push_back({{"speed_kn", over.speeds_kn[s]}, {"heading_deg", heading_deg[h]}, {"amplitude", a[peak]}, {"omega", db.omega[peak]},
                         {"lambda_over_L", lambda_over_l[peak]}});
        amplitude[s].push_back(a);
        phase[s].push_back(p);
        const std::string label = heading_label(heading_deg[h]) + ", " + format_number(over.speeds_kn[s], 4) + " kn";
        by_omega.push_back({label, db.omega, plotted});
        phase_omega.push_back({label, db.omega, p});
        // Against lambda / L up to 10 (the long-wave end, where responses only follow the wave, is left out).
        Curve amplitude_lambda{label, {}, {}}, phase_l{label, {}, {}};
        for (size_t f = 0; f < db.omega.size(); ++f)
          if (lambda_over_l[f] <= max_lambda_over_l) {
            amplitude_lambda.x.push_back(lambda_over_l[f]);
            amplitude_lambda.y.push_back(plotted[f]);
            phase_l.x.push_back(lambda_over_l[f]);
            phase_l.y.push_back(p[f]);
          }
        by_lambda.push_back(amplitude_lambda);
        phase_lambda.push_back(phase_l);
      }
    const std::string csv = "raos/" + resp.name + ".csv", png = "raos/" + resp.name + ".png";
    write_transfer_function(report.file(csv), TransferFunction(resp.name, db.omega, heading_deg, over.speeds_kn, amplitude, phase));
    const std::string title = st.vessel->name + ": " + resp.name;
    const std::string y_label = "amplitude (" + resp.plot_unit + ")";
    plot_amplitude_and_phase({{"wave frequency omega (rad/s)", by_omega, phase_omega},
                              {"wavelength / vessel length lambda/L (-)", by_lambda, phase_lambda}},
                             title, y_label, report.file(png));
    r["raos"][resp.name] = {{"unit", resp.unit}, {"file", csv}, {"peaks", peaks}};
    std::string peak_text;
    for (const auto& pk : peaks)
      peak_text += (peak_text.empty() ? "" : "; ") + format_number(resp.plot_scale * pk["amplitude"].get<Real>(), 4) + " at " +
                   format_number(pk["lambda_over_L"].get<Real>(), 3) + " (" + format_number(pk["heading_deg"].get<Real>(), 4) + "&deg;, " +
                   format_number(pk["speed_kn"].get<Real>(), 4) + " kn)";
    rows.push_back({resp.name, resp.plot_unit, peak_text, "<a href=\"" + csv + "\">" + csv + "</a>",
                    "<a href=\"" + png + "\">plot</a>"});
  }
  std::vector<RaoSeries> series;
  for (const ResponseOverSpeeds& over : responses) series.push_back({over.first.name, over.first.unit, over.speeds_kn, over.value});
  write_rao_netcdf(report.file("raos/raos.nc"), db.omega, heading_deg, st.speeds_kn, series);
  // Cells with links are HTML already: build the table here rather than escape them.
  html << "<table><tr><th>response</th><th>unit</th><th>peak amplitude at &lambda;/L (heading)</th><th>table</th><th>plots</th></tr>\n";
  for (const auto& row : rows)
    html << "<tr><td>" << html_escape(row[0]) << "</td><td>" << html_escape(row[1]) << "</td><td>" << row[2] << "</td><td>" << row[3]
         << "</td><td>" << row[4] << "</td></tr>\n";
  html << "</table>\n";
  if (!von_mises_rows.empty())
    html << "<h3>Von Mises stress</h3>\n<p>RMS von Mises stress in each stress point's sea state, sqrt(tr(Q &Sigma;)) from the "
            "covariance &Sigma; of the six stress components over the wave spectrum (Segalman et al. 2000), not the RAO of an "
            "equivalent stress.</p>\n"
         << html_table({"point", "sea state", "speed (kn)", "heading (deg)", "RMS von Mises (MPa)"}, von_mises_rows);
  for (const char* dof : {"heave", "pitch", "roll"})
    html << "<img src=\"raos/" << dof << ".png\" alt=\"" << dof << " RAO\">\n";
  for (const CutRequest& c : rs.cuts)
    for (const std::string& comp : c.components)
      if (comp == "Mx") html << "<img src=\"raos/" << c.cut.name << "_Mx.png\" alt=\"" << c.cut.name << " Mx RAO\">\n";
  out.html = html.str() + per_sea_state_html;
  return out;
}

}  // namespace seaload::detail
