// seaload run STUDY.toml [-o DIR] [--cache-dir DIR | --no-cache]
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/study/runner.hpp"

namespace seaload::cli {

namespace {

std::filesystem::path default_cache_dir() {
  if (const char* d = std::getenv("SEALOAD_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::filesystem::path(d) / "seaload";
  if (const char* d = std::getenv("HOME"); d && *d) return std::filesystem::path(d) / ".cache" / "seaload";
  return {};
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto cache = std::make_shared<std::string>();
  auto no_cache = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("run", "Run a study file and write its report");
  cmd->add_option("STUDY", *file, "Study file (TOML, seaload_study = 1)")->required();
  cmd->add_option("-o,--output", *out, "Report folder (default: reports/<study name>)");
  cmd->add_option("--cache-dir", *cache,
                  "Where solved hydrodynamic databases are kept (default: $SEALOAD_CACHE_DIR, else $XDG_CACHE_HOME/seaload, "
                  "else ~/.cache/seaload)");
  cmd->add_flag("--no-cache", *no_cache, "Solve again and keep nothing");
  cmd->callback([=] {
    const Study study = load_study(*file);
    RunOptions options;
    options.output_dir = *out;
    if (!*no_cache) options.cache_dir = !cache->empty() ? std::filesystem::path(*cache) : default_cache_dir();
    const RunSummary summary = run_study(study, options);
    std::cout << "report: " << (summary.report_dir / "index.html").string() << "\n";
    if (summary.failed_checks > 0)
      throw ChecksFailed(std::to_string(summary.failed_checks) + " of " + std::to_string(summary.checks) +
                         " checks failed (see the report's Checks)");
  });
}

}  // namespace seaload::cli
