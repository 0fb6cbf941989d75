// Worst-case search: the largest value of an objective over a box of named variables (heading,
// speed, a sea state's place on or inside an environmental contour ...) by a global NLopt
// algorithm, then a local polish from the best point, every evaluation logged.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "seaload/core/names.hpp"
#include "seaload/core/types.hpp"

namespace seaload {

// DIRECT-L (Gablonsky & Kelley 2001, deterministic), CRS2 with local mutation (Kaelo & Ali 2006)
// or MLSL with low-discrepancy starts (Kan & Timmer 1987; its local searches by the polish
// algorithm, BOBYQA when none).
enum class GlobalSearch { direct_l, crs2, mlsl };
template <>
struct EnumNames<GlobalSearch> {
  static const std::vector<std::pair<GlobalSearch, const char*>>& list() {
    static const std::vector<std::pair<GlobalSearch, const char*>> v = {
        {GlobalSearch::direct_l, "direct_l"}, {GlobalSearch::crs2, "crs2"}, {GlobalSearch::mlsl, "mlsl"}};
    return v;
  }
};
// Derivative-free local polish: BOBYQA (Powell 2009), COBYLA (Powell 1994), or none.
enum class LocalPolish { bobyqa, cobyla, none };
template <>
struct EnumNames<LocalPolish> {
  static const std::vector<std::pair<LocalPolish, const char*>>& list() {
    static const std::vector<std::pair<LocalPolish, const char*>> v = {
        {LocalPolish::bobyqa, "bobyqa"}, {LocalPolish::cobyla, "cobyla"}, {LocalPolish::none, "none"}};
    return v;
  }
};

struct SearchVariable {
  std::string name;    // with its unit, e.g. "heading_deg"
  Real lower = 0, upper = 0;  // equal: held fixed
};

struct SearchOptions {
  GlobalSearch global = GlobalSearch::direct_l;
  LocalPolish polish = LocalPolish::bobyqa;
  int global_evaluations = 200;  // the global phase's budget
  int polish_evaluations = 60;   // the polish's
  Real relative_tolerance = 1e-6;  // of the variables' box, for the polish's stop
};

struct SearchEvaluation {
  std::vector<Real> x;  // every variable, fixed ones included
  Real value = 0;
  std::string phase;    // "global" or "polish"
};

struct SearchResult {
  std::vector<Real> x;
  Real value = 0;
  int evaluations = 0;
  std::string global_outcome, polish_outcome;  // NLopt's return codes as sentences
  std::vector<SearchEvaluation> log;           // every evaluation in order
};

// The largest f over the box. InputError (before any evaluation) for a variable with
// lower > upper or not finite, no free variable, or a budget below 1; NumericalError when NLopt
// fails (the log so far in its message's count).
SearchResult maximise(const std::vector<SearchVariable>& variables, const std::function<Real(const std::vector<Real>&)>& f,
                      const SearchOptions& options = {});

// NLopt's return code as a sentence ("stopped at the evaluation budget", ...).
std::string nlopt_outcome(int code);

}  // namespace seaload
