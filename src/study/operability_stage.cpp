// The [operability] stage: the limiting Hs of each period of the scatter diagram at every heading
// and speed (the criteria's responses from the encounter-frequency grid, the drag linearized in
// each sea state), the operable share of the scatter diagram's sea states, and the charts.
#include <cmath>
#include <iomanip>
#include <limits>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/design/operability.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

namespace {

// The criteria with their limits in SI: table limits at the vessel's length, Ochi's velocity where
// none is given, a name saying what each limits.
std::vector<OperabilityCriterion> resolved_criteria(StudyContext& ctx, Real length) {
  const OperabilitySettings& o = *ctx.study.operability;
  const Real g = ctx.database->water.gravity;
  std::optional<CriteriaTable> table;
  if (!o.criteria_table.empty()) {
    table = read_criteria_table(o.criteria_table);
    ctx.input(o.criteria_table, "operability criteria");
  }
  std::vector<OperabilityCriterion> out;
  for (const OperabilitySettings::Criterion& k : o.criteria) {
    OperabilityCriterion c = k.criterion;
    if (!k.table_limit.empty()) c.limit = criteria_table_limit(*table, o.category, k.table_limit, length, g);
    if (c.statistic == CriterionStatistic::slamming_probability)
      c.threshold_velocity = k.threshold_velocity ? *k.threshold_velocity : ochi_threshold_velocity(length, g);
    if (c.name.empty()) {
      const bool probability = is_probability(c.statistic);
      const std::string what = c.statistic == CriterionStatistic::rms           ? "RMS "
                               : c.statistic == CriterionStatistic::significant ? "significant "
                               : c.statistic == CriterionStatistic::motion_sickness_incidence ? "motion sickness (% in 2 h) of "
                               : c.statistic == CriterionStatistic::slamming_probability ? "slamming of "
                                                                                         : "P(> " + format_number(c.threshold, 3) + " m) of ";
      const bool percent = c.statistic == CriterionStatistic::motion_sickness_incidence;
      c.name = what + c.response + " ≤ " + format_number(c.limit, 3) + (probability ? "" : percent ? " %" : " " + response_unit(ctx, c.response));
    }
    out.push_back(c);
  }
  return out;
}

struct CellResult {
  std::vector<LimitingWaveHeight> by_period;
  Real fraction = 0;
  int governing = -1;  // the criterion losing the most occurrences (-1: none lost)
};

}  // namespace

