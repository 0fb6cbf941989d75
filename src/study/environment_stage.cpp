// The wave-environment stage: the study's spectra, the scatter diagram (read once, for every later
// stage), the joint Hs-T model and its environmental contours.
#include <iomanip>

#include "seaload/core/files.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

namespace {

void spectra_part(StudyContext& ctx) {
  std::vector<Curve> curves;
  Table table{{{"spectrum", ""}, {"Hs", "m"}, {"Tp", "s"}, {"T1", "s"}, {"Tz", "s"}, {"m0", "m^2"}}, {}};
  nlohmann::json results = nlohmann::json::array();
  for (const SpectrumRequest& r : ctx.study.environment->spectra) {
    const SpectrumPtr s = make_spectrum(r);
    const SpectralMoments m = spectral_moments(*s);
    Curve c{s->description(), {}, {}};
    for (int i = 0; i <= 400; ++i) {
      const Real w = 0.02 + 2.48 * i / 400.0;
      c.x.push_back(w);
      c.y.push_back(s->density(w));
    }
    curves.push_back(c);
    table.rows.push_back({s->description(), format_number(m.hs, 5), format_number(m.tp, 5), format_number(m.t1, 5),
                          format_number(m.tz, 5), format_number(m.m0, 6)});
    results.push_back({{"spectrum", s->description()}, {"hs", m.hs}, {"tp", m.tp}, {"t1", m.t1}, {"tz", m.tz}, {"m0", m.m0}});
  }
  write_file_atomically(ctx.report.file("spectra.csv"), [&](std::ostream& os) {
    os << "spectrum,hs_m,tp_s,t1_s,tz_s,m0_m2\n" << std::setprecision(10);
    for (const auto& j : results)
      os << "\"" << j["spectrum"].get<std::string>() << "\"," << j["hs"] << "," << j["tp"] << "," << j["t1"] << "," << j["tz"]
         << "," << j["m0"] << "\n";
  });
  plot_curves(curves, {"Wave spectra", "wave frequency ω (rad/s)", "S(ω) (m^2 s/rad)"}, ctx.report.file("spectra.png"));
  ctx.results["spectra"] = results;
  ctx.page.heading("Wave spectra", 3);
  ctx.page.figure("spectra.png", "wave spectra");
  ctx.page.table(table);
  ctx.page.paragraph(HtmlText("Also as ") << html_link("spectra.csv", "spectra.csv") << ".");
}

void read_scatter(StudyContext& ctx) {
  const EnvironmentSettings& env = *ctx.study.environment;
  ctx.scatter = read_scatter_diagram(env.scatter);
  ctx.input(env.scatter, "scatter diagram");
  const ScatterDiagram& sd = *ctx.scatter;
  ctx.results["scatter"] = {{"file", env.scatter.filename().string()}, {"source", sd.source}, {"total", sd.total()},
                            {"period", period_name(sd.period_kind)}, {"duration_hours", sd.duration_hours},
                            {"mean_period", sd.mean_period()}, {"cycle_mean_period", sd.cycle_mean_period()}};
}

// The joint model the study names (fitted, from a file or predefined) and how it was had.
std::string read_model(StudyContext& ctx) {
  const EnvironmentSettings& env = *ctx.study.environment;
  if (env.joint_model == "fit") {
    const JointModelFit fit = fit_joint_model(*ctx.scatter);
    ctx.joint_model = fit.model;
    return "fitted to the scatter diagram: " + fit.summary();
  }
  if (!env.joint_model_file.empty()) {
    ctx.joint_model = read_joint_model(env.joint_model_file);
    ctx.input(env.joint_model_file, "joint model");
    return "read from " + env.joint_model_file.filename().string();
  }
  ctx.joint_model = predefined_joint_model(env.joint_model);
  return "predefined model " + env.joint_model;
}

void contours_part(StudyContext& ctx) {
  const EnvironmentSettings& env = *ctx.study.environment;
  const std::string note = read_model(ctx);
  const JointModel& model = *ctx.joint_model;
  write_file_atomically(ctx.report.file("joint_model.toml"), [&](std::ostream& os) { write_joint_model(model, os, note); });
  ctx.results["joint_model"] = {{"name", model.name}, {"alpha", model.alpha}, {"beta", model.beta}, {"gamma", model.gamma},
                                {"a", {model.a0, model.a1, model.a2}}, {"b", {model.b0, model.b1, model.b2}}};
  const std::string T = period_name(model.period_kind);
  const std::string method = enum_name(env.contour_method);
  Table table{{{"return period", "years"}, {"max Hs", "m"}, {T + " at max Hs", "s"}, {"max " + T, "s"}}, {}};
  nlohmann::json contours = nlohmann::json::array();
  write_file_atomically(ctx.report.file("contours.csv"), [&](std::ostream& os) {
    os << "method,return_period_years,sea_state_hours,hs_m,t_s\n" << std::setprecision(8);
    for (Real years : env.return_periods_years) {
      const EnvironmentalContour c = environmental_contour(model, years, ctx.sea_state_hours, env.contour_method);
      Curve curve{format_number(years) + "-year " + method + " contour", {}, {}};
      for (const auto& [h, t] : c.points) {
        os << method << "," << years << "," << ctx.sea_state_hours << "," << h << "," << t << "\n";
        curve.x.push_back(t);
        curve.y.push_back(h);
      }
      curve.x.push_back(curve.x.front());
      curve.y.push_back(curve.y.front());
      ctx.contours.push_back(curve);
      table.rows.push_back({format_number(years), format_number(c.max_hs, 4), format_number(c.t_at_max_hs, 4), format_number(c.max_t, 4)});
      contours.push_back({{"return_period_years", years}, {"max_hs", c.max_hs}, {"t_at_max_hs", c.t_at_max_hs}, {"max_t", c.max_t}});
    }
  });
  ctx.results["contours"] = contours;
  ctx.page.heading("Joint Hs–" + T + " model and environmental contours", 3);
  ctx.page.paragraph(HtmlText(model.name + " (" + note + "); ") << html_link("joint_model.toml", "joint_model.toml")
                     << ". Contours for " + format_number(ctx.sea_state_hours) + "-hour sea states, points in "
                     << html_link("contours.csv", "contours.csv") << ".");
  ctx.page.table(table);
}

void scatter_part(StudyContext& ctx) {
  const ScatterDiagram& sd = *ctx.scatter;
  const std::string file = ctx.study.environment->scatter.filename().string();
  const std::string T = period_name(sd.period_kind);
  plot_scatter_diagram(scatter_plot(ctx, "Scatter diagram " + file + " (occurrences)"), ctx.report.file("scatter.png"));
  ctx.page.heading("Scatter diagram", 3);
  ctx.page.paragraph(HtmlText(file + ": " + sd.source + "; " + format_number(sd.total()) + " observations of " +
                              format_number(sd.duration_hours) + "-hour sea states; mean " + T + " " + format_number(sd.mean_period(), 4) +
                              " s, mean period of all cycles " + format_number(sd.cycle_mean_period(), 4) + " s."));
  ctx.page.figure("scatter.png", "scatter diagram");
}

}  // namespace

