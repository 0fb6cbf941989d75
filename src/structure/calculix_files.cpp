// Readers of CalculiX's deck, .dat and .frd files (see calculix_files.hpp).
#include "structure/calculix_files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "seaload/core/parse.hpp"

namespace seaload::detail {

namespace fs = std::filesystem;

namespace {

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(trimmed(f));
  if (!line.empty() && line.back() == ',') out.pop_back();  // a trailing comma continues the card
  return out;
}

// A keyword card "*NAME, KEY=VALUE, ...": its upper-case name and parameters (keys upper case).
struct Keyword {
  std::string name;
  std::map<std::string, std::string> parameters;
};

bool is_keyword(const std::string& line) { return line.size() > 1 && line[0] == '*' && line[1] != '*'; }
bool is_comment(const std::string& line) { return line.rfind("**", 0) == 0; }

Keyword keyword_of(const std::string& line) {
  const std::vector<std::string> f = fields(trimmed(line).substr(1));
  Keyword k;
  k.name = f.empty() ? "" : upper(f[0]);
  for (size_t i = 1; i < f.size(); ++i) {
    const size_t eq = f[i].find('=');
    k.parameters[upper(trimmed(f[i].substr(0, eq)))] = eq == std::string::npos ? "" : trimmed(f[i].substr(eq + 1));
  }
  return k;
}

void expand_into(const fs::path& file, std::vector<DeckLine>& out, int depth) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read the CalculiX deck", {file.string()});
  if (depth > 10) throw InputError("*INCLUDE nested more than 10 deep", {file.string()});
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const SourceLocation here{file.string(), number};
    if (is_keyword(line)) {
      const Keyword k = keyword_of(line);
      if (k.name == "INCLUDE") {
        const auto input = k.parameters.find("INPUT");
        if (input == k.parameters.end() || input->second.empty()) throw InputError("*INCLUDE needs INPUT=FILE", here);
        fs::path included = input->second;
        if (included.is_relative()) included = file.parent_path() / included;
        if (!fs::exists(included)) throw InputError("*INCLUDE names '" + input->second + "', which does not exist", here);
        expand_into(included, out, depth + 1);
        continue;
      }
      if (k.name == "STEP")
        throw InputError("the deck must hold the structural model only, without *STEP: seaload adds the *FREQUENCY step", here);
    }
    out.push_back({line, here});
  }
}

// Nodes per element of ccx's element types seaload maps from, and their kind.
struct ElementType {
  const char* name;
  int nodes;
  StructuralElementKind kind;
};
constexpr ElementType element_types[] = {
    {"B31", 2, StructuralElementKind::beam},    {"B31R", 2, StructuralElementKind::beam},  {"B32", 3, StructuralElementKind::beam},
    {"B32R", 3, StructuralElementKind::beam},   {"S3", 3, StructuralElementKind::shell},   {"S4", 4, StructuralElementKind::shell},
    {"S4R", 4, StructuralElementKind::shell},   {"S6", 6, StructuralElementKind::shell},   {"S8", 8, StructuralElementKind::shell},
    {"S8R", 8, StructuralElementKind::shell},   {"C3D4", 4, StructuralElementKind::solid}, {"C3D6", 6, StructuralElementKind::solid},
    {"C3D8", 8, StructuralElementKind::solid},  {"C3D8I", 8, StructuralElementKind::solid}, {"C3D8R", 8, StructuralElementKind::solid},
    {"C3D10", 10, StructuralElementKind::solid}, {"C3D15", 15, StructuralElementKind::solid}, {"C3D20", 20, StructuralElementKind::solid},
    {"C3D20R", 20, StructuralElementKind::solid}, {"MASS", 1, StructuralElementKind::point},
};

const ElementType* element_type(const std::string& name) {
  for (const ElementType& t : element_types)
    if (name == t.name) return &t;
  return nullptr;
}

int integer_field(const std::string& s, const SourceLocation& where, const char* what) {
  const Real v = parse_real(s, what);
  if (v != std::floor(v)) throw InputError(std::string("expected a whole number for the ") + what + ", found '" + s + "'", where);
  return static_cast<int>(v);
}

