// Named options: every enum a user can choose by name (study keys, command-line values) declares
// its names once, as a specialisation of EnumNames next to the enum, and is read and written with
// these functions. A wrong name is an InputError listing the valid ones.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "seaload/core/errors.hpp"

namespace seaload {

// Specialise for an enum E: static const std::vector<std::pair<E, const char*>>& list();
template <class E>
struct EnumNames;

template <class E>
std::vector<std::string> enum_names() {
  std::vector<std::string> out;
  for (const auto& [value, name] : EnumNames<E>::list()) out.emplace_back(name);
  return out;
}

template <class E>
std::string enum_name(E value) {
  for (const auto& [v, name] : EnumNames<E>::list())
    if (v == value) return name;
  throw Error("an enum value without a name");  // a missing entry in its EnumNames list
}

// "a, b or c", for messages.
std::string list_of_names(const std::vector<std::string>& names);

// The value named `text`; InputError "WHAT must be one of ..., found 'TEXT'" otherwise.
template <class E>
E enum_from_string(const std::string& text, const std::string& what) {
  for (const auto& [value, name] : EnumNames<E>::list())
    if (text == name) return value;
  throw InputError(what + " must be one of " + list_of_names(enum_names<E>()) + ", found '" + text + "'");
}

}  // namespace seaload
