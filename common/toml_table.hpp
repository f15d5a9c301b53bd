// Reading a human-written TOML table field by field, with errors that name the file, line and key.
#pragma once

#include <toml++/toml.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/closest_match.hpp"
#include "common/error.hpp"

namespace tl {

inline int toml_line(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// Parses TOML text; a syntax error becomes an InputError with its line.
inline toml::table parse_toml(std::string_view text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(file, static_cast<int>(e.source().begin.line), "",
                     "not valid TOML: " + std::string(e.description()));
  }
}

// One table of a document. Every key read is remembered, so finish() can refuse the keys
// nobody asked for: a typo ("pich_deg") is an error naming its line, never silently ignored.
class TomlTable {
 public:
  TomlTable(const toml::table& table, std::string file, std::string path)
      : table_(&table), file_(std::move(file)), path_(std::move(path)) {}

  const std::string& file() const { return file_; }
  std::string field(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  int line() const { return toml_line(*table_); }
  int line(std::string_view key) const {
    const toml::node* n = table_->get(key);
    return n ? toml_line(*n) : line();
  }
  // The line of element `index` of the list `key` (a long list spans lines).
  int line(std::string_view key, std::size_t index) const {
    const toml::array* a = table_->get_as<toml::array>(key);
    return a && index < a->size() ? toml_line((*a)[index]) : line(key);
  }
  bool has(std::string_view key) const { return table_->contains(key); }
  bool is_string(std::string_view key) const {
    const toml::node* n = table_->get(key);
    return n && n->is_string();
  }

  [[noreturn]] void fail(std::string_view key, const std::string& what) const {
    throw InputError(file_, line(key), field(key), what + typo_hint(key));
  }

  // When `key` is absent and a key nobody asked for is a near miss of it ("sped" for "speed"),
  // the typo is the real mistake: the message about the missing key points at it.
  std::string typo_hint(std::string_view key) const {
    if (table_->contains(key)) return "";
    std::vector<std::string> unread;
    for (const auto& [k, node] : *table_)
      if (!used_.count(std::string(k.str()))) unread.emplace_back(k.str());
    const std::string near = closest_match(key, unread);
    if (near.empty()) return "";
    return " (is '" + near + "' on line " + std::to_string(toml_line(*table_->get(near))) +
           " a misspelling of '" + std::string(key) + "'?)";
  }

  template <class T>
  std::optional<T> optional(std::string_view key) {
    used_.insert(std::string(key));
    const toml::node* n = table_->get(key);
    if (!n) return std::nullopt;
    if constexpr (std::is_same_v<T, double>) {
      if (auto v = n->value<double>()) {  // integers are accepted where reals go
        if (!std::isfinite(*v)) fail(key, "expected a finite number, found " + describe(*n));
        return *v;
      }
      fail(key, "expected a number, found " + describe(*n));
    } else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, int>) {
      if (auto v = n->value_exact<std::int64_t>()) return static_cast<T>(*v);
      fail(key, "expected a whole number, found " + describe(*n));
    } else if constexpr (std::is_same_v<T, bool>) {
      if (auto v = n->value_exact<bool>()) return *v;
      fail(key, "expected true or false, found " + describe(*n));
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      return numbers(key);
    } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      return vector3(key);
    } else {
      static_assert(std::is_same_v<T, std::string>, "unsupported TOML field type");
      if (auto v = n->value_exact<std::string>()) return *v;
      fail(key, "expected a quoted string, found " + describe(*n));
    }
  }

  template <class T>
  T required(std::string_view key) {
    auto v = optional<T>(key);
    if (!v)
      throw InputError(file_, line(), field(key),
                       "missing (this key is required)" + typo_hint(key));
    return *v;
  }

  template <class T>
  T get_or(std::string_view key, T fallback) {
    auto v = optional<T>(key);
    return v ? *v : fallback;
  }

  // A list of numbers; a single number is taken as a list of one.
  std::optional<std::vector<double>> numbers(std::string_view key) {
    used_.insert(std::string(key));
    const toml::node* n = table_->get(key);
    if (!n) return std::nullopt;
    return numbers_in(*n, field(key), 0);
  }

  // A list of exactly `count` numbers ("expected 3 numbers, found 2" otherwise).
  std::optional<std::vector<double>> numbers(std::string_view key, std::size_t count) {
    used_.insert(std::string(key));
    const toml::node* n = table_->get(key);
    if (!n) return std::nullopt;
    return numbers_in(*n, field(key), count);
  }

