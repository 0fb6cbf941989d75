// Human-readable printing of a JSON result: one "key: value" line each, matrices row by row.
#pragma once
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace seaload::cli {

inline void print_value(std::ostream& out, const std::string& indent, const std::string& key, const nlohmann::json& v) {
  const bool matrix = v.is_array() && !v.empty() && v[0].is_array();
  if (v.is_object()) {
    out << indent << key << ":\n";
    for (const auto& [k, e] : v.items()) print_value(out, indent + "  ", k, e);
  } else if (matrix) {
    out << indent << key << ":\n";
    for (const auto& row : v) {
      out << indent << " ";
      for (const auto& e : row) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " %13.5e", e.get<double>());
        out << buf;
      }
      out << "\n";
    }
  } else {
    out << indent << key << ": " << v.dump() << "\n";
  }
}

inline void print_table(std::ostream& out, const std::string& title, const nlohmann::json& j) {
  out << title << "\n";
  for (const auto& [k, v] : j.items()) print_value(out, "  ", k, v);
}

}  // namespace seaload::cli
