// CalculiX's files as seaload reads them: the input deck (its *INCLUDEs inlined, each line
// remembering where it came from; its nodes and elements), the .dat file's eigenvalue table and
// total mass, and the ASCII .frd results file (nodes, elements, DISP and STRESS blocks). Formats
// from the CalculiX manual (ccx 2.20: input deck format, section 6; results format in the
// CalculiX GraphiX manual, "Result Format").
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "seaload/core/errors.hpp"
#include "seaload/structure/calculix.hpp"

namespace seaload::detail {

struct DeckLine {
  std::string text;
  SourceLocation origin;  // file and line in the user's files
};

// The deck with its *INCLUDE, INPUT=... files inlined (relative to the including file). InputError
// for a missing include or a *STEP (the deck holds the model; seaload adds the step).
std::vector<DeckLine> expand_deck(const std::filesystem::path& deck);

struct DeckModel {
  std::vector<int> node_id;
  std::vector<Vec3> node_position;
  std::vector<StructuralElement> elements;  // nodes as indices into node_id
};

// The *NODE and *ELEMENT blocks of an expanded deck. InputError at the line of a malformed card or
// of an element naming an undefined node.
DeckModel read_deck_model(const std::vector<DeckLine>& deck);

// The deck's line that ccx quotes as a "card image" (upper case, blanks removed), if any.
const DeckLine* find_card(const std::vector<DeckLine>& deck, const std::string& card_image);

struct DatResults {
  std::vector<Real> eigenvalue;  // omega^2, (rad/s)^2
  Real total_mass = 0;           // kg (ccx's total effective mass, x component)
};

DatResults read_dat(const std::filesystem::path& file);

struct FrdResults {
  std::map<int, Vec3> node;                       // result nodes by number
  std::map<int, std::vector<int>> element;        // element number -> its result nodes
  std::vector<std::map<int, Vec3>> displacement;  // per mode (DISP blocks in order)
  std::vector<std::map<int, Vec6>> stress;        // per mode (STRESS blocks in order)
};

FrdResults read_frd(const std::filesystem::path& file);

}  // namespace seaload::detail
