// Machine-readable results (JSON), shared by `seaload mesh info`, `seaload hydrostatics` and reports.
#pragma once
#include <nlohmann/json.hpp>

#include "seaload/hydrostatics/hydrostatics.hpp"
#include "seaload/hydrostatics/mass.hpp"
#include "seaload/mesh/operations.hpp"

namespace seaload {

nlohmann::json to_json(const Mat6& m);  // rows
nlohmann::json to_json(const Vec3& v);
nlohmann::json hydrostatics_json(const Hydrostatics& h);  // volume, centre_of_buoyancy, ..., restoring_matrix
nlohmann::json mesh_quality_json(const MeshQuality& q);
nlohmann::json stability_json(const Stability& s, const MassProperties& mass);

}  // namespace seaload
