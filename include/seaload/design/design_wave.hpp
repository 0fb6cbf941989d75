// The equivalent design wave of a design value (the practice of DNV Classification Note 34.1 and
// DNV-RP-C103): the regular wave at the design value's governing heading and speed, at the wave
// frequency where the response's RAO peaks there, with the amplitude that makes the response's
// amplitude the design value.
#pragma once
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

// Stokes' limiting steepness H / lambda of a regular wave (about 1/7): a design wave steeper than
// it would break, and is flagged.
constexpr Real breaking_steepness = 1.0 / 7;

struct DesignWave {
  size_t frequency_index = 0;  // into the RAO's frequencies
  Real omega = 0;              // rad/s, of the wave (earth frame)
  Real period_s = 0, wavelength_m = 0;
  Real amplitude_m = 0;        // design value / |RAO(omega)|
  Real steepness = 0;          // H / lambda = 2 amplitude / wavelength
  bool breaks = false;         // steeper than breaking_steepness
};

// `rao_amplitude` |H| at `omega` (increasing) at the governing heading and speed; InputError when
// the RAO vanishes everywhere or the design value is not positive.
DesignWave equivalent_design_wave(const std::vector<Real>& omega, const std::vector<Real>& rao_amplitude, Real design_value,
                                  Real gravity, Real water_depth);

}  // namespace seaload
