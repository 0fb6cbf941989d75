// The wave-environment stage of a study (spectra, scatter diagram, joint model, contours) and the
// long-term statistics of the study's RAO tables over that environment.
#include <cmath>
#include <fstream>
#include <iomanip>

#include "seaload/core/errors.hpp"
#include "seaload/report/plot.hpp"
#include "study/stages.hpp"

namespace fs = std::filesystem;

namespace seaload::detail {

SpectrumPtr requested_spectrum(const SpectrumRequest& r) {
  if (r.type == "issc") return issc_spectrum(r.hs, r.period, r.period_kind);
  if (r.type == "pierson-moskowitz") return pierson_moskowitz_spectrum(r.hs, r.period);
  if (r.type == "jonswap") return jonswap_spectrum(r.hs, r.period, r.period_kind, r.gamma);
  return torsethaugen_spectrum(r.hs, r.period);
}

LongTermSetup long_term_setup(const Study& st) {
  const EnvironmentSettings& env = *st.environment;
  LongTermSetup setup;
  setup.spectrum = env.spectrum;
  setup.jonswap_gamma = env.gamma;
  if (env.spreading) setup.spreading = discretise(*env.spreading, env.spreading_directions);
  if (!st.statistics->headings_file.empty()) setup.headings = read_weighted_values(st.statistics->headings_file, "heading_deg,probability");
  return setup;
}

std::vector<WeightedValue> speed_probabilities(const Study& st, const std::vector<Real>& speeds_kn) {
  if (!st.statistics->speeds_file.empty()) return read_weighted_values(st.statistics->speeds_file, "speed_kn,probability");
  std::vector<WeightedValue> out;
  for (Real v : speeds_kn) out.push_back({v, 1.0 / speeds_kn.size()});
  return out;
}

namespace {

void spectra_part(const EnvironmentSettings& env, ReportDirectory& report, StageOutput& out) {
  std::vector<Curve> curves;
  std::vector<std::vector<std::string>> rows;
  nlohmann::json results = nlohmann::json::array();
  for (const SpectrumRequest& r : env.spectra) {
    const SpectrumPtr s = requested_spectrum(r);
    const SpectralMoments m = spectral_moments(*s);
    Curve c{s->description(), {}, {}};
    for (int i = 0; i <= 400; ++i) {
      const Real w = 0.02 + 2.48 * i / 400.0;
      c.x.push_back(w);
      c.y.push_back(s->density(w));
    }
    curves.push_back(c);
    rows.push_back({s->description(), format_number(m.hs, 5), format_number(m.tp, 5), format_number(m.t1, 5),
                    format_number(m.tz, 5), format_number(m.m0, 6)});
    results.push_back({{"spectrum", s->description()}, {"hs", m.hs}, {"tp", m.tp}, {"t1", m.t1}, {"tz", m.tz}, {"m0", m.m0}});
  }
  const std::vector<std::string> header = {"spectrum", "Hs (m)", "Tp (s)", "T1 (s)", "Tz (s)", "m0 (m2)"};
  write_file_atomically(report.file("spectra.csv"), [&](std::ostream& os) {
    os << "spectrum,hs_m,tp_s,t1_s,tz_s,m0_m2\n" << std::setprecision(10);
    for (const auto& j : results)
      os << "\"" << j["spectrum"].get<std::string>() << "\"," << j["hs"] << "," << j["tp"] << "," << j["t1"] << "," << j["tz"]
         << "," << j["m0"] << "\n";
  });
  plot_curves(curves, {"Wave spectra", "wave frequency #gw (rad/s)", "S(#gw) (m#u2#d s/rad)"}, report.file("spectra.png"));
  out.results["spectra"] = results;
  out.html += "<h3>Wave spectra</h3>\n<img src=\"spectra.png\" alt=\"wave spectra\">\n" + html_table(header, rows) +
              "<p>Also as <a href=\"spectra.csv\">spectra.csv</a>.</p>\n";
}

}  // namespace

StageOutput run_environment_stage(const Study& st, ReportDirectory& report) {
  StageOutput out;
  const EnvironmentSettings& env = *st.environment;
  out.html = "<h2>Wave environment</h2>\n";
  if (!env.spectra.empty()) spectra_part(env, report, out);
  std::optional<ScatterDiagram> sd;
  if (!env.scatter.empty()) {
    sd = read_scatter_diagram(env.scatter);
    out.inputs.push_back(input_record(env.scatter, "scatter diagram"));
    out.results["scatter"] = {{"file", env.scatter.filename().string()}, {"source", sd->source}, {"total", sd->total()},
                              {"period", period_name(sd->period_kind)}, {"duration_hours", sd->duration_hours},
                              {"mean_period", sd->mean_period()}, {"cycle_mean_period", sd->cycle_mean_period()}};
  }
  const Real hours = env.sea_state_hours > 0 ? env.sea_state_hours : sd ? sd->duration_hours : 3.0;
  std::optional<JointModel> model;
  std::string model_note;
  if (env.joint_model == "fit") {
    const JointModelFit fit = fit_joint_model(*sd);
    model = fit.model;
    model_note = "fitted to the scatter diagram: " + fit.summary();
  } else if (!env.joint_model_file.empty()) {
    model = read_joint_model(env.joint_model_file);
    out.inputs.push_back(input_record(env.joint_model_file, "joint model"));
    model_note = "read from " + env.joint_model_file.filename().string();
  } else if (!env.joint_model.empty()) {
    model = predefined_joint_model(env.joint_model);
    model_note = "predefined model " + env.joint_model;
  }
  std::vector<Curve> contour_curves;
  if (model) {
    write_file_atomically(report.file("joint_model.toml"), [&](std::ostream& os) { write_joint_model(*model, os, model_note); });
    out.results["joint_model"] = {{"name", model->name}, {"alpha", model->alpha}, {"beta", model->beta}, {"gamma", model->gamma},
                                  {"a", {model->a0, model->a1, model->a2}}, {"b", {model->b0, model->b1, model->b2}}};
    std::vector<std::vector<std::string>> rows;
    nlohmann::json contours = nlohmann::json::array();
    write_file_atomically(report.file("contours.csv"), [&](std::ostream& os) {
      os << "method,return_period_years,sea_state_hours,hs_m,t_s\n" << std::setprecision(8);
      for (Real years : env.return_periods_years) {
        const EnvironmentalContour c = environmental_contour(*model, years, hours, env.contour_method);
        const std::string method = st.settings["environment"]["contour_method"];
        Curve curve{format_number(years) + "-year " + method + " contour", {}, {}};
        for (const auto& [h, t] : c.points) {
          os << method << "," << years << "," << hours << "," << h << "," << t << "\n";
          curve.x.push_back(t);
          curve.y.push_back(h);
        }
        curve.x.push_back(curve.x.front());
        curve.y.push_back(curve.y.front());
        contour_curves.push_back(curve);
        rows.push_back({format_number(years), format_number(c.max_hs, 4), format_number(c.t_at_max_hs, 4), format_number(c.max_t, 4)});
        contours.push_back({{"return_period_years", years}, {"max_hs", c.max_hs}, {"t_at_max_hs", c.t_at_max_hs}, {"max_t", c.max_t}});
      }
    });
    out.results["contours"] = contours;
    const std::string T = period_name(model->period_kind);
    out.html += "<h3>Joint Hs&ndash;" + T + " model and environmental contours</h3>\n<p>" + html_escape(model->name) + " (" +
                html_escape(model_note) + "); <a href=\"joint_model.toml\">joint_model.toml</a>. Contours for " +
                format_number(hours) + "-hour sea states, points in <a href=\"contours.csv\">contours.csv</a>.</p>\n" +
                html_table({"return period (years)", "max Hs (m)", T + " at max Hs (s)", "max " + T + " (s)"}, rows);
  }
  if (sd) {
    ScatterPlot plot;
    plot.hs_edges = sd->hs_edges();
    plot.period_edges = sd->period_edges();
    for (int i = 0; i < sd->counts.rows(); ++i) {
      plot.counts.emplace_back();
      for (int j = 0; j < sd->counts.cols(); ++j) plot.counts.back().push_back(sd->counts(i, j));
    }
    plot.overlays = contour_curves;
    const std::string T = period_name(sd->period_kind);
    plot.labels = {"Scatter diagram " + env.scatter.filename().string() + " (occurrences)", T + " (s)", "Hs (m)"};
    plot_scatter_diagram(plot, report.file("scatter.png"));
    out.html += "<h3>Scatter diagram</h3>\n<p>" + html_escape(env.scatter.filename().string()) + ": " + html_escape(sd->source) +
                "; " + format_number(sd->total()) + " observations of " + format_number(sd->duration_hours) +
                "-hour sea states; mean " + T + " " + format_number(sd->mean_period(), 4) + " s, mean period of all cycles " +
                format_number(sd->cycle_mean_period(), 4) + " s.</p>\n<img src=\"scatter.png\" alt=\"scatter diagram\">\n";
  } else if (!contour_curves.empty()) {
    plot_curves(contour_curves, {"Environmental contours", std::string(period_name(model->period_kind)) + " (s)", "Hs (m)"},
                report.file("contours.png"));
    out.html += "<img src=\"contours.png\" alt=\"environmental contours\">\n";
  }
  if (st.statistics && !st.statistics->raos.empty()) {
    const StatisticsSettings& s = *st.statistics;
    const LongTermSetup setup = long_term_setup(st);
    if (!s.headings_file.empty()) out.inputs.push_back(input_record(s.headings_file, "heading probabilities"));
    if (!s.speeds_file.empty()) out.inputs.push_back(input_record(s.speeds_file, "speed probabilities"));
    std::vector<TransferFunction> tfs;
    for (const fs::path& r : s.raos) {
      tfs.push_back(read_transfer_function(r));
      out.inputs.push_back(input_record(r, "RAO"));
    }
    std::vector<std::vector<std::string>> rows;
    nlohmann::json results = nlohmann::json::array();
    std::vector<std::vector<LongTermCase>> all_cases;
    for (const TransferFunction& tf : tfs) {
      LongTermSetup one = setup;  // headings and speeds default to each RAO's own grid
      if (one.headings.empty()) one.headings = uniform_headings(tf);
      one.speeds = speed_probabilities(st, tf.speed_kn());
      all_cases.push_back(long_term_cases(tf, *sd, one));
    }
    for (size_t r = 0; r < tfs.size(); ++r) {
      const LongTermStatistics lt(all_cases[r], hours);
      const Real q = s.probability ? *s.probability : 1 / lt.cycles(*s.return_period_years);
      const Real x = lt.value_at_probability(q);
      const auto top = lt.dominant_sea_states(x, 3);
      std::string dominant;
      for (const auto& c : top) dominant += (dominant.empty() ? "" : "; ") + c.what + " (" + format_number(100 * c.fraction, 3) + " %)";
      rows.push_back({tfs[r].name(), format_number(x, 5), format_number(q, 3), dominant});
      nlohmann::json shares = nlohmann::json::array();
      for (const auto& c : top) shares.push_back({{"what", c.what}, {"fraction", c.fraction}});
      results.push_back({{"response", tfs[r].name()}, {"design_value", x}, {"probability", q}, {"dominant_sea_states", shares}});
    }
    write_file_atomically(report.file("longterm.csv"), [&](std::ostream& os) {
      os << "response,design_value,probability_per_cycle\n" << std::setprecision(10);
      for (const auto& j : results) os << j["response"].get<std::string>() << "," << j["design_value"] << "," << j["probability"] << "\n";
    });
    out.results["long_term"] = results;
    out.html += "<h2>Long-term statistics</h2>\n<p>Design values of the RAO tables over the scatter diagram (" +
                std::string(env.spectrum == SpectrumFamily::issc ? "ISSC" : "JONSWAP") + " spectra, " +
                format_number(hours) + "-hour sea states), per cycle; <a href=\"longterm.csv\">longterm.csv</a>.</p>\n" +
                html_table({"response", "design value", "probability per cycle", "dominant sea states"}, rows);
  }
  return out;
}

}  // namespace seaload::detail
