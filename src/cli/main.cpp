// seaload: design loads, motions and sea-state statistics for ships, from hull and mass model.
// Exit status: 0 success, 2 bad input (message on stderr), 1 internal failure, 3 a study's
// [[checks]] failed (its report written).
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/progress.hpp"
#include "seaload/core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"seaload: hydrodynamic loads, motions and wave statistics for ship design"};
  app.set_version_flag("--version", std::string("seaload ") + seaload::version() + " (" + seaload::git_commit() + ")");
  app.add_flag_function(
         "-q,--quiet", [](std::int64_t) { seaload::Progress::set_quiet(true); },
         "No progress or information messages on stderr")
      ->trigger_on_parse();
  app.fallthrough();  // global options may follow the subcommand
  app.require_subcommand(1);
  seaload::cli::add_mesh_commands(app);
  seaload::cli::add_hydrostatics_command(app);
  seaload::cli::add_environment_commands(app);
  seaload::cli::add_longterm_command(app);
  seaload::cli::add_solve_command(app);
  seaload::cli::add_export_command(app);
  seaload::cli::add_modes_command(app);
  seaload::cli::add_run_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const seaload::cli::ChecksFailed& e) {
    std::cerr << "checks: " << e.what() << "\n";
    return 3;
  } catch (const seaload::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
