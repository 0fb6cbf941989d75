// The [[sweep]] stage: the study run again for each variant (its values set, its own report in
// variants/NAME/), and one table comparing the design values, the searches, the operability and
// the checks across the study and its variants.
#include <fstream>
#include <iomanip>

#include "seaload/core/files.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

namespace {

// What a run's results give to compare, by label: the long-term and contour-line design values,
// the searches' values, the operability and the checks failed.
std::vector<std::pair<std::string, Real>> compared_quantities(const nlohmann::json& results) {
  std::vector<std::pair<std::string, Real>> out;
  if (results.contains("design")) {
    for (const auto& j : results["design"].value("long_term", nlohmann::json::array()))
      out.push_back({j["response"].get<std::string>() + " long term, " +
                         (j.contains("return_period_years") ? format_number(j["return_period_years"].get<Real>()) + " years"
                                                            : "probability " + format_number(j["probability"].get<Real>(), 3)) +
                         " (" + j["unit"].get<std::string>() + ")",
                     j["design_value"]});
    for (const auto& j : results["design"].value("contour_line", nlohmann::json::array()))
      out.push_back({j["response"].get<std::string>() + " contour line, " + format_number(j["return_period_years"].get<Real>()) + " years (" +
                         j["unit"].get<std::string>() + ")",
                     j["value"]});
  }
  for (const auto& j : results.value("search", nlohmann::json::array()))
    out.push_back({"search " + j["name"].get<std::string>() + " (" + j["unit"].get<std::string>() + ")", j["value"]});
  if (results.contains("operability")) {
    out.push_back({"operability (%)", results["operability"]["percent"]});
    for (const auto& j : results["operability"]["by_speed"])
      out.push_back({"operability at " + format_number(j["speed_kn"].get<Real>(), 3) + " kn (%)", j["percent"]});
  }
  if (results.contains("checks")) {
    Real failed = 0;
    for (const auto& j : results["checks"]) failed += j["pass"].get<bool>() ? 0 : 1;
    out.push_back({"checks failed", failed});
  }
  return out;
}

}  // namespace

int run_sweep_stage(StudyContext& ctx) {
  const Study& st = ctx.study;
  std::filesystem::create_directories(ctx.report.file("variants"));
  std::vector<std::vector<std::pair<std::string, Real>>> columns{compared_quantities(ctx.results)};
  int failed_checks = 0;
  nlohmann::json& results = ctx.results["sweep"];
  results = nlohmann::json::array();
  for (const Study& v : st.variants) {
    const std::filesystem::path folder = ctx.report.file("variants/" + v.variant_name);
    const RunSummary summary = run_study(v, {folder, ctx.options.cache_dir});
    failed_checks += summary.failed_checks;
    std::ifstream in(folder / "summary.json");
    const nlohmann::json sub = nlohmann::json::parse(in)["results"];
    columns.push_back(compared_quantities(sub));
    ctx.input(v.file, "study of variant '" + v.variant_name + "'");
    nlohmann::json set = nlohmann::json::object();
    for (const auto& [key, value] : v.variant_settings) set[key] = value;
    nlohmann::json quantities = nlohmann::json::object();
    for (const auto& [label, value] : columns.back()) quantities[label] = value;
    results.push_back({{"name", v.variant_name}, {"set", set}, {"report", "variants/" + v.variant_name + "/index.html"},
                       {"failed_checks", summary.failed_checks}, {"quantities", quantities}});
  }
  // One row per quantity of the study's own run, a column per run (blank where a variant lacks it).
  auto value_in = [](const std::vector<std::pair<std::string, Real>>& column, const std::string& label) -> std::optional<Real> {
    for (const auto& [l, v] : column)
      if (l == label) return v;
    return std::nullopt;
  };
  Table table{{{"quantity", ""}, {"study", ""}}, {}};
  for (const Study& v : st.variants) table.columns.push_back({v.variant_name, ""});
  std::vector<HtmlText> set_row{HtmlText("set")};
  set_row.push_back(HtmlText("(as written)"));
  for (const Study& v : st.variants) {
    std::string text;
    for (const auto& [key, value] : v.variant_settings) text += (text.empty() ? "" : "; ") + key + " = " + value;
    set_row.push_back(HtmlText(html_link("variants/" + v.variant_name + "/index.html", text)));
  }
  table.rows.push_back(set_row);
  for (const auto& [label, base] : columns.front()) {
    std::vector<HtmlText> row{HtmlText(label), HtmlText(format_number(base, 5))};
    for (size_t c = 1; c < columns.size(); ++c) {
      const auto x = value_in(columns[c], label);
      row.push_back(HtmlText(x ? format_number(*x, 5) : ""));
    }
    table.rows.push_back(row);
  }
  write_file_atomically(ctx.report.file("sweep.csv"), [&](std::ostream& os) {
    os << "quantity,study";
    for (const Study& v : st.variants) os << ",\"" << v.variant_name << "\"";
    os << "\n" << std::setprecision(10);
    for (const auto& [label, base] : columns.front()) {
      os << "\"" << label << "\"," << base;
      for (size_t c = 1; c < columns.size(); ++c) {
        const auto x = value_in(columns[c], label);
        os << ",";
        if (x) os << *x;
      }
      os << "\n";
    }
  });
  ctx.page.heading("Variants");
  ctx.page.paragraph(HtmlText("The study run again for each [[sweep]] variant with the values it sets (each variant's own report in "
                              "variants/NAME/): its design values, searches, operability and checks beside the study's. Also ")
                     << html_link("sweep.csv", "sweep.csv") << ".");
  ctx.page.table(table);
  return failed_checks;
}

}  // namespace seaload::detail
