// The stages of a study run; each writes its files into the report folder and returns its
// results (for summary.json), the inputs it read (with their hashes) and its part of index.html.
#pragma once
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "seaload/bem/solver.hpp"
#include "seaload/core/files.hpp"
#include "seaload/hydrodb/hydrodb.hpp"
#include "seaload/report/report_dir.hpp"
#include "seaload/study/runner.hpp"

namespace seaload::detail {

struct StageOutput {
  nlohmann::json results = nlohmann::json::object();
  nlohmann::json inputs = nlohmann::json::array();
  std::string html;
};

StageOutput run_vessel_stage(const Study& study, const Mesh& mesh, ReportDirectory& report, RunSummary& summary);
// The spectrum a study asks for.
SpectrumPtr requested_spectrum(const SpectrumRequest& request);

// The long-term statistics' settings of the study's [environment] and [statistics]: spectrum
// family, spreading and, when a file gives them, the heading probabilities (else empty: each
// RAO's own, uniform_headings).
LongTermSetup long_term_setup(const Study& study);
// The speed probabilities of [statistics] 'speeds', else the given speeds equally likely.
std::vector<WeightedValue> speed_probabilities(const Study& study, const std::vector<Real>& speeds_kn);

// The panel solver's options of the study's [hydrodynamics] and [hydrostatics].
BemOptions bem_options(const Study& study);

// The study's generalised modes (none without [modes]).
std::vector<GeneralizedMode> study_modes(const Study& study);

// Fills `database` with the solved (or cached) database, panel potentials included.
StageOutput run_hydrodynamics_stage(const Study& study, const Mesh& mesh, ReportDirectory& report, const RunSummary& summary,
                                    const RunOptions& options, HydroDatabase& database);
StageOutput run_response_stage(const Study& study, const Mesh& mesh, const HydroDatabase& database, const RunSummary& summary,
                               ReportDirectory& report);
StageOutput run_environment_stage(const Study& study, ReportDirectory& report);

inline std::string format_number(double v, int digits = 6) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

inline nlohmann::json input_record(const std::filesystem::path& file, const std::string& role) {
  return {{"path", file.string()}, {"sha256", sha256_of_file(file)}, {"role", role}};
}

// An HTML table from a header and rows of cells (already formatted).
inline std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string s = "<table><tr>";
  for (const auto& h : header) s += "<th>" + html_escape(h) + "</th>";
  s += "</tr>\n";
  for (const auto& row : rows) {
    s += "<tr>";
    for (const auto& c : row) s += "<td>" + html_escape(c) + "</td>";
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

}  // namespace seaload::detail
