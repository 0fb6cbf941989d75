// Whitespace-separated tokens with the line each came from, for readers that report FILE:LINE.
#pragma once
#include <cmath>
#include <istream>
#include <sstream>
#include <string>

#include "seaload/core/errors.hpp"
#include "seaload/core/types.hpp"

namespace seaload::detail {

class TokenReader {
 public:
  TokenReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  // Next token, or false at the end of input.
  bool next(std::string& token) {
    while (!(line_stream_ >> token)) {
      std::string line;
      if (!std::getline(in_, line)) return false;
      ++line_;
      line_stream_.clear();
      line_stream_.str(line);
    }
    return true;
  }
  // Reads a whole new line (for free-text headers); false at the end of input.
  bool whole_line(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_;
    line_stream_.clear();
    line_stream_.str("");
    return true;
  }
  // Ignores what is left of the current line (trailing comments after header values).
  void skip_rest_of_line() {
    line_stream_.clear();
    line_stream_.str("");
  }
  Real number(const std::string& what) {
    std::string t;
    if (!next(t)) throw InputError("unexpected end of file: expected " + what, where());
    return to_number(t, what);
  }
  Real to_number(const std::string& t, const std::string& what) const {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0') throw InputError("expected " + what + ", found '" + t + "'", where());
    if (!std::isfinite(v)) throw InputError(what + " is not a finite number ('" + t + "')", where());
    return v;
  }
  int integer(const std::string& what) {
    const Real v = number(what);
    if (v != std::floor(v) || std::abs(v) > 2e9) throw InputError("expected an integer " + what, where());
    return static_cast<int>(v);
  }
  SourceLocation where() const { return {source_, line_, 0}; }
  int line() const { return line_; }

 private:
  std::istream& in_;
  std::string source_;
  std::istringstream line_stream_;
  int line_ = 0;
};

}  // namespace seaload::detail
