// CalculiX decks of uniform beams for the structure tests: B32 elements along x from x0 to
// x0 + length at height z, a solid rectangular section (width b along y, height h along z), steel-
// like material unless given.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

namespace seaload::test {

struct BeamDeck {
  double length = 10, x0 = 0, z = 0;
  int elements = 40;
  double width = 0.2, height = 0.1;  // along y, along z
  double youngs_modulus = 2.1e11, poisson = 0.3, density = 7850;
  std::string extra;  // cards appended (supports, masses)

  double area() const { return width * height; }
  double second_moment_z() const { return width * height * height * height / 12; }  // bending in the x-z plane
  double mass_per_length() const { return density * area(); }
  int node_count() const { return 2 * elements + 1; }
};

inline void write_beam_deck(const std::filesystem::path& file, const BeamDeck& d) {
  std::ofstream o(file);
  o << "** uniform beam, " << d.elements << " B32 elements\n*NODE, NSET=NALL\n";
  for (int i = 0; i < d.node_count(); ++i) o << i + 1 << ", " << d.x0 + d.length * i / (2.0 * d.elements) << ", 0, " << d.z << "\n";
  o << "*ELEMENT, TYPE=B32, ELSET=EBEAM\n";
  for (int e = 0; e < d.elements; ++e) o << e + 1 << ", " << 2 * e + 1 << ", " << 2 * e + 2 << ", " << 2 * e + 3 << "\n";
  o << "*MATERIAL, NAME=STEEL\n*ELASTIC\n" << d.youngs_modulus << ", " << d.poisson << "\n*DENSITY\n" << d.density << "\n";
  // First section dimension along the 1-direction (here y), the second along 2 = t x n1 (here z).
  o << "*BEAM SECTION, ELSET=EBEAM, MATERIAL=STEEL, SECTION=RECT\n" << d.width << ", " << d.height << "\n0, 1, 0\n" << d.extra;
}

}  // namespace seaload::test
