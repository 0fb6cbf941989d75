#include "seaload/core/parse.hpp"

#include <cmath>
#include <sstream>

#include "seaload/core/errors.hpp"

namespace seaload {

Real parse_real(const std::string& text, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError(what + ": expected a finite number, found '" + text + "'");
  return v;
}

Vec3 parse_vec3(const std::string& text, const std::string& what) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) parts.push_back(item);
  if (parts.size() != 3) throw InputError(what + ": expected X,Y,Z (three numbers), found '" + text + "'");
  return Vec3(parse_real(parts[0], what), parse_real(parts[1], what), parse_real(parts[2], what));
}

}  // namespace seaload
