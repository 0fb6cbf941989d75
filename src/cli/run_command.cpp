// seaload run STUDY.toml [-o DIR]
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/study/runner.hpp"

namespace seaload::cli {

void add_run_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("run", "Run a study file and write its report");
  cmd->add_option("STUDY", *file, "Study file (TOML, seaload_study = 1)")->required();
  cmd->add_option("-o,--output", *out, "Report folder (default: reports/<study name>)");
  cmd->callback([=] {
    const Study study = load_study(*file);
    RunOptions options;
    options.output_dir = *out;
    const RunSummary summary = run_study(study, options);
    std::cout << "report: " << (summary.report_dir / "index.html").string() << "\n";
  });
}

}  // namespace seaload::cli
