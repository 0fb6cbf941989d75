// Small parsers for command-line values ("1,2,3", "0.2:2.0:10") with clear errors.
#pragma once
#include <string>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

// "X,Y,Z" -> Vec3; InputError naming `what` when it is not three finite numbers.
Vec3 parse_vec3(const std::string& text, const std::string& what);
// A finite number; InputError naming `what` otherwise.
Real parse_real(const std::string& text, const std::string& what);

}  // namespace seaload
