// seaload modes DECK.inp [--count N] [--max-frequency W] -o DIR: the dry structure's free-free
// natural modes by CalculiX (DIR/modes.csv, DIR/mode_shapes.csv, DIR/modes.vtk; ccx's run in DIR/ccx).
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/structure/calculix.hpp"
#include "seaload/structure/modes_files.hpp"

namespace seaload::cli {

namespace fs = std::filesystem;

void add_modes_command(CLI::App& app) {
  struct Options {
    std::string deck, out;
    int count = 4;
    double max_frequency = 0;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("modes", "The dry structure's free-free natural modes by CalculiX (ccx)");
  cmd->add_option("DECK", o->deck, "CalculiX input deck of the structure: nodes, elements, materials, sections (SI), no *STEP")->required();
  cmd->add_option("--count", o->count, "Distortion modes after the six rigid-body ones")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--max-frequency", o->max_frequency, "Leave out modes above this, rad/s")->check(CLI::PositiveNumber);
  cmd->add_option("-o,--output", o->out, "Output folder")->required();
  cmd->callback([o] {
    ModeRequest request;
    request.distortion_modes = o->count;
    if (o->max_frequency > 0) request.max_frequency_rad_s = o->max_frequency;
    std::error_code ec;
    fs::create_directories(o->out, ec);
    if (ec) throw InputError("cannot create the output folder '" + o->out + "': " + ec.message());
    const DryModes modes = run_calculix_modes(o->deck, request, fs::path(o->out) / "ccx");
    write_modes_csv(fs::path(o->out) / "modes.csv", modes);
    write_mode_shapes_csv(fs::path(o->out) / "mode_shapes.csv", modes);
    write_modes_vtk(fs::path(o->out) / "modes.vtk", modes);
    std::printf("mode  natural frequency (rad/s)\n");
    for (size_t m = 0; m < modes.modes.size(); ++m)
      std::printf("%4zu  %s\n", m + 1, modes.modes[m].rigid ? "rigid body" : std::to_string(modes.modes[m].natural_frequency).c_str());
    std::cout << "total mass " << modes.total_mass << " kg; wrote " << (fs::path(o->out) / "modes.csv").string()
              << ", mode_shapes.csv, modes.vtk and ccx's run in " << (fs::path(o->out) / "ccx").string() << "\n";
  });
}

}  // namespace seaload::cli