std::vector<Real> numbers_in(const std::string& line) {
  std::vector<Real> out;
  std::istringstream ss(line);
  for (std::string w; ss >> w;) {
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0') return {};
    out.push_back(v);
  }
  return out;
}

}  // namespace

std::vector<DeckLine> expand_deck(const fs::path& deck) {
  std::vector<DeckLine> out;
  expand_into(deck, out, 0);
  return out;
}

DeckModel read_deck_model(const std::vector<DeckLine>& deck) {
  DeckModel m;
  std::map<int, size_t> index;
  struct Pending {
    StructuralElement element;
    std::vector<int> node_numbers;
    SourceLocation where;
  };
  std::vector<Pending> pending;
  enum class Block { other, node, element, element_set, beam_section } block = Block::other;
  const ElementType* type = nullptr;
  std::string type_name, set_name;
  bool generate = false;
  int section_line = 0;
  std::map<std::string, std::vector<int>> element_sets;  // upper-case name -> element numbers
  std::vector<std::pair<std::string, Vec3>> beam_directions;  // *BEAM SECTION's ELSET and its n1
  for (size_t i = 0; i < deck.size(); ++i) {
    const DeckLine& line = deck[i];
    if (is_comment(line.text) || trimmed(line.text).empty()) continue;
    if (is_keyword(line.text)) {
      const Keyword k = keyword_of(line.text);
      block = k.name == "NODE"           ? Block::node
              : k.name == "ELEMENT"      ? Block::element
              : k.name == "ELSET"        ? Block::element_set
              : k.name == "BEAM SECTION" ? Block::beam_section
                                         : Block::other;
      const auto elset = k.parameters.find("ELSET");
      set_name = elset == k.parameters.end() ? "" : upper(elset->second);
      if (block == Block::element) {
        const auto t = k.parameters.find("TYPE");
        if (t == k.parameters.end() || t->second.empty()) throw InputError("*ELEMENT needs TYPE=...", line.origin);
        type_name = upper(t->second);
        type = element_type(type_name);
      }
      if ((block == Block::element_set || block == Block::beam_section) && set_name.empty())
        throw InputError("*" + k.name + " needs ELSET=...", line.origin);
      generate = k.parameters.count("GENERATE") > 0;
      section_line = 0;
      continue;
    }
    if (block == Block::element_set) {
      // Element numbers or set names; with GENERATE, first, last[, step].
      const std::vector<std::string> f = fields(trimmed(line.text));
      std::vector<int>& set = element_sets[set_name];
      if (generate) {
        if (f.size() < 2) throw InputError("expected 'first, last[, step]' after *ELSET, GENERATE, found '" + line.text + "'", line.origin);
        const int first = integer_field(f[0], line.origin, "element number"), last = integer_field(f[1], line.origin, "element number");
        const int step = f.size() > 2 ? integer_field(f[2], line.origin, "step") : 1;
        if (step < 1) throw InputError("the *ELSET, GENERATE step must be positive", line.origin);
        for (int e = first; e <= last; e += step) set.push_back(e);
        continue;
      }
      for (const std::string& entry : f) {
        if (entry.empty()) continue;
        const auto named = element_sets.find(upper(entry));
        if (named != element_sets.end() && !std::isdigit(static_cast<unsigned char>(entry[0]))) {
          set.insert(set.end(), named->second.begin(), named->second.end());
        } else {
          set.push_back(integer_field(entry, line.origin, "element number"));
        }
      }
      continue;
    }
    if (block == Block::beam_section) {
      // The dimensions, then the section's 1-direction n1 (ccx's default (0, 0, -1)).
      if (++section_line == 2) {
        const std::vector<std::string> f = fields(trimmed(line.text));
        if (f.size() < 3) throw InputError("expected the beam section's 1-direction 'n1x, n1y, n1z', found '" + line.text + "'", line.origin);
        Vec3 n1;
        for (long c = 0; c < 3; ++c) n1[c] = parse_real(f[static_cast<size_t>(c)], "direction");
        beam_directions.push_back({set_name, n1});
      }
      continue;
    }
    if (block == Block::node) {
      const std::vector<std::string> f = fields(trimmed(line.text));
      if (f.size() < 2 || f.size() > 4) throw InputError("expected a node card 'NUMBER, x, y, z', found '" + line.text + "'", line.origin);
      try {
        const int id = integer_field(f[0], line.origin, "node number");
        Vec3 x = Vec3::Zero();
        for (size_t c = 1; c < f.size(); ++c) x[static_cast<long>(c - 1)] = f[c].empty() ? 0.0 : parse_real(f[c], "node coordinate");
        if (!index.emplace(id, m.node_id.size()).second) throw InputError("node " + std::to_string(id) + " is defined twice", line.origin);
        m.node_id.push_back(id);
        m.node_position.push_back(x);
      } catch (const InputError& e) {
        throw InputError(e.message(), line.origin);
      }
    } else if (block == Block::element) {
      // The card continues over lines until it has all its nodes (known types) or while its lines
      // end with a comma (others).
      std::vector<std::string> f = fields(trimmed(line.text));
      bool continues = trimmed(line.text).back() == ',';
      while (i + 1 < deck.size() && (type ? static_cast<int>(f.size()) < 1 + type->nodes : continues)) {
        const std::string next = trimmed(deck[++i].text);
        const std::vector<std::string> more = fields(next);
        f.insert(f.end(), more.begin(), more.end());
        continues = !next.empty() && next.back() == ',';
      }
      if (f.size() < 2 || (type && static_cast<int>(f.size()) != 1 + type->nodes))
        throw InputError("expected an element card 'NUMBER, node, ...' with " + (type ? std::to_string(type->nodes) : std::string("its")) + " nodes of a " +
                             type_name + ", found '" + line.text + "'",
                         line.origin);
      Pending p;
      p.where = line.origin;
      try {
        p.element.id = integer_field(f[0], line.origin, "element number");
        for (size_t c = 1; c < f.size(); ++c) p.node_numbers.push_back(integer_field(f[c], line.origin, "node number"));
      } catch (const InputError& e) {
        throw InputError(e.message(), line.origin);
      }
      p.element.type = type_name;
      p.element.kind = type ? type->kind : StructuralElementKind::solid;
      if (!set_name.empty()) element_sets[set_name].push_back(p.element.id);
      pending.push_back(std::move(p));
    }
  }
  // Each beam's section 1-direction, by the set its *BEAM SECTION names.
  std::map<int, Vec3> direction;
  for (const auto& [set, n1] : beam_directions)
    for (int e : element_sets[set]) direction[e] = n1;
  for (Pending& p : pending) {
    if (p.element.kind == StructuralElementKind::beam) {
      const auto d = direction.find(p.element.id);
      p.element.beam_direction = d == direction.end() ? Vec3(0, 0, -1) : d->second;
    }
    for (int n : p.node_numbers) {
      const auto at = index.find(n);
      if (at == index.end()) throw InputError("element " + std::to_string(p.element.id) + " names node " + std::to_string(n) + ", which is not defined", p.where);
      p.element.nodes.push_back(at->second);
    }
    m.elements.push_back(std::move(p.element));
  }
  return m;
}

