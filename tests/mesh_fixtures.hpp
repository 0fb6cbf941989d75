// Meshes the tests build again and again.
#pragma once
#include "seaload/mesh/generators.hpp"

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

}  // namespace seaload::test