void run_operability_stage(StudyContext& ctx) {
  const OperabilitySettings& o = *ctx.study.operability;
  const ScatterDiagram& sd = *ctx.scatter;
  const HydroDatabase& db = *ctx.database;
  const Real g = db.water.gravity;
  const BoundingBox box = bounding_box(*ctx.mesh);
  const Real length = o.vessel_length ? *o.vessel_length : box.max.x() - box.min.x();
  const std::vector<OperabilityCriterion> criteria = resolved_criteria(ctx, length);
  std::vector<std::string> responses;
  for (const OperabilityCriterion& c : criteria)
    if (std::find(responses.begin(), responses.end(), c.response) == responses.end()) responses.push_back(c.response);
  const bool mirror = mirrored_about_centreplane(ctx);
  std::vector<Real> heading_deg;
  const Real last = mirror ? 180 : 360 - 1e-9;
  for (Real h = 0; h <= last + 1e-9; h += o.heading_step_deg) heading_deg.push_back(std::min(h, 180.0 + 180.0 * !mirror));
  if (mirror && heading_deg.back() < 180) heading_deg.push_back(180);
  const LongTermSetup setup = long_term_setup(ctx);
  const Real cap = sd.hs_edges().back();
  const size_t S = o.speeds_kn.size(), H = heading_deg.size(), T = sd.period.size();

  // Each (speed, heading): its motions from the grid once, then each period's limiting Hs.
  std::vector<std::vector<CellResult>> cells(S, std::vector<CellResult>(H));
  std::vector<std::unique_ptr<SeaStateMotions>> motions(S * H);
  for (size_t s = 0; s < S; ++s)
    for (size_t h = 0; h < H; ++h)
      motions[s * H + h] = std::make_unique<SeaStateMotions>(
          ctx.grid->motions(db.omega, {heading_deg[h] * pi / 180}, o.speeds_kn[s] * metres_per_second_per_knot), *ctx.model);
  Progress progress("operability conditions done", static_cast<int>(S * H));
  std::exception_ptr failure;
  int evaluations = 0;
#pragma omp parallel for schedule(dynamic) reduction(+ : evaluations)
  for (size_t k = 0; k < S * H; ++k) {
    const size_t s = k / H, h = k % H;
    try {
      CellResult& cell = cells[s][h];
      for (size_t t = 0; t < T; ++t) {
        if (!(sd.counts.col(static_cast<long>(t)).sum() > 0)) {  // no sea state of this period: nothing to limit
          cell.by_period.push_back({cap, -1, 0, true});
          continue;
        }
        auto moments = [&](Real hs) {
          const SpectrumPtr sea = sea_state_spectrum(setup, hs, sd.period[t], sd.period_kind);
          const std::vector<TransferFunction> tfs = transfer_functions_at_speed(ctx, *motions[k], *sea, responses, {heading_deg[h]},
                                                                                o.speeds_kn[s], "[operability]");
          std::vector<ResponseMoments> m;
          for (const OperabilityCriterion& c : criteria) {
            const size_t r = static_cast<size_t>(std::find(responses.begin(), responses.end(), c.response) - responses.begin());
            m.push_back(response_moments(tfs[r], *sea, heading_deg[h], 0, setup.spreading, g));
          }
          return m;
        };
        cell.by_period.push_back(limiting_wave_height(criteria, moments, cap, g));
        evaluations += cell.by_period.back().evaluations;
      }
      std::vector<Real> limits;
      for (const LimitingWaveHeight& l : cell.by_period) limits.push_back(l.hs);
      cell.fraction = operability_fraction(sd, limits);
      const std::vector<Real> lost = lost_occurrence_by_period(sd, limits);
      std::vector<Real> lost_by_criterion(criteria.size(), 0.0);
      for (size_t t = 0; t < T; ++t)
        if (cell.by_period[t].governing >= 0) lost_by_criterion[static_cast<size_t>(cell.by_period[t].governing)] += lost[t];
      const auto most = std::max_element(lost_by_criterion.begin(), lost_by_criterion.end());
      if (*most > 0) cell.governing = static_cast<int>(most - lost_by_criterion.begin());
    } catch (...) {
#pragma omp critical
      failure = std::current_exception();
    }
#pragma omp critical
    progress.step();
  }
  if (failure) std::rethrow_exception(failure);
  progress.finish();

  // Headings equally likely round the circle (on a mirrored 0-180 grid the ends stand for one
  // side each: half weight), or with [statistics] headings' probabilities, each given heading's
  // (folded onto 0-180 deg for a mirrored grid) going to the nearest operability heading; speeds
  // as given or equally likely.
  std::vector<Real> heading_weight(H, 1.0);
  if (mirror) heading_weight.front() = heading_weight.back() = 0.5;
  if (!setup.headings.empty()) {
    std::fill(heading_weight.begin(), heading_weight.end(), 0.0);
    for (const WeightedValue& w : setup.headings) {
      Real deg = std::fmod(std::fmod(w.value, 360.0) + 360.0, 360.0);
      if (mirror && deg > 180) deg = 360 - deg;
      size_t nearest = 0;
      for (size_t h = 1; h < H; ++h)
        if (std::abs(heading_deg[h] - deg) < std::abs(heading_deg[nearest] - deg)) nearest = h;
      heading_weight[nearest] += w.probability;
    }
  }
  Real weight_sum = 0;
  for (Real w : heading_weight) weight_sum += w;
  std::vector<Real> speed_probability = o.speed_probabilities.empty() ? std::vector<Real>(S, 1.0 / S) : o.speed_probabilities;
  nlohmann::json& results = ctx.results["operability"];
  results = {{"vessel_length_m", length}, {"limiting_hs_cap_m", cap}, {"sea_states_solved", evaluations},
             {"headings_mirrored", mirror}, {"criteria", nlohmann::json::array()}, {"by_speed", nlohmann::json::array()},
             {"cells", nlohmann::json::array()}};
  Table criteria_table{{{"", ""}, {"criterion", ""}, {"response", ""}, {"statistic", ""}, {"limit", ""}, {"level", "m"},
                        {"threshold velocity", "m/s"}, {"source", ""}},
                       {}};
  for (size_t c = 0; c < criteria.size(); ++c) {
    const OperabilityCriterion& k = criteria[c];
    const bool probability = is_probability(k.statistic);
    const std::string unit = probability ? "per cycle" : k.statistic == CriterionStatistic::motion_sickness_incidence ? "%" : response_unit(ctx, k.response);
    results["criteria"].push_back({{"name", k.name}, {"response", k.response}, {"statistic", enum_name(k.statistic)}, {"limit", k.limit},
                                   {"unit", unit}, {"threshold_m", k.threshold}, {"threshold_velocity_m_s", k.threshold_velocity},
                                   {"source", k.source}});
    criteria_table.rows.push_back({std::to_string(c + 1), k.name, k.response, enum_name(k.statistic),
                                   Html{html_label(format_number(k.limit, 4) + " " + unit)}, probability ? format_number(k.threshold, 4) : "",
                                   k.statistic == CriterionStatistic::slamming_probability ? format_number(k.threshold_velocity, 4) : "", k.source});
  }
  Real overall = 0;
  Table speed_table{{{"speed", "kn"}, {"probability", ""}, {"operability", "%"}, {"worst heading", "deg"}, {"operability there", "%"}}, {}};
  for (size_t s = 0; s < S; ++s) {
    Real fraction = 0;
    size_t worst = 0;
    for (size_t h = 0; h < H; ++h) {
      fraction += heading_weight[h] / weight_sum * cells[s][h].fraction;
      if (cells[s][h].fraction < cells[s][worst].fraction) worst = h;
      const CellResult& cell = cells[s][h];
      results["cells"].push_back({{"speed_kn", o.speeds_kn[s]}, {"heading_deg", heading_deg[h]}, {"percent", 100 * cell.fraction},
                                  {"governing", cell.governing >= 0 ? criteria[static_cast<size_t>(cell.governing)].name : ""}});
    }
    overall += speed_probability[s] * fraction;
    results["by_speed"].push_back({{"speed_kn", o.speeds_kn[s]}, {"probability", speed_probability[s]}, {"percent", 100 * fraction}});
    speed_table.rows.push_back({format_number(o.speeds_kn[s], 3), format_number(speed_probability[s], 3), format_number(100 * fraction, 4),
                                format_number(heading_deg[worst], 4), format_number(100 * cells[s][worst].fraction, 4)});
  }
  results["percent"] = 100 * overall;

  const std::string period = period_name(sd.period_kind);
  std::string period_column = period;
  std::transform(period_column.begin(), period_column.end(), period_column.begin(), ::tolower);
  write_file_atomically(ctx.report.file("operability_limiting_hs.csv"), [&](std::ostream& os) {
    os << "speed_kn,heading_deg," << period_column << "_s,limiting_hs_m,capped,governing_criterion,sea_states_solved\n" << std::setprecision(10);
    for (size_t s = 0; s < S; ++s)
      for (size_t h = 0; h < H; ++h)
        for (size_t t = 0; t < T; ++t) {
          const LimitingWaveHeight& l = cells[s][h].by_period[t];
          if (l.evaluations == 0) continue;  // an empty period class
          os << o.speeds_kn[s] << "," << heading_deg[h] << "," << sd.period[t] << "," << l.hs << "," << (l.capped ? 1 : 0) << ",\""
             << (l.governing >= 0 ? criteria[static_cast<size_t>(l.governing)].name : "") << "\"," << l.evaluations << "\n";
        }
  });
  write_file_atomically(ctx.report.file("operability.csv"), [&](std::ostream& os) {
    os << "speed_kn,heading_deg,operability_percent,governing_criterion\n" << std::setprecision(10);
    for (const auto& j : results["cells"])
      os << j["speed_kn"] << "," << j["heading_deg"] << "," << j["percent"] << ",\"" << j["governing"].get<std::string>() << "\"\n";
  });

  // The charts: operability, and the limiting Hs at the scatter diagram's most frequent period.
  const std::vector<Real> marginal = sd.period_marginal();
  const size_t typical = static_cast<size_t>(std::max_element(marginal.begin(), marginal.end()) - marginal.begin());
  PolarChart chart;
  chart.heading_deg = heading_deg;
  chart.speed_kn = o.speeds_kn;
  chart.mirror = mirror;
  for (const OperabilityCriterion& c : criteria) chart.mark_notes.push_back(c.name);
  PolarChart limit_chart = chart;
  chart.value.assign(S, std::vector<Real>(H));
  chart.cell_mark.assign(S, std::vector<int>(H));
  limit_chart.value = chart.value;
  limit_chart.cell_mark = chart.cell_mark;
  for (size_t s = 0; s < S; ++s)
    for (size_t h = 0; h < H; ++h) {
      chart.value[s][h] = 100 * cells[s][h].fraction;
      chart.cell_mark[s][h] = cells[s][h].governing + 1;
      const LimitingWaveHeight& l = cells[s][h].by_period[typical];
      limit_chart.value[s][h] = l.hs;
      limit_chart.cell_mark[s][h] = l.governing + 1;
    }
  Real lowest = 100;
  for (const auto& row : chart.value)
    for (Real v : row) lowest = std::min(lowest, v);
  chart.value_min = std::max(0.0, 10 * std::floor(lowest / 10 - 1e-9));
  chart.value_max = 100;
  chart.value_label = "operability (%)";
  chart.title = "Operability over the scatter diagram (numbers: the governing criterion)";
  limit_chart.value_min = 0;
  limit_chart.value_max = cap;
  limit_chart.value_label = "limiting Hs (m)";
  limit_chart.title = "Limiting Hs at " + period + " " + format_number(sd.period[typical], 3) + " s (numbers: the governing criterion)";
  plot_polar_chart(chart, ctx.report.file("operability_polar.png"));
  plot_polar_chart(limit_chart, ctx.report.file("operability_limiting_hs_polar.png"));

  ctx.page.heading("Operability");
  ctx.page.paragraph(HtmlText("For each speed, heading (0 following seas to 180 head seas, every " + format_number(o.heading_step_deg) +
                              " deg" + (mirror ? ", the hull symmetric about its centreplane: the other side mirrored" : "") +
                              ") and period class of the scatter diagram, the largest Hs (up to " + format_number(cap, 3) +
                              " m, the diagram's top) at which every criterion holds; the criteria's responses from the "
                              "encounter-frequency grid, their RAOs solved again in each sea state tried (the drag linearized there: " +
                              format_number(evaluations) + " sea states). A cell of the scatter diagram counts as operable by the share "
                              "of its Hs class below the limit. Slamming after Ochi (1964): the relative motion above the clearance with "
                              "its velocity above 0.093 √(g L), L = " + format_number(length, 4) + " m. Headings " + (setup.headings.empty() ? "equally likely" : "with [statistics] headings' probabilities") + "; "
                              "speeds " + (o.speed_probabilities.empty() ? "equally likely" : "with the given probabilities") +
                              ". Overall operability " + format_number(100 * overall, 4) + " %. Also ")
                     << html_link("operability.csv", "operability.csv") << " and "
                     << html_link("operability_limiting_hs.csv", "operability_limiting_hs.csv") << ".");
  ctx.page.table(criteria_table);
  ctx.page.table(speed_table);
  ctx.page.figure("operability_polar.png", "operability polar chart");
  ctx.page.figure("operability_limiting_hs_polar.png", "limiting Hs polar chart");
}

}  // namespace seaload::detail