  // A point or direction written [x, y, z].
  std::optional<Eigen::Vector3d> vector3(std::string_view key) {
    const auto v = numbers(key, 3);
    if (!v) return std::nullopt;
    return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  }

  // A list of rows of `columns` numbers each ([[1, 2, 3], [4, 5, 6]]).
  std::optional<std::vector<std::vector<double>>> number_rows(std::string_view key,
                                                              std::size_t columns) {
    used_.insert(std::string(key));
    const toml::node* n = table_->get(key);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected a list of rows of numbers, found " + describe(*n));
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 0; i < a->size(); ++i)
      rows.push_back(numbers_in((*a)[i], field(key) + "[" + std::to_string(i) + "]", columns));
    return rows;
  }

  // A sub-table (or nothing when absent).
  std::optional<TomlTable> table(std::string_view key) {
    used_.insert(std::string(key));
    const toml::node* n = table_->get(key);
    if (!n) return std::nullopt;
    const toml::table* t = n->as_table();
    if (!t) fail(key, "expected a table [" + field(key) + "], found " + describe(*n));
    return TomlTable(*t, file_, field(key));
  }

  // An array of tables ([[key]]), each as a TomlTable.
  std::vector<TomlTable> tables(std::string_view key) {
    used_.insert(std::string(key));
    std::vector<TomlTable> out;
    const toml::node* n = table_->get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a || (!a->empty() && !a->is_array_of_tables()))
      fail(key, "expected an array of tables [[" + field(key) + "]], found " + describe(*n));
    for (std::size_t i = 0; i < a->size(); ++i)
      out.emplace_back(*(*a)[i].as_table(), file_, field(key) + "[" + std::to_string(i) + "]");
    return out;
  }

  // Marks keys as known without reading them (read elsewhere).
  void allow(std::initializer_list<std::string_view> keys) {
    for (auto k : keys) used_.insert(std::string(k));
  }

  // Refuses, before anything more is read, any key that is neither among `keys` nor read
  // already: a misspelt required key ("diamter") is then named as the typo it is, not as the
  // key it was meant to be missing.
  void only_keys(std::initializer_list<std::string_view> keys) {
    allow(keys);
    finish();
  }

  // Names this table in messages as a person calls it ("sequence 'Fx'") instead of by its
  // place in an array ("sequence[0]").
  void rename(std::string path) { path_ = std::move(path); }

  // Refuses any key that was not read or allowed, naming its line and the keys expected.
  void finish() const {
    for (const auto& [key, node] : *table_) {
      if (used_.count(std::string(key.str()))) continue;
      std::string known;
      for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
      const std::string near = closest_match(key.str(), used_);
      throw InputError(file_, toml_line(node), field(key.str()),
                       "unknown key" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                           "; expected one of: " + known);
    }
  }

  static std::string describe(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "the string \"" + std::string(*n.value<std::string>()) + "\"";
      case toml::node_type::integer:
        return "the whole number " + std::to_string(*n.value<std::int64_t>());
      case toml::node_type::floating_point:
        return "the number " + std::to_string(*n.value<double>());
      case toml::node_type::boolean:
        return *n.value<bool>() ? "true" : "false";
      case toml::node_type::array:
        return "a list";
      case toml::node_type::table:
        return "a table";
      default:
        return "a date or time";
    }
  }

 private:
  // The numbers of a list (or of a single number, a list of one); `count` 0 takes any length.
  std::vector<double> numbers_in(const toml::node& n, const std::string& name,
                                 std::size_t count) const {
    std::vector<double> out;
    if (n.is_number()) {
      out.push_back(*n.value<double>());
      if (!std::isfinite(out.back()))
        throw InputError(file_, toml_line(n), name,
                         "expected a finite number, found " + describe(n));
    } else if (const toml::array* a = n.as_array()) {
      for (std::size_t i = 0; i < a->size(); ++i) {
        auto v = (*a)[i].value<double>();  // integers are accepted where reals go
        if (!v || !std::isfinite(*v))
          throw InputError(file_, toml_line((*a)[i]), name + "[" + std::to_string(i) + "]",
                           "expected a finite number, found " + describe((*a)[i]));
        out.push_back(*v);
      }
    } else {
      throw InputError(file_, toml_line(n), name,
                       "expected a list of numbers, found " + describe(n));
    }
    if (count != 0 && out.size() != count)
      throw InputError(
          file_, toml_line(n), name,
          "expected " + std::to_string(count) + " numbers, found " + std::to_string(out.size()));
    return out;
  }

  const toml::table* table_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace tl
