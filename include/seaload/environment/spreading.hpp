// Directional spreading of short-crested seas, discretised into directions with weights that sum
// to exactly 1.
#pragma once
#include <string>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

enum class SpreadingKind { cos_2s, cos_n };

struct Spreading {
  SpreadingKind kind = SpreadingKind::cos_2s;
  Real exponent = 2;  // s for cos-2s, n for cos^n
  // D(theta), theta the direction relative to the main one (rad); integrates to 1.
  Real density(Real theta) const;
};

struct SpreadingDirection {
  Real offset = 0;  // rad, from the main wave direction
  Real weight = 0;
};

// `count` directions evenly spaced over the spreading's support (|theta| <= pi for cos-2s,
// pi/2 for cos^n); each weight is the integral of D over its bin, renormalised to sum to 1.
std::vector<SpreadingDirection> discretise(const Spreading& spreading, int count);

}  // namespace seaload
