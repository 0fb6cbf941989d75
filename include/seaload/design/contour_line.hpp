// The contour-line method (e.g. DNV-RP-C205 ch. 3.7, Winterstein et al. 1993): the design value
// of a response for a return period as the largest p-fractile short-term extreme over the sea
// states of that return period's environmental contour, its headings and speeds.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "seaload/design/short_term.hpp"
#include "seaload/stats/long_term.hpp"

namespace seaload {

struct ContourLineValue {
  std::string response;
  Real value = 0;                  // the largest p-fractile extreme
  Real hs = 0, period = 0;         // the governing sea state (m, s)
  Real heading_deg = 0, speed_kn = 0;
};

// One value per transfer function `in_sea_state` gives (the same names at every point, in its
// order): at every contour point (Hs, T of `kind`), the sea state setup's spectrum, the
// transfer functions in it and their short-term rows (short_term_design_rows with `options`).
// The points are evaluated in parallel: `in_sea_state` is called from several threads at once.
std::vector<ContourLineValue> contour_line_values(const std::vector<std::pair<Real, Real>>& points, PeriodKind kind,
                                                  const LongTermSetup& setup,
                                                  const std::function<std::vector<TransferFunction>(const WaveSpectrum&)>& in_sea_state,
                                                  const ShortTermDesignOptions& options);

}  // namespace seaload
