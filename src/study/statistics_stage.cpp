// The statistics stage: long-term design values over the scatter diagram, of RAO tables given
// as files ([statistics] raos) and of the study's own responses with their RAOs solved in each
// sea state ([statistics] responses: the drag linearized there).
#include <algorithm>
#include <iomanip>

#include "seaload/core/errors.hpp"
#include "seaload/response/sea_state.hpp"
#include "seaload/core/files.hpp"
#include "study/stages.hpp"

namespace fs = std::filesystem;

namespace seaload::detail {

namespace {

// The speed probabilities of [statistics] 'speeds', else the given speeds equally likely.
std::vector<WeightedValue> speed_probabilities(const StudyContext& ctx, const std::vector<Real>& speeds_kn) {
  const bool file = ctx.study.statistics && !ctx.study.statistics->speeds_file.empty();
  return file ? read_weighted_values(ctx.study.statistics->speeds_file, "speed_kn,probability") : equally_likely(speeds_kn);
}

struct DesignRow {
  std::string response, unit;
  DesignValue design;
};

// The design values as CSV, in summary.json (`results`) and as a table on the page.
void write_design_values(StudyContext& ctx, const std::vector<DesignRow>& rows, const std::string& file, nlohmann::json& results) {
  results = nlohmann::json::array();
  Table table{{{"response", ""}, {"design value", ""}, {"unit", ""}, {"probability per cycle", ""}, {"dominant sea states", ""}}, {}};
  for (const DesignRow& r : rows) {
    const auto top = r.design.statistics.dominant_sea_states(r.design.value, 3);
    std::string dominant;
    nlohmann::json shares = nlohmann::json::array();
    for (const auto& c : top) {
      dominant += (dominant.empty() ? "" : "; ") + c.what + " (" + format_number(100 * c.fraction, 3) + " %)";
      shares.push_back({{"what", c.what}, {"fraction", c.fraction}});
    }
    table.rows.push_back({r.response, format_number(r.design.value, 5), Html{html_label(r.unit)}, format_number(r.design.probability, 3), dominant});
    results.push_back({{"response", r.response}, {"design_value", r.design.value}, {"probability", r.design.probability}, {"dominant_sea_states", shares}});
    if (!r.unit.empty()) results.back()["unit"] = r.unit;
  }
  write_file_atomically(ctx.report.file(file), [&](std::ostream& os) {
    os << "response,design_value,probability_per_cycle\n" << std::setprecision(10);
    for (const auto& j : results) os << j["response"].get<std::string>() << "," << j["design_value"] << "," << j["probability"] << "\n";
  });
  ctx.page.table(table);
}

void rao_tables_part(StudyContext& ctx) {
  const StatisticsSettings& s = *ctx.study.statistics;
  const LongTermSetup setup = long_term_setup(ctx);
  if (!s.headings_file.empty()) ctx.input(s.headings_file, "heading probabilities");
  if (!s.speeds_file.empty()) ctx.input(s.speeds_file, "speed probabilities");
  std::vector<DesignRow> rows;
  for (const fs::path& file : s.raos) {
    const TransferFunction tf = read_transfer_function(file);
    ctx.input(file, "RAO");
    LongTermSetup one = setup;  // headings and speeds default to each RAO's own grid
    if (one.headings.empty()) one.headings = uniform_headings(tf);
    one.speeds = speed_probabilities(ctx, tf.speed_kn());
    rows.push_back({tf.name(), "", design_value(long_term_cases(tf, *ctx.scatter, one), ctx.sea_state_hours, s.level)});
  }
  ctx.page.heading("Long-term statistics");
  ctx.page.paragraph(HtmlText("Design values of the RAO tables over the scatter diagram (" +
                              std::string(ctx.study.environment->spectrum == SpectrumFamily::issc ? "ISSC" : "JONSWAP") + " spectra, " +
                              format_number(ctx.sea_state_hours) + "-hour sea states), per cycle; ")
                     << html_link("longterm.csv", "longterm.csv") << ".");
  write_design_values(ctx, rows, "longterm.csv", ctx.results["long_term"]);
}

void per_sea_state_part(StudyContext& ctx) {
  const StatisticsSettings& s = *ctx.study.statistics;
  std::vector<std::vector<LongTermCase>> cases = long_term_cases_of_responses(ctx, s.responses);
  std::vector<DesignRow> rows;
  for (size_t k = 0; k < s.responses.size(); ++k)
    rows.push_back({s.responses[k], response_unit(ctx, s.responses[k]), design_value(std::move(cases[k]), ctx.sea_state_hours, s.level)});
  int solved = 0;
  for (const SeaStateMotions& m : ctx.sea_state_motions) solved += m.solves();
  ctx.page.heading("Long-term statistics, RAOs per sea state");
  ctx.page.paragraph(HtmlText("Design values of the study's own responses over the scatter diagram with the drag linearized in each sea state (" +
                              format_number(solved) + " sea states solved over " + format_number(ctx.sea_state_motions.size()) +
                              " speed(s)), per cycle; ")
                     << html_link("longterm_per_sea_state.csv", "longterm_per_sea_state.csv") << ".");
  write_design_values(ctx, rows, "longterm_per_sea_state.csv", ctx.results["responses"]["long_term_per_sea_state"]);
}

}  // namespace

LongTermSetup long_term_setup(StudyContext& ctx) {
  const EnvironmentSettings& env = *ctx.study.environment;
  LongTermSetup setup;
  setup.spectrum = env.spectrum;
  setup.jonswap_gamma = env.gamma;
  if (env.spreading) setup.spreading = discretise(*env.spreading, env.spreading_directions);
  if (ctx.study.statistics && !ctx.study.statistics->headings_file.empty())
    setup.headings = read_weighted_values(ctx.study.statistics->headings_file, "heading_deg,probability");
  return setup;
}

std::vector<std::vector<LongTermCase>> long_term_cases_of_responses(StudyContext& ctx, const std::vector<std::string>& responses) {
  LongTermSetup setup = long_term_setup(ctx);
  setup.speeds = speed_probabilities(ctx, ctx.study.speeds_kn);
  prepare_sea_state_motions(ctx);
  return long_term_cases_per_sea_state(*ctx.scatter, setup, [&](const WaveSpectrum& sea) { return transfer_functions_in_sea_state(ctx, sea, responses); });
}

std::vector<TransferFunction> transfer_functions_in_sea_state(StudyContext& ctx, const WaveSpectrum& sea, const std::vector<std::string>& names) {
  std::vector<Real> ordinates;
  for (Real w : ctx.motions_by_speed.front().omega) ordinates.push_back(sea.density(w));
  return transfer_functions_in_sea_state(ctx, ordinates, names);
}

std::vector<TransferFunction> transfer_functions_at_speed(StudyContext& ctx, SeaStateMotions& motions, const WaveSpectrum& sea,
                                                          const std::vector<std::string>& names, const std::vector<Real>& heading_deg,
                                                          Real speed_kn, const std::string& what,
                                                          const SourceLocation& where) {
  const std::vector<Real>& omega = ctx.database->omega;
  std::vector<Real> spectrum;
  for (Real w : omega) spectrum.push_back(sea.density(w));
  const MotionRaos& m = motions.in_sea_state(spectrum);
  const std::vector<NamedResponse> all = ctx.responses->evaluate(m, names);
  ctx.responses->forget(m);
  std::vector<TransferFunction> out;
  for (const std::string& name : names) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const NamedResponse& n) { return n.name == name; });
    if (it == all.end()) throw InputError(what + ": the study has no response '" + name + "' (its RAO tables are named as in raos/)", where);
    TransferFunction::Grid amplitude(1, std::vector<std::vector<Real>>(heading_deg.size()));
    for (const Eigen::VectorXcd& x : it->value)
      for (size_t h = 0; h < heading_deg.size(); ++h) amplitude[0][h].push_back(std::abs(x[static_cast<long>(h)]));
    out.emplace_back(name, omega, heading_deg, std::vector<Real>{speed_kn}, amplitude);
  }
  return out;
}

