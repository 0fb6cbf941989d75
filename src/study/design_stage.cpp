// The [design] stage: design-load tables of the study's responses, short-term in each listed sea
// state (RAOs solved there, the drag linearized in it) at every heading and speed.
#include <iomanip>
#include <map>

#include "seaload/core/files.hpp"
#include "seaload/design/short_term.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

namespace {

std::vector<ShortTermDesignRow> short_term_rows(StudyContext& ctx) {
  const DesignSettings& d = *ctx.study.design;
  ShortTermDesignOptions o;
  o.duration_hours = d.duration_hours > 0 ? d.duration_hours : ctx.study.environment && ctx.study.environment->sea_state_hours > 0
                                                                   ? ctx.study.environment->sea_state_hours
                                                                   : 3.0;
  o.fractile = d.fractile;
  o.gravity = ctx.database->water.gravity;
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

}  // namespace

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
}

}  // namespace seaload::detail
