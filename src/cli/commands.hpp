// The `seaload` subcommands; each registers itself on the app and runs from its callback.
#pragma once
#include <CLI/CLI.hpp>

namespace seaload::cli {

void add_mesh_commands(CLI::App& app);
void add_hydrostatics_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_environment_commands(CLI::App& app);  // spectrum, contour, fit
void add_longterm_command(CLI::App& app);
void add_solve_command(CLI::App& app);
void add_export_command(CLI::App& app);  // databases in other programs' formats
}  // namespace seaload::cli
