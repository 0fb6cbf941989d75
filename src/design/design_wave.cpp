#include "seaload/design/design_wave.hpp"

#include <algorithm>

#include "seaload/core/errors.hpp"
#include "seaload/core/numerics.hpp"

namespace seaload {

DesignWave equivalent_design_wave(const std::vector<Real>& omega, const std::vector<Real>& rao, Real design_value, Real gravity,
                                  Real water_depth) {
  if (omega.empty() || omega.size() != rao.size()) throw InputError("a design wave needs the RAO's amplitude at each of its frequencies");
  if (!(design_value > 0)) throw InputError("a design wave needs a positive design value");
  const size_t f = static_cast<size_t>(std::max_element(rao.begin(), rao.end()) - rao.begin());
  if (!(rao[f] > 0)) throw InputError("a design wave needs a response: its RAO vanishes at every frequency");
  DesignWave w;
  w.frequency_index = f;
  w.omega = omega[f];
  w.period_s = 2 * pi / w.omega;
  w.wavelength_m = 2 * pi / wavenumber(w.omega, gravity, water_depth);
  w.amplitude_m = design_value / rao[f];
  w.steepness = 2 * w.amplitude_m / w.wavelength_m;
  w.breaks = w.steepness > breaking_steepness;
  return w;
}

}  // namespace seaload
