// Worst-case search by NLopt (see the header).
#include "seaload/design/search.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <limits>

#include "seaload/core/errors.hpp"

namespace seaload {

namespace {

struct Objective {
  const std::vector<SearchVariable>& variables;
  const std::vector<size_t>& free;  // indices of the free variables
  const std::function<Real(const std::vector<Real>&)>& f;
  SearchResult& result;
  std::string phase;

  std::vector<Real> full(const std::vector<double>& y) const {
    std::vector<Real> x;
    for (const SearchVariable& v : variables) x.push_back(v.lower);
    for (size_t k = 0; k < free.size(); ++k) x[free[k]] = y[k];
    return x;
  }
  Real operator()(const std::vector<double>& y) {
    const std::vector<Real> x = full(y);
    const Real value = f(x);
    result.log.push_back({x, value, phase});
    ++result.evaluations;
    if (std::isfinite(value) && (result.x.empty() || value > result.value)) {
      result.x = x;
      result.value = value;
    }
    return std::isfinite(value) ? value : -std::numeric_limits<Real>::max();
  }
};

double trampoline(const std::vector<double>& y, std::vector<double>& /*gradient*/, void* data) {
  return (*static_cast<Objective*>(data))(y);
}

// Runs one NLopt phase from y (the best point so far comes back in the result); its outcome.
std::string run(nlopt::opt& opt, Objective& objective, std::vector<double> y) {
  opt.set_max_objective(trampoline, &objective);
  double best = 0;
  try {
    return nlopt_outcome(static_cast<int>(opt.optimize(y, best)));
  } catch (const nlopt::roundoff_limited&) {
    return nlopt_outcome(nlopt::ROUNDOFF_LIMITED);
  } catch (const nlopt::forced_stop&) {
    return nlopt_outcome(nlopt::FORCED_STOP);
  } catch (const std::exception& e) {
    throw NumericalError("the worst-case search failed after " + std::to_string(objective.result.evaluations) +
                         " evaluations: NLopt: " + e.what());
  }
}

nlopt::algorithm local_algorithm(LocalPolish p) { return p == LocalPolish::cobyla ? nlopt::LN_COBYLA : nlopt::LN_BOBYQA; }

}  // namespace

std::string nlopt_outcome(int code) {
  switch (code) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::STOPVAL_REACHED: return "reached the stop value";
    case nlopt::FTOL_REACHED: return "converged: the value changed less than its tolerance";
    case nlopt::XTOL_REACHED: return "converged: the point moved less than its tolerance";
    case nlopt::MAXEVAL_REACHED: return "stopped at the evaluation budget";
    case nlopt::MAXTIME_REACHED: return "stopped at the time limit";
    case nlopt::ROUNDOFF_LIMITED: return "stopped where round-off limits progress";
    case nlopt::FORCED_STOP: return "stopped by the caller";
    case nlopt::INVALID_ARGS: return "refused its arguments";
    case nlopt::OUT_OF_MEMORY: return "ran out of memory";
    default: return "failed (NLopt code " + std::to_string(code) + ")";
  }
}

SearchResult maximise(const std::vector<SearchVariable>& variables, const std::function<Real(const std::vector<Real>&)>& f,
                      const SearchOptions& options) {
  std::vector<size_t> free;
  for (size_t k = 0; k < variables.size(); ++k) {
    const SearchVariable& v = variables[k];
    if (!std::isfinite(v.lower) || !std::isfinite(v.upper) || v.lower > v.upper)
      throw InputError("search variable '" + v.name + "': the range " + std::to_string(v.lower) + " to " + std::to_string(v.upper) +
                       " is not an interval");
    if (v.upper > v.lower) free.push_back(k);
  }
  if (free.empty()) throw InputError("the search has no free variable (every range is a single value)");
  if (options.global_evaluations < 1) throw InputError("the search's global evaluation budget must be at least 1");
  if (options.polish != LocalPolish::none && options.polish_evaluations < 1)
    throw InputError("the search's polish evaluation budget must be at least 1 (or polish = \"none\")");
  const unsigned n = static_cast<unsigned>(free.size());
  std::vector<double> lower, upper, middle, step;
  for (size_t k : free) {
    lower.push_back(variables[k].lower);
    upper.push_back(variables[k].upper);
    middle.push_back(0.5 * (variables[k].lower + variables[k].upper));
  }
  SearchResult result;
  Objective objective{variables, free, f, result, "global"};
  const nlopt::algorithm global = options.global == GlobalSearch::direct_l ? nlopt::GN_DIRECT_L
                                  : options.global == GlobalSearch::crs2   ? nlopt::GN_CRS2_LM
                                                                           : nlopt::G_MLSL_LDS;
  nlopt::opt opt(global, n);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_maxeval(options.global_evaluations);
  if (options.global == GlobalSearch::crs2) opt.set_population(std::max(10u * (n + 1), 20u));
  if (options.global == GlobalSearch::mlsl) {
    nlopt::opt local(local_algorithm(options.polish), n);
    local.set_xtol_rel(1e-3);
    local.set_maxeval(std::max(10, options.global_evaluations / 10));
    opt.set_local_optimizer(local);
  }
  nlopt::srand(20261217);  // CRS2 and MLSL draw random points: the same search every run
  result.global_outcome = run(opt, objective, middle);
  if (options.polish != LocalPolish::none && !result.x.empty()) {
    objective.phase = "polish";
    nlopt::opt local(local_algorithm(options.polish), n);
    local.set_lower_bounds(lower);
    local.set_upper_bounds(upper);
    local.set_maxeval(options.polish_evaluations);
    std::vector<double> start, tolerance;
    for (size_t k = 0; k < n; ++k) {
      start.push_back(result.x[free[k]]);
      // A first step of 2 % of the box (the global phase has found the basin).
      step.push_back(0.02 * (upper[k] - lower[k]));
      tolerance.push_back(options.relative_tolerance * (upper[k] - lower[k]));
    }
    local.set_initial_step(step);
    local.set_xtol_abs(tolerance);
    result.polish_outcome = run(local, objective, start);
  }
  return result;
}

}  // namespace seaload
