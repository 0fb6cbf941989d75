#include "seaload/study/runner.hpp"

#include <chrono>
#include <ctime>
#include <iomanip>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/core/version.hpp"
#include "seaload/mesh/io.hpp"
#include "study/stages.hpp"

namespace fs = std::filesystem;

namespace seaload {

Mesh build_vessel_mesh(const VesselDefinition& v) {
  if (!v.mesh_file.empty()) return read_mesh_file(v.mesh_file);
  if (v.generator == "sphere") return generate_sphere(v.sphere, v.density);
  if (v.generator == "cylinder") return generate_cylinder(v.cylinder, v.density);
  if (v.generator == "box") return generate_box(v.box, v.density);
  if (v.generator == "swath") return generate_swath(v.swath, v.density).mesh;
  throw InputError("the vessel has neither a mesh file nor a generator");
}

MassProperties resolve_mass(const MassModel& model, const Hydrostatics& h) {
  MassProperties m;
  m.mass = model.mass.value_or(h.water.density * h.volume);
  m.centre_of_gravity = model.centre_of_gravity;
  m.inertia_about_cog = model.radii_of_gyration ? inertia_from_radii_of_gyration(m.mass, *model.radii_of_gyration)
                                                : model.inertia_about_cog;
  return m;
}

namespace detail {

void StudyContext::input(const fs::path& file, const std::string& role) {
  inputs.push_back({{"path", file.string()}, {"sha256", sha256_of_file(file)}, {"role", role}});
}

}  // namespace detail

namespace {

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::ostringstream s;
  s << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return s.str();
}

// The stages a study has, in data-flow order, by name.
struct Stage {
  const char* name;
  void (*run)(detail::StudyContext&);
};
std::vector<Stage> stages_of(const Study& st) {
  std::vector<Stage> stages;
  if (st.vessel) stages.push_back({"vessel", detail::run_vessel_stage});
  if (st.environment) stages.push_back({"environment", detail::run_environment_stage});
  if (st.modes || st.structure) stages.push_back({"structure", detail::run_structure_stage});
  if (st.vessel && st.hydrodynamics) stages.push_back({"hydrodynamics", detail::run_hydrodynamics_stage});
  if (st.vessel && st.hydrodynamics && st.responses) stages.push_back({"responses", detail::run_response_stage});
  if (st.statistics) stages.push_back({"statistics", detail::run_statistics_stage});
  if (st.design) stages.push_back({"design", detail::run_design_stage});
  if (st.operability) stages.push_back({"operability", detail::run_operability_stage});
  if (!st.searches.empty()) stages.push_back({"search", detail::run_search_stage});
  return stages;
}

// summary.json: the build, the date, the inputs with their hashes, the settings and the results.
void write_summary(const detail::StudyContext& ctx, const std::string& date) {
  const nlohmann::json doc = {{"seaload_version", version()}, {"git_commit", git_commit()}, {"date", date},
                              {"inputs", ctx.inputs},        {"settings", ctx.study.settings}, {"results", ctx.results}};
  write_file_atomically(ctx.report.file("summary.json"), [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
}

}  // namespace

RunSummary run_study(const Study& st, const RunOptions& options) {
  RunSummary summary;
  summary.report_dir = options.output_dir.empty() ? fs::path("reports") / st.name : options.output_dir;
  ReportDirectory report(summary.report_dir);
  const std::string date = utc_now();
  const std::string title = st.vessel ? st.vessel->name + " — " + st.name : st.name;
  ReportPage page(title);  // the stages' detail sections
  detail::StudyContext ctx(st, options, report, page);
  ctx.input(st.file, "study");
  const auto stages = stages_of(st);
  Progress progress("study stages done", static_cast<int>(stages.size()) + 1);
  for (const Stage& stage : stages) {
    const auto t0 = std::chrono::steady_clock::now();
    stage.run(ctx);
    ctx.results["stage_seconds"][stage.name] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    progress.step();
  }
  if (!st.checks.empty()) {
    summary.checks = static_cast<int>(st.checks.size());
    summary.failed_checks = detail::run_checks_stage(ctx);
  }
  if (!st.variants.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    const int failed = detail::run_sweep_stage(ctx);
    ctx.results["stage_seconds"]["sweep"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const Study& v : st.variants) summary.checks += static_cast<int>(v.checks.size());
    summary.failed_checks += failed;
  }
  write_summary(ctx, date);
  ReportPage front(title);
  if (!st.description.empty()) front.paragraph(HtmlText(st.description));
  front.paragraph(HtmlText("seaload " + std::string(version()) + " (commit " + git_commit() + "), " + date + ". Study file: ")
                  << html_code(st.file.filename().string()) << "; all settings, input files with their SHA-256 and the results in "
                  << html_link("summary.json", "summary.json") << ".");
  detail::write_front_page(ctx, front);
  front.append(page);
  front.write(report.file("index.html"));
  report.commit();
  progress.step();
  summary.hydrostatics = ctx.hydrostatics;
  summary.stability = ctx.stability;
  summary.panels = ctx.mesh ? static_cast<int>(ctx.mesh->faces.size()) : 0;
  return summary;
}

}  // namespace seaload
