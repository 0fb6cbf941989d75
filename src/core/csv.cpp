#include "seaload/core/csv.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "seaload/core/errors.hpp"

namespace seaload {

TwoColumnTable read_two_column_csv(const std::filesystem::path& path, const std::vector<std::string>& headers) {
  TwoColumnTable t;
  t.file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError("cannot open the file" + std::string(std::filesystem::exists(path) ? "" : ": no such file"), {t.file});
  std::string expected;
  for (const auto& h : headers) expected += (expected.empty() ? "'" : " or '") + h + "'";
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (t.header.empty()) {
      for (const auto& h : headers)
        if (line == h) t.header = h;
      if (t.header.empty()) throw InputError("expected the header " + expected + ", found '" + line + "'", {t.file, n});
      continue;
    }
    std::stringstream ss(line);
    std::string a, b, extra;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    char* end_a = nullptr;
    char* end_b = nullptr;
    const Real x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
    if (std::getline(ss, extra, ',') || a.empty() || b.empty() || *end_a != '\0' || *end_b != '\0' || !std::isfinite(x) ||
        !std::isfinite(y))
      throw InputError("expected two numbers separated by a comma, found '" + line + "'", {t.file, n});
    t.first.push_back(x);
    t.second.push_back(y);
    t.lines.push_back(n);
  }
  if (t.header.empty()) throw InputError("no header line: expected " + expected, {t.file});
  if (t.first.empty()) throw InputError("no rows after the header '" + t.header + "'", {t.file});
  return t;
}

}  // namespace seaload
