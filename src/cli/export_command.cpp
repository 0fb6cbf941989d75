// seaload export DATABASE --wamit -o STEM [--ulen L]
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/hydrodb/hydrodb.hpp"

namespace seaload::cli {

void add_export_command(CLI::App& app) {
  struct Options {
    std::string database, stem;
    double ulen = 1.0;
    bool wamit = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("export", "Write a hydrodynamic database in another program's format");
  cmd->add_option("DATABASE", o->database, "hydrodb.nc (ours or Capytaine's)")->required();
  cmd->add_flag("--wamit", o->wamit, "WAMIT's numeric output: STEM.1, STEM.3, STEM.hst")->required();
  cmd->add_option("--ulen", o->ulen, "WAMIT's length scale ULEN, m")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("-o,--output", o->stem, "Output path without extension (STEM)")->required();
  cmd->callback([o] {
    const HydroDatabase db = read_hydrodb_netcdf(o->database);
    write_wamit(o->stem, db, o->ulen);
    std::cout << "wrote " << o->stem << ".1, .3" << (db.hydrostatic_stiffness.size() ? ", .hst" : "") << "\n";
  });
}

}  // namespace seaload::cli
