// The `seaload` subcommands; each registers itself on the app and runs from its callback.
#pragma once
#include <CLI/CLI.hpp>
#include <stdexcept>

namespace seaload::cli {

// A study ran and wrote its report, but some of its [[checks]] failed: exit status 3.
class ChecksFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void add_mesh_commands(CLI::App& app);
void add_hydrostatics_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_environment_commands(CLI::App& app);  // spectrum, contour, fit
void add_longterm_command(CLI::App& app);
void add_solve_command(CLI::App& app);
void add_export_command(CLI::App& app);  // databases in other programs' formats
void add_modes_command(CLI::App& app);   // the dry structure's modes by CalculiX
void add_modes_command(CLI::App& app);   // the dry structure's modes by CalculiX
}  // namespace seaload::cli
