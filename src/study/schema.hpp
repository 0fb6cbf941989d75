// Typed, located access to one TOML table of a study file. Every getter records its key as known;
// finish() then rejects any key nobody asked for. Errors read "FILE:LINE:COL: message".
#pragma once
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "seaload/core/errors.hpp"
#include "seaload/core/names.hpp"
#include "seaload/core/types.hpp"

namespace seaload::detail {

struct Range {
  std::optional<Real> min, max;
  bool min_exclusive = false;
  bool infinity = false;  // +inf allowed (TOML's inf), e.g. a water depth
  static Range positive() { return {0.0, std::nullopt, true}; }
  static Range positive_or_infinite() { return {0.0, std::nullopt, true, true}; }
  static Range non_negative() { return {0.0, std::nullopt, false}; }
  static Range between(Real lo, Real hi) { return {lo, hi, false}; }
  static Range any() { return {}; }
};

class Section {
 public:
  Section(const toml::table& table, std::string name, std::string file);

  bool has(const std::string& key) const { return table_.contains(key); }
  std::vector<std::string> keys() const;  // sorted
  std::optional<Real> optional_number(const std::string& key, Range range = Range::any());
  Real number(const std::string& key, Range range = Range::any());  // required
  Real number_or(const std::string& key, Real fallback, Range range = Range::any());
  int integer_or(const std::string& key, int fallback, Range range = Range::any());
  std::optional<int> optional_integer(const std::string& key, Range range = Range::any());
  bool boolean_or(const std::string& key, bool fallback);
  std::optional<std::string> optional_string(const std::string& key, const std::vector<std::string>& allowed = {});
  std::string string_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& allowed = {});
  std::optional<Vec3> optional_vec3(const std::string& key);
  std::optional<Mat3> optional_mat3(const std::string& key);
  std::optional<Eigen::MatrixXd> optional_matrix(const std::string& key, int size);  // size x size
  std::vector<Real> number_array(const std::string& key, Range range = Range::any());  // [] when absent
  std::vector<std::string> string_array(const std::string& key);                      // [] when absent
  // An option chosen by name (core/names.hpp): its names are the valid values.
  template <class E>
  E enum_or(const std::string& key, E fallback) {
    const auto v = optional_string(key, enum_names<E>());
    return v ? enum_from_string<E>(*v, qualified(key)) : fallback;
  }
  std::optional<Section> optional_table(const std::string& key);
  std::vector<Section> array_of_tables(const std::string& key);

  // Marks a key as known without reading it (a section handled elsewhere).
  void accept(const std::string& key) { known_.insert(key); }
  // InputError for the first key not read, listing the valid keys.
  void finish() const;

  SourceLocation where(const std::string& key) const;  // of the key's value, or of the table
  SourceLocation where() const { return location(table_); }
  const std::string& name() const { return name_; }
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  SourceLocation location(const toml::node& node) const;
  const toml::node* get(const std::string& key);
  const toml::array* array(const std::string& key, const std::string& of);
  const toml::node& element(const std::string& key, const toml::array& a, size_t i, bool (toml::node::*is)() const noexcept,
                            const std::string& of) const;
  std::string qualified(const std::string& key) const;
  void check_range(const std::string& key, Real value, const Range& range) const;

  const toml::table& table_;
  std::string name_, file_;
  std::set<std::string> known_;
};

}  // namespace seaload::detail
