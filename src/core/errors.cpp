#include "seaload/core/errors.hpp"

namespace seaload {

std::string SourceLocation::str() const {
  std::string s = file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

static std::string with_location(const std::string& message, const SourceLocation& where) {
  const std::string loc = where.str();
  return loc.empty() ? message : loc + ": " + message;
}

InputError::InputError(const std::string& message, SourceLocation where)
    : Error(with_location(message, where)), where_(std::move(where)), message_(message) {}

}  // namespace seaload
