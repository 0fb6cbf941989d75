#include "study/result_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "seaload/core/errors.hpp"

namespace seaload::detail {

namespace {

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// A quoted text's content ("..." without escapes), else the text trimmed.
std::string unquoted(const std::string& s) {
  const std::string t = trimmed(s);
  return t.size() >= 2 && t.front() == '"' && t.back() == '"' ? t.substr(1, t.size() - 2) : t;
}

// An index: up to 9 digits.
bool all_digits(const std::string& s) { return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos; }

// Whether an entry's field equals the value a path gives: as numbers when both are, else as text.
bool matches(const nlohmann::json& entry, const ResultPathStep::Choice& c) {
  if (!entry.is_object() || !entry.contains(c.field)) return false;
  const nlohmann::json& v = entry[c.field];
  if (v.is_string()) return v.get<std::string>() == c.value;
  if (v.is_number()) {
    char* end = nullptr;
    const double x = std::strtod(c.value.c_str(), &end);
    return end && *end == '\0' && !c.value.empty() && std::abs(v.get<double>() - x) <= 1e-9 * std::max(1.0, std::abs(x));
  }
  if (v.is_boolean()) return (c.value == "true") == v.get<bool>() && (c.value == "true" || c.value == "false");
  return false;
}

// A list's entries, or the node itself when it is not a list.
std::vector<const nlohmann::json*> entries_of(const nlohmann::json& node) {
  std::vector<const nlohmann::json*> out;
  if (node.is_array())
    for (const nlohmann::json& e : node) out.push_back(&e);
  else
    out.push_back(&node);
  return out;
}

std::string keys_of(const nlohmann::json& object) {
  std::string out;
  for (const auto& [k, v] : object.items()) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace

std::vector<ResultPathStep> parse_result_path(const std::string& path) {
  std::vector<ResultPathStep> steps;
  size_t i = 0;
  const size_t n = path.size();
  while (i < n) {
    ResultPathStep step;
    if (path[i] == '"') {
      const size_t close = path.find('"', i + 1);
      if (close == std::string::npos) throw InputError("path '" + path + "': a quoted key has no closing quote");
      step.key = path.substr(i + 1, close - i - 1);
      i = close + 1;
    } else {
      const size_t end = path.find_first_of(".[", i);
      step.key = trimmed(path.substr(i, end == std::string::npos ? std::string::npos : end - i));
      if (const size_t bad = step.key.find_first_of("]\"="); bad != std::string::npos)
        throw InputError("path '" + path + "': unexpected '" + step.key[bad] + "' in the key '" + step.key + "' (quote a key with it)");
      i = end == std::string::npos ? n : end;
    }
    if (step.key.empty()) throw InputError("path '" + path + "': an empty key at character " + std::to_string(i + 1));
    while (i < n && path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos) throw InputError("path '" + path + "': a '[' has no closing ']'");
      const std::string inside = trimmed(path.substr(i + 1, close - i - 1));
      ResultPathStep::Choice c;
      const size_t eq = inside.find('=');
      if (all_digits(inside)) {
        c.index = static_cast<size_t>(std::stoul(inside));
      } else if (eq != std::string::npos && !trimmed(inside.substr(0, eq)).empty() && !unquoted(inside.substr(eq + 1)).empty()) {
        c.field = trimmed(inside.substr(0, eq));
        c.value = unquoted(inside.substr(eq + 1));
      } else {
        throw InputError("path '" + path + "': [" + inside + "] is neither an index nor field=value");
      }
      step.choices.push_back(c);
      i = close + 1;
    }
    steps.push_back(std::move(step));
    if (i < n) {
      if (path[i] != '.') throw InputError("path '" + path + "': expected '.' or '[' at character " + std::to_string(i + 1));
      if (++i == n) throw InputError("path '" + path + "': ends with '.'");
    }
  }
  if (steps.empty()) throw InputError("the path is empty");
  return steps;
}

ResultValues resolve_result_path(const nlohmann::json& results, const std::string& path) {
  std::vector<const nlohmann::json*> at = {&results};
  std::string where = "results";
  std::vector<std::string> units;  // of the tables holding the last key
  for (const ResultPathStep& step : parse_result_path(path)) {
    std::vector<const nlohmann::json*> next;
    units.clear();
    for (const nlohmann::json* node : at) {
      for (const nlohmann::json* o : entries_of(*node)) {  // a key after a list not narrowed: every entry's
        if (!o->is_object() || !o->contains(step.key))
          throw InputError("path '" + path + "': " + where + " has no '" + step.key + "'" +
                           (o->is_object() ? " (it has: " + keys_of(*o) + ")" : " (it is not a table)"));
        next.push_back(&(*o)[step.key]);
        units.push_back(o->contains("unit") && (*o)["unit"].is_string() ? (*o)["unit"].get<std::string>() : "");
      }
    }
    where += "." + step.key;
    if (!step.choices.empty()) {
      // The choices narrow the list's entries in turn: [field=value] keeps the matching ones,
      // [i] the i-th of those left.
      std::vector<const nlohmann::json*> entries;
      for (const nlohmann::json* node : next) {
        if (!node->is_array()) throw InputError("path '" + path + "': " + where + " is not a list to choose from");
        for (const nlohmann::json* e : entries_of(*node)) entries.push_back(e);
      }
      for (const ResultPathStep::Choice& c : step.choices) {
        std::vector<const nlohmann::json*> chosen;
        if (c.index) {
          if (*c.index >= entries.size())
            throw InputError("path '" + path + "': " + where + " has " + std::to_string(entries.size()) + " entries, no [" +
                             std::to_string(*c.index) + "]");
          chosen.push_back(entries[*c.index]);
        } else {
          for (const nlohmann::json* e : entries)
            if (matches(*e, c)) chosen.push_back(e);
          if (chosen.empty()) throw InputError("path '" + path + "': no entry of " + where + " has " + c.field + " = " + c.value);
        }
        where += c.index ? "[" + std::to_string(*c.index) + "]" : "[" + c.field + "=" + c.value + "]";
        entries = std::move(chosen);
      }
      next = std::move(entries);
    }
    at = std::move(next);
  }
  ResultValues out;
  if (!units.empty() && std::all_of(units.begin(), units.end(), [&](const std::string& u) { return u == units.front(); }))
    out.unit = units.front();
  for (const nlohmann::json* node : at)
    for (const nlohmann::json* v : entries_of(*node)) {
      if (!v->is_number()) throw InputError("path '" + path + "': " + where + " is " + (v->is_string() ? "text" : std::string("a ") + v->type_name()) + ", not a number");
      out.values.push_back(v->get<Real>());
    }
  return out;
}

}  // namespace seaload::detail
