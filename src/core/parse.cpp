#include "seaload/core/parse.hpp"

#include <cmath>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/names.hpp"

namespace seaload {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, separator);) parts.push_back(item);
  return parts;
}

std::string number_text(Real v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string list_of_names(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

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
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != 3) throw InputError(what + ": expected X,Y,Z (three numbers), found '" + text + "'");
  return Vec3(parse_real(parts[0], what), parse_real(parts[1], what), parse_real(parts[2], what));
}

std::vector<Real> parse_list(const std::string& text, const std::string& what) {
  std::vector<Real> v;
  for (const std::string& p : split(text, ',')) v.push_back(parse_real(p, what));
  if (v.empty()) throw InputError(what + ": expected a comma-separated list of numbers");
  return v;
}

std::vector<Real> evenly_spaced(Real from, Real to, Real count, const std::string& what) {
  const bool ok = from > 0 && to >= from && count >= 1 && count <= 1e6 && count == std::floor(count) && (count > 1 || from == to);
  if (!ok)
    throw InputError(what + ": expected 0 < from <= to and a whole count from 1 to 10^6 (count 1 only when from = to), found " +
                     number_text(from) + ", " + number_text(to) + ", " + number_text(count));
  const int n = static_cast<int>(count);
  std::vector<Real> v;
  for (int i = 0; i < n; ++i) v.push_back(n == 1 ? from : from + (to - from) * i / (n - 1));
  return v;
}

std::vector<Real> parse_range(const std::string& text, const std::string& what) {
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() != 3) throw InputError(what + ": expected FROM:TO:N, found '" + text + "'");
  return evenly_spaced(parse_real(parts[0], what), parse_real(parts[1], what), parse_real(parts[2], what), what);
}

std::vector<Real> parse_range_or_list(const std::string& text, const std::string& what) {
  return text.find(':') != std::string::npos ? parse_range(text, what) : parse_list(text, what);
}

}  // namespace seaload