const DeckLine* find_card(const std::vector<DeckLine>& deck, const std::string& card_image) {
  auto squeezed = [](const std::string& s) {
    std::string out;
    for (char c : upper(s))
      if (!std::isspace(static_cast<unsigned char>(c))) out.push_back(c);
    return out;
  };
  const std::string card = squeezed(card_image);
  if (card.empty()) return nullptr;
  for (const DeckLine& line : deck)
    if (squeezed(line.text) == card) return &line;
  return nullptr;
}

DatResults read_dat(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("CalculiX wrote no results file", {file.string()});
  DatResults r;
  std::string line;
  enum class Part { none, eigenvalues, total_mass } part = Part::none;
  while (std::getline(in, line)) {
    if (line.find("E I G E N V A L U E   O U T P U T") != std::string::npos) {
      part = Part::eigenvalues;
      continue;
    }
    if (line.find("T O T A L   E F F E C T I V E   M A S S") != std::string::npos) {
      part = Part::total_mass;
      continue;
    }
    const std::vector<Real> v = numbers_in(line);
    if (part == Part::eigenvalues) {
      // MODE NO, EIGENVALUE, omega (rad/time), f (cycles/time), imaginary omega.
      if (v.size() == 5 && v[0] == static_cast<Real>(r.eigenvalue.size() + 1)) r.eigenvalue.push_back(v[1]);
      else if (!r.eigenvalue.empty() && trimmed(line).empty()) part = Part::none;
    } else if (part == Part::total_mass && v.size() == 6) {
      r.total_mass = v[0];
      part = Part::none;
    }
  }
  return r;
}

