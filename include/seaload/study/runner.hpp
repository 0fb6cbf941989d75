// Runs a study's stages (mesh and hydrostatics, hydrodynamics, environment and statistics) and
// writes its report folder atomically.
#pragma once
#include <filesystem>
#include <optional>

#include "seaload/study/study.hpp"

namespace seaload {

struct RunOptions {
  std::filesystem::path output_dir;  // empty: reports/<study name> under the current folder
  std::filesystem::path cache_dir;   // solved hydrodynamic databases by content hash; empty: no cache
};

struct RunSummary {
  std::filesystem::path report_dir;
  std::optional<Hydrostatics> hydrostatics;  // when the study has a vessel
  std::optional<Stability> stability;
  int panels = 0;
  int checks = 0, failed_checks = 0;  // [[checks]]
};

// The vessel's wetted-surface mesh, read from its file or generated.
Mesh build_vessel_mesh(const VesselDefinition& vessel);

// Mass properties from the study's mass model; a missing mass is rho times the displaced volume.
MassProperties resolve_mass(const MassModel& model, const Hydrostatics& hydrostatics);

RunSummary run_study(const Study& study, const RunOptions& options);

}  // namespace seaload
