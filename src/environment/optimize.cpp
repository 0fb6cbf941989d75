#include "environment/optimize.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "seaload/core/errors.hpp"

namespace seaload::detail {

namespace {
double trampoline(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  const auto& f = *static_cast<const std::function<Real(const std::vector<double>&)>*>(data);
  const Real v = f(x);
  return std::isfinite(v) ? v : -1e300;
}
}  // namespace

Real maximize(const std::function<Real(const std::vector<double>&)>& f, std::vector<double>& x,
              const std::vector<double>& lower, const std::vector<double>& upper) {
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(x.size()));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_max_objective(trampoline, const_cast<void*>(static_cast<const void*>(&f)));
  // A first step of 2 % of the box: BOBYQA's default (half the box) lands where the likelihood
  // is -infinity and stalls there.
  std::vector<double> step(x.size());
  for (size_t i = 0; i < x.size(); ++i) step[i] = 0.02 * (upper[i] - lower[i]);
  opt.set_initial_step(step);
  opt.set_xtol_rel(1e-10);
  opt.set_ftol_abs(1e-14);
  opt.set_maxeval(20000);
  double best = 0;
  try {
    opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    best = f(x);  // converged as far as floating point allows
  } catch (const std::exception& e) {
    throw NumericalError(std::string("the NLopt optimisation failed: ") + e.what());
  }
  return best;
}

}  // namespace seaload::detail
