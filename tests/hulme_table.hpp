// Hulme (1982) hemisphere tables as copied into tests/data: ka -> the row's columns (a, b, ...;
// empty cells NaN), for the tests and bench/bench_bem_accuracy. SEALOAD_TEST_DATA names the folder.
#pragma once
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "seaload/core/types.hpp"

namespace seaload::test {

inline std::map<Real, std::vector<Real>> hulme_table(const std::string& file) {
  std::ifstream in(std::string(SEALOAD_TEST_DATA) + "/" + file);
  std::map<Real, std::vector<Real>> t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'k') continue;
    std::stringstream s(line);
    std::vector<Real> v;
    for (std::string c; std::getline(s, c, ',');) v.push_back(c.empty() || c == "inf" ? NAN : std::stod(c));
    if (std::isfinite(v[0])) t[v[0]] = v;  // a NaN key (the ka = inf row) would break the map's ordering
  }
  return t;
}

}  // namespace seaload::test
