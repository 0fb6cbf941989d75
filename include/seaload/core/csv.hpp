// Two-column numeric CSV files with a header line naming the columns and their units
// ("omega_rad_s,S_m2s_rad", "heading_deg,probability", ...): '#' comment lines, one pair of
// numbers per line. Errors name the file and line.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload {

struct TwoColumnTable {
  std::string header;                  // the one of `headers` the file has
  std::vector<Real> first, second;
  std::vector<int> lines;              // file line of each row
  std::string file;
};

// InputError when the header is none of `headers`, a row is not two finite numbers, or the file
// has no rows.
TwoColumnTable read_two_column_csv(const std::filesystem::path& file, const std::vector<std::string>& headers);

}  // namespace seaload