namespace {

// The named responses in a grid of transfer functions (headings increasing, as they take them).
std::vector<TransferFunction> transfer_function_grid(const std::vector<std::vector<NamedResponse>>& by_speed, const std::vector<std::string>& names,
                                                 const MotionRaos& motions, const std::vector<Real>& speeds_kn) {
  std::vector<size_t> order(motions.wave_direction.size());
  for (size_t h = 0; h < order.size(); ++h) order[h] = h;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return motions.wave_direction[a] < motions.wave_direction[b]; });
  std::vector<Real> headings;
  for (size_t h : order) headings.push_back(motions.wave_direction[h] * 180 / pi);
  std::vector<TransferFunction> out;
  for (const std::string& name : names) {
    TransferFunction::Grid amplitude(by_speed.size()), phase(by_speed.size());
    for (size_t v = 0; v < by_speed.size(); ++v) {
      auto it = std::find_if(by_speed[v].begin(), by_speed[v].end(), [&](const NamedResponse& n) { return n.name == name; });
      if (it == by_speed[v].end()) throw InputError("the study has no response '" + name + "' (its RAO tables are named as in raos/)");
      for (size_t h : order) {
        std::vector<Real> a, p;
        for (const Eigen::VectorXcd& x : it->value) {
          a.push_back(std::abs(x[h]));
          p.push_back(std::arg(x[h]) * 180 / pi);
        }
        amplitude[v].push_back(a);
        phase[v].push_back(p);
      }
    }
    out.emplace_back(name, motions.omega, headings, speeds_kn, amplitude, phase);
  }
  return out;
}

}  // namespace

