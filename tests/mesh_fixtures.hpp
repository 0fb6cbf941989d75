// Meshes the tests build again and again.
#pragma once
#include <vector>

#include "seaload/mesh/generators.hpp"
#include "seaload/mesh/mesh.hpp"

namespace seaload::test {

// A box barge L x B x T (m) centred on the origin, panels of edge `panel_size`.
inline Mesh box_mesh(Real length, Real beam, Real draft, Real panel_size) {
  BoxParameters p;
  p.length = length;
  p.beam = beam;
  p.draft = draft;
  MeshDensity d;
  d.panel_size = panel_size;
  return generate_box(p, d);
}

// A vertical cylinder of radius 1 standing on the sea bed at depth h: its wall alone (the sea bed
// closes it), about `panels` panels before the bottom is dropped.
inline Mesh bottom_mounted_cylinder_wall(Real depth, int panels) {
  CylinderParameters p;
  p.draft = depth;
  MeshDensity d;
  d.target_panels = panels;
  Mesh m = generate_cylinder(p, d);
  std::vector<Face> wall;
  for (const Face& f : m.faces)
    if (panel_geometry(m, f).normal.z() > -0.9) wall.push_back(f);
  m.faces = wall;
  return m;
}

}  // namespace seaload::test