ScatterPlot scatter_plot(const StudyContext& ctx, const std::string& title) {
  const ScatterDiagram& sd = *ctx.scatter;
  ScatterPlot plot;
  plot.hs_edges = sd.hs_edges();
  plot.period_edges = sd.period_edges();
  for (int i = 0; i < sd.counts.rows(); ++i) {
    plot.counts.emplace_back();
    for (int j = 0; j < sd.counts.cols(); ++j) plot.counts.back().push_back(sd.counts(i, j));
  }
  plot.overlays = ctx.contours;
  plot.labels = {title, std::string(period_name(sd.period_kind)) + " (s)", "Hs (m)"};
  return plot;
}

void run_environment_stage(StudyContext& ctx) {
  const EnvironmentSettings& env = *ctx.study.environment;
  ctx.page.heading("Wave environment");
  if (!env.spectra.empty()) spectra_part(ctx);
  if (!env.scatter.empty()) read_scatter(ctx);
  ctx.sea_state_hours = env.sea_state_hours > 0 ? env.sea_state_hours : ctx.scatter ? ctx.scatter->duration_hours : 3.0;
  if (!env.joint_model.empty()) contours_part(ctx);
  if (ctx.scatter) {
    scatter_part(ctx);
  } else if (!ctx.contours.empty()) {
    plot_curves(ctx.contours, {"Environmental contours", std::string(period_name(ctx.joint_model->period_kind)) + " (s)", "Hs (m)"},
                ctx.report.file("contours.png"));
    ctx.page.figure("contours.png", "environmental contours");
  }
}

}  // namespace seaload::detail
