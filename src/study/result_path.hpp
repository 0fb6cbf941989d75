// Paths into a run's results (summary.json's `results`), as [[checks]] name them: keys joined by
// dots ("hydrostatics.volume"; a key with dots or brackets in double quotes:
// responses.drag_iterations."11.6 kn"), an array's entries chosen by [field=value] or [index]
// (design.short_term[response=heave][heading_deg=180].fractile_extreme). A key after an array that
// was not narrowed applies to every entry, so a path may reach several numbers.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seaload/core/types.hpp"

namespace seaload::detail {

struct ResultPathStep {
  struct Choice {
    std::optional<size_t> index;  // [3]
    std::string field, value;     // [field=value]
  };
  std::string key;
  std::vector<Choice> choices;
};

// InputError (no location: the caller's) when the path is not of that form.
std::vector<ResultPathStep> parse_result_path(const std::string& path);

// Every number the path reaches, and their unit when the tables holding the last key all give the
// same "unit"; InputError naming the first key not there (with the keys that are), a choice that
// matches nothing, or a value that is not a number.
struct ResultValues {
  std::vector<Real> values;
  std::string unit;
};
ResultValues resolve_result_path(const nlohmann::json& results, const std::string& path);

}  // namespace seaload::detail
