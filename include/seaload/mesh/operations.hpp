// Mesh clean-up and checks: merging, clipping at the waterline, normal orientation,
// symmetry, watertightness and panel quality.
#pragma once
#include <string>
#include <vector>

#include "seaload/mesh/mesh.hpp"

namespace seaload {

// Merges vertices closer than `tolerance` (default: 1e-6 of the bounding-box diagonal),
// drops faces that collapse and vertices no face uses.
void merge_duplicate_vertices(Mesh& mesh, Real tolerance = -1);

// Cuts the mesh at z = 0, keeping the immersed part: panels above are removed, panels crossing
// the waterline are split there; panels lying in z = 0 become lid panels. Returns the number of
// panels that were split or removed.
int clip_at_waterline(Mesh& mesh);

// Makes the corner order of neighbouring panels consistent and each connected part's normals
// point into the fluid (positive enclosed volume). Returns the number of panels flipped.
int orient_normals(Mesh& mesh);

// Volume enclosed by the wetted panels and the waterplane, the integral of z n_z (m^3).
Real enclosed_volume(const Mesh& mesh);

// Symmetry of a full mesh about the planes x = 0 and y = 0 (every panel has a mirror twin).
Symmetry detect_symmetry(const Mesh& mesh);

// Keeps the half (y >= 0) and/or quarter (x >= 0) of a symmetric full mesh and sets the flags.
// InputError if the mesh is not symmetric that way or a panel straddles a plane.
Mesh keep_symmetric_part(const Mesh& mesh, Symmetry planes);

// Appends the mirror images implied by the symmetry flags and clears them (a full mesh).
Mesh expand_symmetry(const Mesh& mesh);

// Adds interior free-surface (lid) panels inside each waterline loop of a full wetted mesh that
// has none: rings from each waterline vertex to its projection on the waterplane's core (its
// centroid, or a segment along the long axis of an elongated waterplane), twice the waterline
// spacing apart, normals up. InputError when a waterplane is not convex enough for that.
void add_waterline_lid(Mesh& mesh);

// Edges used by one panel only, away from the waterline and the stored symmetry planes: holes
// in the wetted surface closed by the waterplane. Empty when watertight.
struct OpenEdge {
  Vec3 a, b;
};
std::vector<OpenEdge> open_edges(const Mesh& mesh);

// Throws InputError naming `source` and the first hole when open_edges() is not empty.
void require_watertight(const Mesh& mesh, const std::string& source);

// Non-finite coordinates or degenerate (zero-area) panels: InputError naming `source`.
void require_valid_panels(const Mesh& mesh, const std::string& source);

// Two panels on the same corners (after merging vertices): InputError naming `source` and both.
void require_distinct_panels(const Mesh& mesh, const std::string& source);

struct MeshQuality {
  int panels = 0, triangles = 0, quads = 0, lid_panels = 0;
  Real min_area = 0, max_area = 0, median_area = 0;
  Real min_aspect_ratio = 0, max_aspect_ratio = 0;
  Real max_warp = 0;  // m
  int components = 0;  // connected parts (a SWATH has two hulls)
};
MeshQuality mesh_quality(const Mesh& mesh);

// The whole preparation a mesh read from a file goes through: validity, merging, clipping,
// orientation (a warning when normals were flipped) and, when `require_closed`, watertightness.
// `source` names the file in messages.
struct PreparationReport {
  int panels_clipped = 0;   // split at, removed above, or moved to the lid from the waterline
  int normals_flipped = 0;  // panels whose normals pointed into the body
  std::vector<OpenEdge> open_edges;
};
PreparationReport prepare_wetted_mesh(Mesh& mesh, const std::string& source, bool require_closed = true);

}  // namespace seaload