namespace {

// Fixed-width fields of a .frd data line: " -1" and the number (I5 short format, I10 long),
// then values of 12 characters each.
struct FrdRecord {
  int number = 0;
  std::vector<Real> values;
};

FrdRecord frd_record(const std::string& line, bool long_format, const std::string& file, int line_number) {
  const size_t id_width = long_format ? 10 : 5;
  FrdRecord r;
  try {
    r.number = std::stoi(line.substr(3, id_width));
    for (size_t at = 3 + id_width; at + 1 < line.size(); at += 12) {
      const std::string field = trimmed(line.substr(at, 12));
      if (!field.empty()) r.values.push_back(std::stod(field));
    }
  } catch (const std::exception&) {
    throw InputError("unreadable result line '" + line + "'", {file, line_number});
  }
  return r;
}

// The format flag at the end of a block header: 0 short, 1 long, 2 binary.
bool long_format_of(const std::string& header, const std::string& file, int line_number) {
  const std::string t = trimmed(header);
  const char flag = t.empty() ? '?' : t.back();
  if (flag == '2') throw InputError("binary results are not read: ask ccx for ASCII output", {file, line_number});
  return flag == '1';
}

}  // namespace

FrdResults read_frd(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("CalculiX wrote no .frd results file", {file.string()});
  const std::string name = file.string();
  FrdResults r;
  std::string line;
  int number = 0;
  enum class Block { none, nodes, elements, disp, stress, skip } block = Block::none;
  bool long_format = true;
  int element = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.size() < 3) continue;
    const std::string key = line.substr(0, std::min<size_t>(6, line.size()));
    if (key == "    2C") {
      block = Block::nodes, long_format = long_format_of(line, name, number);
    } else if (key == "    3C") {
      block = Block::elements, long_format = long_format_of(line, name, number);
    } else if (key == "  100C") {
      block = Block::skip, long_format = long_format_of(line, name, number);
    } else if (line.rfind(" -4", 0) == 0) {
      const std::string what = trimmed(line.substr(3, 10));
      block = what == "DISP" ? Block::disp : what == "STRESS" ? Block::stress : Block::skip;
      if (block == Block::disp) r.displacement.emplace_back();
      if (block == Block::stress) r.stress.emplace_back();
    } else if (line.rfind(" -3", 0) == 0) {
      block = Block::none;
    } else if (line.rfind(" -1", 0) == 0) {
      if (block == Block::elements) {
        element = frd_record(line, long_format, name, number).number;
        r.element[element];
        continue;
      }
      if (block != Block::nodes && block != Block::disp && block != Block::stress) continue;
      const FrdRecord rec = frd_record(line, long_format, name, number);
      const size_t want = block == Block::stress ? 6 : 3;
      if (rec.values.size() < want)
        throw InputError("expected " + std::to_string(want) + " values for node " + std::to_string(rec.number) + ", found " + std::to_string(rec.values.size()),
                         {name, number});
      if (block == Block::nodes) r.node[rec.number] = Vec3(rec.values[0], rec.values[1], rec.values[2]);
      if (block == Block::disp) r.displacement.back()[rec.number] = Vec3(rec.values[0], rec.values[1], rec.values[2]);
      if (block == Block::stress) r.stress.back()[rec.number] = Eigen::Map<const Vec6>(rec.values.data());
    } else if (line.rfind(" -2", 0) == 0 && block == Block::elements) {
      const size_t width = long_format ? 10 : 5;
      for (size_t at = 3; at + width <= line.size(); at += width) {
        const std::string field = trimmed(line.substr(at, width));
        if (!field.empty()) r.element[element].push_back(std::stoi(field));
      }
    }
  }
  if (r.node.empty()) throw InputError("the results file has no nodes", {name});
  return r;
}

}  // namespace seaload::detail
