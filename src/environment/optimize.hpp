// Bounded maximisation with NLopt (derivative-free BOBYQA), for likelihood and least-squares fits.
#pragma once
#include <functional>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload::detail {

// Maximises f over the box [lower, upper] from x (updated in place); returns the maximum. The
// objective must not throw (NLopt cannot carry exceptions): return -infinity for invalid points.
Real maximize(const std::function<Real(const std::vector<double>&)>& f, std::vector<double>& x,
              const std::vector<double>& lower, const std::vector<double>& upper);

}  // namespace seaload::detail
