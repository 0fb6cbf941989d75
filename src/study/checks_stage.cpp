// The [[checks]] stage: each named condition on the results evaluated, shown pass or fail with its
// margin (checks.csv, summary.json's results.checks and a table on the page); `seaload run`
// exits 3 when one fails.
#include <algorithm>
#include <cmath>
#include <iomanip>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "study/result_path.hpp"
#include "study/stages.hpp"

namespace seaload::detail {

int run_checks_stage(StudyContext& ctx) {
  nlohmann::json& out = ctx.results["checks"];
  out = nlohmann::json::array();
  int failed = 0;
  Table table{{{"check", ""}, {"result", ""}, {"values", ""}, {"governing value", ""}, {"limit", ""}, {"unit", ""}, {"margin", "%"}, {"", ""}},
              {}};
  for (const CheckSettings& c : ctx.study.checks) {
    ResultValues found;
    try {
      found = resolve_result_path(ctx.results, c.result);
    } catch (const InputError& e) {
      throw InputError("check '" + c.name + "': " + e.message(), c.where);
    }
    const std::vector<Real>& values = found.values;
    // The value nearest the limit: the largest for 'below', the smallest for 'above'; the margin
    // its distance from the limit, of the limit, positive when the check holds.
    const bool below = c.below.has_value();
    const Real limit = below ? *c.below : *c.above;
    const Real governing = below ? *std::max_element(values.begin(), values.end()) : *std::min_element(values.begin(), values.end());
    const bool pass = below ? governing < limit : governing > limit;
    const Real margin = limit != 0 ? (below ? limit - governing : governing - limit) / std::abs(limit) : (pass ? 1.0 : -1.0);
    if (!pass) ++failed;
    out.push_back({{"name", c.name}, {"result", c.result}, {"values", values.size()}, {"governing_value", governing},
                   {below ? "below" : "above", limit}, {"margin", margin}, {"pass", pass}});
    if (!found.unit.empty()) out.back()["unit"] = found.unit;
    table.rows.push_back({c.name, html_code(c.result), format_number(values.size()), format_number(governing, 5),
                          std::string(below ? "< " : "> ") + format_number(limit, 5), Html{html_label(found.unit)}, limit != 0 ? format_number(100 * margin, 3) : "—",
                          Html{pass ? "<b>pass</b>" : "<b style=\"color:#b00\">FAIL</b>"}});
  }
  write_file_atomically(ctx.report.file("checks.csv"), [&](std::ostream& os) {
    os << "name,result,values,governing_value,condition,limit,margin,pass\n" << std::setprecision(10);
    for (const auto& j : out) {
      const bool below = j.contains("below");
      os << "\"" << j["name"].get<std::string>() << "\",\"" << j["result"].get<std::string>() << "\"," << j["values"] << ","
         << j["governing_value"] << "," << (below ? "below" : "above") << "," << j[below ? "below" : "above"] << "," << j["margin"] << ","
         << (j["pass"].get<bool>() ? "true" : "false") << "\n";
    }
  });
  ctx.page.heading("Checks");
  ctx.page.paragraph(HtmlText(format_number(static_cast<int>(ctx.study.checks.size()) - failed) + " of " +
                              format_number(static_cast<int>(ctx.study.checks.size())) +
                              " checks pass. Each check's result is a path into summary.json's results; where it reaches several "
                              "values, each must hold and the governing one is shown; the margin is its distance from the limit, "
                              "of the limit (negative: failed). Also ")
                     << html_link("checks.csv", "checks.csv") << ".");
  ctx.page.table(table);
  return failed;
}

}  // namespace seaload::detail
