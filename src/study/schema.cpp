#include "study/schema.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace seaload::detail {

namespace {
std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}
Real number_of(const toml::node& n) { return n.is_integer() ? static_cast<Real>(n.as_integer()->get()) : n.as_floating_point()->get(); }
std::string number_str(Real v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

Section::Section(const toml::table& table, std::string name, std::string file)
    : table_(table), name_(std::move(name)), file_(std::move(file)) {}

SourceLocation Section::location(const toml::node& node) const {
  const auto& src = node.source();
  return {file_, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)};
}

SourceLocation Section::where(const std::string& key) const {
  const toml::node* n = table_.get(key);
  return n ? location(*n) : location(table_);
}

std::string Section::qualified(const std::string& key) const {
  return name_.empty() ? "'" + key + "'" : "'" + key + "' in [" + name_ + "]";
}

void Section::fail(const std::string& key, const std::string& message) const {
  throw InputError(qualified(key) + " " + message, where(key));
}

const toml::node* Section::get(const std::string& key) {
  known_.insert(key);
  return table_.get(key);
}

void Section::check_range(const std::string& key, Real v, const Range& r) const {
  if (r.infinity && v == std::numeric_limits<Real>::infinity()) return;
  if (!std::isfinite(v)) fail(key, r.infinity ? "must be a number or inf, found " + number_str(v) : "must be a finite number");
  if (r.min && (r.min_exclusive ? v <= *r.min : v < *r.min))
    fail(key, "must be " + std::string(r.min_exclusive ? "> " : ">= ") + number_str(*r.min) +
                  (r.max ? " and <= " + number_str(*r.max) : "") + ", found " + number_str(v));
  if (r.max && v > *r.max)
    fail(key, "must be " + (r.min ? std::string(">= ") + number_str(*r.min) + " and " : "") + "<= " +
                  number_str(*r.max) + ", found " + number_str(v));
}

std::optional<Real> Section::optional_number(const std::string& key, Range range) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  if (!n->is_number()) fail(key, "must be a number, found " + type_name(*n));
  const Real v = number_of(*n);
  check_range(key, v, range);
  return v;
}

Real Section::number(const std::string& key, Range range) {
  auto v = optional_number(key, range);
  if (!v) throw InputError("missing required key " + qualified(key) + " (a number)", where());
  return *v;
}

Real Section::number_or(const std::string& key, Real fallback, Range range) {
  return optional_number(key, range).value_or(fallback);
}

std::optional<int> Section::optional_integer(const std::string& key, Range range) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  if (!n->is_integer()) fail(key, "must be an integer, found " + type_name(*n));
  const auto v = n->as_integer()->get();
  check_range(key, static_cast<Real>(v), range);
  return static_cast<int>(v);
}

int Section::integer_or(const std::string& key, int fallback, Range range) {
  return optional_integer(key, range).value_or(fallback);
}

bool Section::boolean_or(const std::string& key, bool fallback) {
  const toml::node* n = get(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "must be true or false, found " + type_name(*n));
  return n->as_boolean()->get();
}

std::optional<std::string> Section::optional_string(const std::string& key, const std::vector<std::string>& allowed) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  if (!n->is_string()) fail(key, "must be a string, found " + type_name(*n));
  const std::string v = n->as_string()->get();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail(key, "must be one of " + list + ", found '" + v + "'");
  }
  return v;
}

std::string Section::string_or(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& allowed) {
  return optional_string(key, allowed).value_or(fallback);
}

std::optional<Vec3> Section::optional_vec3(const std::string& key) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3)
    fail(key, "must be an array of three numbers [x, y, z], found " +
                  (a ? "an array of " + std::to_string(a->size()) : type_name(*n)));
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_number()) fail(key, "must be an array of three numbers, element " + std::to_string(i + 1) + " is " + type_name(e));
    v[i] = number_of(e);
    if (!std::isfinite(v[i])) fail(key, "must hold finite numbers");
  }
  return v;
}

std::optional<Eigen::MatrixXd> Section::optional_matrix(const std::string& key, int size) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  const std::string shape = std::to_string(size) + "x" + std::to_string(size) + " array of numbers [[..], [..], ...]";
  const toml::array* rows = n->as_array();
  if (!rows || static_cast<int>(rows->size()) != size) fail(key, "must be a " + shape);
  Eigen::MatrixXd m(size, size);
  for (int i = 0; i < size; ++i) {
    const toml::array* row = rows->get(i)->as_array();
    if (!row || static_cast<int>(row->size()) != size)
      fail(key, "must be a " + shape + ", row " + std::to_string(i + 1) + " is not " + std::to_string(size) + " numbers");
    for (int j = 0; j < size; ++j) {
      const toml::node& e = *row->get(j);
      if (!e.is_number()) fail(key, "must be a " + shape);
      m(i, j) = number_of(e);
    }
  }
  return m;
}

std::optional<Mat3> Section::optional_mat3(const std::string& key) {
  if (auto m = optional_matrix(key, 3)) return Mat3(*m);
  return std::nullopt;
}

// The array `key` (nullptr when absent); fails naming what its elements should be.
const toml::array* Section::array(const std::string& key, const std::string& of) {
  const toml::node* n = get(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of " + of + ", found " + type_name(*n));
  return a;
}

const toml::node& Section::element(const std::string& key, const toml::array& a, size_t i, bool (toml::node::*is)() const noexcept,
                                   const std::string& of) const {
  const toml::node& e = *a.get(i);
  if (!(e.*is)()) fail(key, "must be an array of " + of + ", element " + std::to_string(i + 1) + " is " + type_name(e));
  return e;
}

std::vector<Real> Section::number_array(const std::string& key, Range range) {
  std::vector<Real> out;
  const toml::array* a = array(key, "numbers");
  for (size_t i = 0; a && i < a->size(); ++i) {
    out.push_back(number_of(element(key, *a, i, &toml::node::is_number, "numbers")));
    check_range(key, out.back(), range);
  }
  return out;
}

std::vector<std::string> Section::string_array(const std::string& key) {
  std::vector<std::string> out;
  const toml::array* a = array(key, "strings");
  for (size_t i = 0; a && i < a->size(); ++i) out.push_back(element(key, *a, i, &toml::node::is_string, "strings").as_string()->get());
  return out;
}

std::vector<std::string> Section::keys() const {
  std::vector<std::string> out;
  for (const auto& [key, node] : table_) out.push_back(std::string(key.str()));
  return out;
}

std::optional<Section> Section::optional_table(const std::string& key) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) fail(key, "must be a table, found " + type_name(*n));
  return Section(*n->as_table(), name_.empty() ? key : name_ + "." + key, file_);
}

std::vector<Section> Section::array_of_tables(const std::string& key) {
  const toml::node* n = get(key);
  std::vector<Section> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) fail(key, "must be an array of tables ([[" + (name_.empty() ? key : name_ + "." + key) + "]])");
  for (size_t i = 0; i < a->size(); ++i)
    out.emplace_back(*a->get(i)->as_table(), (name_.empty() ? key : name_ + "." + key) + "[" + std::to_string(i + 1) + "]", file_);
  return out;
}

void Section::finish() const {
  for (const auto& [key, node] : table_) {
    const std::string k(key.str());
    if (known_.count(k)) continue;
    std::string valid;
    for (const auto& v : known_) valid += (valid.empty() ? "" : ", ") + v;
    const auto& at = key.source().begin;
    throw InputError("unknown key " + qualified(k) + "; valid keys: " + valid,
                     at ? SourceLocation{file_, static_cast<int>(at.line), static_cast<int>(at.column)} : location(node));
  }
}

}  // namespace seaload::detail
