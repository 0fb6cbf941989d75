// The report's front page: a certification summary of the run (inputs with their hashes, the
// conventions, design loads, checks, operability, worst-case searches), before the stages' pages.
#include "study/stages.hpp"

namespace seaload::detail {

void write_front_page(const StudyContext& ctx, ReportPage& front) {
  const nlohmann::json& r = ctx.results;
  front.heading("Summary");
  Table inputs{{{"input", ""}, {"file", ""}, {"SHA-256", ""}}, {}};
  for (const auto& j : ctx.inputs)
    inputs.rows.push_back({j["role"].get<std::string>(), html_code(std::filesystem::path(j["path"].get<std::string>()).filename().string()),
                           html_code(j["sha256"].get<std::string>())});
  front.heading("Inputs", 3);
  front.table(inputs);
  front.heading("Conventions", 3);
  front.paragraph(HtmlText("SI units (degrees and knots where named). Axes: origin on the mean free surface, x forward, y to port, z up; "
                           "moments about each cut's moment reference. Heading: the direction the waves travel, 180° head seas, 0° "
                           "following, 90° from starboard. Complex amplitudes Re{X e^{iωt}}, per metre of wave amplitude. Statistics "
                           "in encounter frequency: RMS √m0, significant amplitude 2√m0, most probable maximum √(2 m0 ln N), "
                           "N = duration / Tz; long-term values per response cycle over the scatter diagram."));
  if (r.contains("design")) {
    const nlohmann::json& d = r["design"];
    Table loads{{{"response", ""}, {"method", ""}, {"level", ""}, {"design value", ""}, {"governing condition", ""}}, {}};
    for (const auto& j : d.value("long_term", nlohmann::json::array())) {
      const std::string level = j.contains("return_period_years") ? format_number(j["return_period_years"].get<Real>()) + " years"
                                                                  : "probability " + format_number(j["probability"].get<Real>(), 3);
      const std::string where = j["dominant_sea_states"].empty() ? "" : j["dominant_sea_states"][0]["what"].get<std::string>() + "; ";
      loads.rows.push_back({j["response"].get<std::string>(), "long term", level,
                            Html{html_label(format_number(j["design_value"].get<Real>(), 4) + " " + j["unit"].get<std::string>())},
                            where + format_number(j["governing"]["heading_deg"].get<Real>(), 4) + " deg, " +
                                format_number(j["governing"]["speed_kn"].get<Real>(), 3) + " kn"});
    }
    for (const auto& j : d.value("contour_line", nlohmann::json::array()))
      loads.rows.push_back({j["response"].get<std::string>(), "contour line", format_number(j["return_period_years"].get<Real>()) + " years",
                            Html{html_label(format_number(j["value"].get<Real>(), 4) + " " + j["unit"].get<std::string>())},
                            "Hs " + format_number(j["hs_m"].get<Real>(), 3) + " m, T " + format_number(j["period_s"].get<Real>(), 3) + " s; " +
                                format_number(j["heading_deg"].get<Real>(), 4) + " deg, " + format_number(j["speed_kn"].get<Real>(), 3) + " kn"});
    if (!loads.rows.empty()) {
      front.heading("Design loads", 3);
      front.table(loads);
    }
  }
  if (r.contains("checks")) {
    Table checks{{{"check", ""}, {"value", ""}, {"limit", ""}, {"margin", "%"}, {"", ""}}, {}};
    for (const auto& j : r["checks"]) {
      const bool below = j.contains("below");
      checks.rows.push_back({j["name"].get<std::string>(), format_number(j["governing_value"].get<Real>(), 5),
                             std::string(below ? "< " : "> ") + format_number(j[below ? "below" : "above"].get<Real>(), 5),
                             format_number(100 * j["margin"].get<Real>(), 3),
                             Html{j["pass"].get<bool>() ? "<b>pass</b>" : "<b style=\"color:#b00\">FAIL</b>"}});
    }
    front.heading("Checks", 3);
    front.table(checks);
  }
  if (r.contains("operability")) {
    const nlohmann::json& o = r["operability"];
    std::string by_speed;
    for (const auto& j : o["by_speed"])
      by_speed += (by_speed.empty() ? "" : ", ") + format_number(j["percent"].get<Real>(), 4) + " % at " + format_number(j["speed_kn"].get<Real>(), 3) + " kn";
    front.heading("Operability", 3);
    front.paragraph(HtmlText("Operable in " + format_number(o["percent"].get<Real>(), 4) + " % of the scatter diagram's sea states (" + by_speed +
                             ") against " + format_number(o["criteria"].size()) + " criteria; the polar charts are in the operability "
                             "section below."));
  }
  if (r.contains("search")) {
    Table searches{{{"search", ""}, {"value", ""}, {"condition", ""}, {"exact solve", ""}}, {}};
    for (const auto& j : r["search"])
      searches.rows.push_back({j["name"].get<std::string>() + ": " + j["statistic"].get<std::string>() + " of " + j["response"].get<std::string>(),
                               Html{html_label(format_number(j["value"].get<Real>(), 4) + " " + j["unit"].get<std::string>())},
                               format_number(j["heading_deg"].get<Real>(), 4) + " deg, " + format_number(j["speed_kn"].get<Real>(), 3) + " kn, " +
                                   j["sea_state"].get<std::string>(),
                               Html{html_label(format_number(j["exact_value"].get<Real>(), 4) + " " + j["unit"].get<std::string>())}});
    front.heading("Worst-case search", 3);
    front.table(searches);
  }
  if (r.contains("sweep")) {
    front.heading("Variants", 3);
    front.paragraph("The study's [[sweep]] variants, compared in the Variants section below: " + format_number(r["sweep"].size()) + " variants.");
  }
  front.heading("Details");
}

}  // namespace seaload::detail
