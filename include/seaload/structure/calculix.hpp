// The dry structure's natural modes from CalculiX (ccx, Debian package calculix-ccx): seaload
// appends a *FREQUENCY step to the user's deck (beams, shells, solids, point masses; SI units),
// runs ccx in a run folder and reads its .dat (eigenvalues, total mass) and .frd (mode shapes
// and nodal stresses). ccx normalises the eigenvectors to unit generalised mass (phi^T M phi = 1),
// so each mode's generalised mass is 1 and its stiffness omega^2 (Bishop & Price, "Hydroelasticity
// of Ships", 1979, ch. 4).
//
// ccx expands beam and shell elements into 3D bricks and writes its results at the bricks' nodes.
// At the deck's own nodes seaload takes: for a beam node, the rigid motion of its cross-section
// (translation and rotation, least squares over the section's brick nodes); for a shell node, that
// of its normal through the thickness (the mid-surface's translation and the rotation about the
// in-plane axes; none about the normal); for solids and point masses the node's own result.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seaload/core/region.hpp"
#include "seaload/core/types.hpp"

namespace seaload {

struct ModeRequest {
  int distortion_modes = 4;                // after the six rigid-body modes
  std::optional<Real> max_frequency_rad_s;  // modes above it are not computed
  bool free_free = true;                   // false: a supported structure, no rigid-body modes expected
};

struct DryMode {
  Real natural_frequency = 0;  // rad/s; negative for ccx's slightly negative rigid-body eigenvalues
  bool rigid = false;
  std::vector<Vec3> translation;  // at the deck's nodes (DryModes::node_position), m per unit modal amplitude
  std::vector<Vec3> rotation;     // rad per unit modal amplitude; zero where the node has none (solids; shells about their normal)
  std::vector<Vec6> stress;       // at ccx's result nodes: sxx, syy, szz, txy, tyz, tzx in Pa per unit amplitude
  // At the deck's beam nodes (zero elsewhere), ccx's section forces in the section's axes: shear
  // along n1 and n2, the normal force, the moments about n1, n2 and the axis (N, N m per unit
  // amplitude); empty for rigid-body modes, without beams, or where ccx's second run disagreed.
  std::vector<Vec6> beam_section;
};

enum class StructuralElementKind { beam, shell, solid, point };

struct StructuralElement {
  int id = 0;
  std::string type;  // ccx's element type, e.g. B32, S8R, C3D20, MASS
  StructuralElementKind kind = StructuralElementKind::solid;
  std::vector<size_t> nodes;  // indices into DryModes::node_position
  Vec3 beam_direction = Vec3::Zero();  // beams: their section's 1-direction n1 (*BEAM SECTION)
  // Beams and shells: per node, the brick nodes ccx expanded it into for this element (indices
  // into DryModes::result_position).
  std::vector<std::vector<size_t>> result_nodes;
};

struct DryModes {
  std::vector<int> node_id;  // the deck's node numbers
  std::vector<Vec3> node_position;
  std::vector<StructuralElement> elements;
  std::vector<Vec3> result_position;  // ccx's result nodes (the expanded 3D model), where stresses are
  Real total_mass = 0;                // kg: free-free, from the rigid-body modes; else ccx's total effective mass
  std::vector<DryMode> modes;         // by increasing frequency: the rigid-body ones first
  std::filesystem::path run_folder;   // deck.inp, deck.dat, deck.frd, ccx.log; section_forces/ with beams
};

// Runs ccx on `deck` in `run_folder` (created; its deck.inp is the user's deck with the step
// appended). InputError with ccx's message (and the deck's line where ccx names a card) when ccx
// fails, when ccx is not installed (naming the package), when a free-free structure does not give
// exactly six rigid-body modes, or when no distortion mode lies in range.
DryModes run_calculix_modes(const std::filesystem::path& deck, const ModeRequest& request, const std::filesystem::path& run_folder);

// The displacement of mode `mode` at each point (panel centroids): a point moves with the nearest
// element it lies alongside (its foot on the element, not beyond an end or a free edge) within
// `max_distance`, else with the nearest. Next to a beam it moves rigidly with the cross-section
// there (the nodes' translation and rotation interpolated along the beam axis,
// u + theta x (p - axis point)); next to a shell, with the shell's translation interpolated
// linearly over the element's corners. InputError naming the first point farther than
// `max_distance` from every beam and shell element.
std::vector<Vec3> mode_displacement_at(const DryModes& modes, size_t mode, const std::vector<Vec3>& points, Real max_distance);

// The load each mode carries across `plane` through the structure's beams and shells (Bishop &
// Price's modal section loads: the cut loads are sum_r p_r of them): on the part the plane's
// normal points to, within `bounds`, from the rest, about `moment_point`. A beam's are ccx's
// section forces where the plane crosses it. Over a shell's section F = -Int sigma n dA,
// M = -Int (x - point) x sigma n dA: through each shell's thickness the stress is membrane plus
// bending (linear, fitted to its brick nodes), linear along the elements' edges between their
// corners, and Simpson's rule along the section. Per mode (the rigid-body ones carry none).
// InputError when the plane crosses no beam or shell.
std::vector<Vec6> modal_section_loads(const DryModes& modes, const HalfSpace& plane, const std::vector<HalfSpace>& bounds, const Vec3& moment_point);

}  // namespace seaload
