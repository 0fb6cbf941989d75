// Study files (TOML, schema version 1): what vessel to analyse and how. load_study() validates
// everything up front; errors read "FILE:LINE:COL: message" and name the valid keys or range.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/generators.hpp"

namespace seaload {

constexpr int study_schema_version = 1;

// The vessel's mass model as the study gives it; the mass may be left to equal rho * volume.
struct MassModel {
  std::optional<Real> mass;              // kg
  Vec3 centre_of_gravity = Vec3::Zero();
  Mat3 inertia_about_cog = Mat3::Zero();
  std::optional<Vec3> radii_of_gyration; // m, about the CoG; sets the inertia once the mass is known
  std::vector<MassItem> items;           // when given, the totals come from them
};

struct VesselDefinition {
  std::string name;
  std::filesystem::path mesh_file;  // absolute; empty when the mesh is generated
  std::string generator;            // "", "sphere", "cylinder", "box" or "swath"
  SphereParameters sphere;
  CylinderParameters cylinder;
  BoxParameters box;
  SwathParameters swath;
  MeshDensity density;
  std::optional<MassModel> mass;
};

struct Study {
  std::filesystem::path file;
  std::string name;
  std::string description;
  VesselDefinition vessel;
  HydrostaticsOptions hydrostatics;
  bool reference_point_given = false;  // otherwise the CoG (or the origin without a mass model)
  nlohmann::json settings;             // every setting as resolved, defaults included
};

Study load_study(const std::filesystem::path& file);

}  // namespace seaload
