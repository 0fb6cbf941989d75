// Typed errors, thrown inside and translated once at the CLI into a message and an exit status:
// InputError -> 2 (bad input, the user can fix it), anything else -> 1 (internal failure).
#pragma once
#include <stdexcept>
#include <string>

namespace seaload {

// Where in an input a problem is: file, and line/column when known (1-based, 0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:col" with the unknown parts left out
};

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  explicit InputError(const std::string& message, SourceLocation where = {});
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

class NumericalError : public Error {
 public:
  using Error::Error;
};

}  // namespace seaload