namespace {

// A per-metre-of-wave-amplitude unit without its "/m".
std::string per_wave_amplitude_dropped(const std::string& u) {
  return u.size() > 2 && u.compare(u.size() - 2, 2, "/m") == 0 ? u.substr(0, u.size() - 2) : u;
}

std::optional<NamedResponse> response_named(StudyContext& ctx, const std::string& name) {
  const std::vector<NamedResponse> all = ctx.responses->evaluate(ctx.motions_by_speed.front(), {name});
  auto it = std::find_if(all.begin(), all.end(), [&](const NamedResponse& n) { return n.name == name; });
  if (it == all.end()) return std::nullopt;
  return *it;
}

}  // namespace

std::string response_unit(StudyContext& ctx, const std::string& name) {
  const auto r = response_named(ctx, name);
  return r ? per_wave_amplitude_dropped(r->unit) : "";
}

std::pair<std::string, Real> response_plot_unit(StudyContext& ctx, const std::string& name) {
  const auto r = response_named(ctx, name);
  return r ? std::pair{per_wave_amplitude_dropped(r->plot_unit), r->plot_scale} : std::pair{std::string(), 1.0};
}

void prepare_sea_state_motions(StudyContext& ctx) {
  if (ctx.sea_state_motions.empty())
    for (const MotionRaos& m : ctx.motions_by_speed) ctx.sea_state_motions.emplace_back(m, *ctx.model);
}

std::vector<TransferFunction> transfer_functions_in_sea_state(StudyContext& ctx, const std::vector<Real>& spectrum,
                                                              const std::vector<std::string>& names) {
  std::vector<std::vector<NamedResponse>> by_speed;
  for (SeaStateMotions& m : ctx.sea_state_motions) by_speed.push_back(ctx.responses->evaluate(m.in_sea_state(spectrum), names));
  return transfer_function_grid(by_speed, names, ctx.motions_by_speed.front(), ctx.study.speeds_kn);
}

void run_statistics_stage(StudyContext& ctx) {
  const StatisticsSettings& s = *ctx.study.statistics;
  if (!s.raos.empty()) rao_tables_part(ctx);
  if (!s.responses.empty()) per_sea_state_part(ctx);
}

}  // namespace seaload::detail
