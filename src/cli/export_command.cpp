// seaload export DATABASE --wamit -o STEM [--ulen L]
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/hydrodb/hydrodb.hpp"

namespace seaload::cli {

void add_export_command(CLI::App& app) {
  auto database = std::make_shared<std::string>(), stem = std::make_shared<std::string>();
  auto ulen = std::make_shared<double>(1.0);
  auto wamit = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("export", "Write a hydrodynamic database in another program's format");
  cmd->add_option("DATABASE", *database, "hydrodb.nc (ours or Capytaine's)")->required();
  cmd->add_flag("--wamit", *wamit, "WAMIT's numeric output: STEM.1, STEM.3, STEM.hst")->required();
  cmd->add_option("--ulen", *ulen, "WAMIT's length scale ULEN, m")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("-o,--output", *stem, "Output path without extension (STEM)")->required();
  // Every option's storage lives with the callback (the --wamit flag too, which it does not read).
  cmd->callback([database, stem, ulen, wamit] {
    const HydroDatabase db = read_hydrodb_netcdf(*database);
    write_wamit(*stem, db, *ulen);
    std::cout << "wrote " << *stem << ".1, .3" << (db.hydrostatic_stiffness.size() ? ", .hst" : "") << "\n";
  });
}

}  // namespace seaload::cli
