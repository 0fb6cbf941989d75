// The dry modes as files: the modes table, the shapes at the deck's nodes, and the structure as
// VTK (ParaView: its elements, one displacement vector field per mode). Written atomically.
#pragma once
#include <filesystem>

#include "seaload/structure/calculix.hpp"

namespace seaload {

// mode,natural_frequency_rad_s,generalized_mass,generalized_stiffness,rigid: one row per mode
// (mass-normalised: generalised mass 1, stiffness omega^2; rigid-body modes 0 and "true").
void write_modes_csv(const std::filesystem::path& file, const DryModes& modes);

// mode,node,x,y,z,ux,uy,uz,rx,ry,rz: the shapes at the deck's nodes, m and rad per unit amplitude.
void write_mode_shapes_csv(const std::filesystem::path& file, const DryModes& modes);

// Legacy VTK polydata: the deck's nodes, its beams as lines and shells as polygons, and per mode
// a point vector field mode_N (translation per unit amplitude).
void write_modes_vtk(const std::filesystem::path& file, const DryModes& modes);

}  // namespace seaload
