// Small parsers for command-line and study values ("1,2,3", "0.2:2.0:10") with clear errors.
#pragma once
#include <string>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

// "X,Y,Z" -> Vec3; InputError naming `what` when it is not three finite numbers.
Vec3 parse_vec3(const std::string& text, const std::string& what);
// A finite number; InputError naming `what` otherwise.
Real parse_real(const std::string& text, const std::string& what);
// "A,B,..." -> numbers; InputError naming `what` when empty or not numbers.
std::vector<Real> parse_list(const std::string& text, const std::string& what);

// `count` evenly spaced values from `from` to `to`, the one range rule of seaload (command-line
// FROM:TO:N and study [from, to, count] alike): 0 < from <= to, a whole count from 1 to 10^6, and
// count 1 only when from = to. InputError naming `what` otherwise.
std::vector<Real> evenly_spaced(Real from, Real to, Real count, const std::string& what);
// "FROM:TO:N" -> evenly_spaced(FROM, TO, N) (the error names FROM, TO, N as from, to, count).
std::vector<Real> parse_range(const std::string& text, const std::string& what);
// A range "FROM:TO:N" or a list "A,B,...".
std::vector<Real> parse_range_or_list(const std::string& text, const std::string& what);

}  // namespace seaload
