#pragma once
// Reads the keys of one TOML table into typed fields and records an issue (file, line, field) for
// every key of the wrong type and every key it does not know. Shared by the unit configuration
// and the calibration file, and by the driftless program's [[fault]] tables, so all of them
// report problems the same way.
#include <fmt/format.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "driftless/firmware/config_file.hpp"

namespace driftless::fw::detail {

inline int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// Integers count as numbers too: "dwell_s = 10" must not be an error.
inline std::optional<double> number_of(const toml::node* node) {
  if (node == nullptr || !(node->is_floating_point() || node->is_integer())) return std::nullopt;
  return node->value<double>();
}

// Reads the keys of one table into typed fields, recording an issue for every key that is of the
// wrong type or out of place, and for every key it does not know.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string prefix, const std::string& file, std::vector<ConfigIssue>& issues)
      : table_(table), prefix_(std::move(prefix)), file_(file), issues_(issues) {}

  ~TableReader() {
    for (auto&& [key, node] : table_) {
      if (known_.count(std::string(key.str())) == 0)
        issues_.push_back({file_, line_of(node), field(key.str()), "unknown key (misspelt, or from a newer version?)"});
    }
  }
  TableReader(const TableReader&) = delete;
  TableReader& operator=(const TableReader&) = delete;

  // An empty key is valid TOML (`"" = 1`); it is named as the file spells it, so no issue names no field.
  std::string field(std::string_view key) const {
    const std::string name = key.empty() ? std::string("\"\"") : std::string(key);
    return prefix_.empty() ? name : prefix_ + "." + name;
  }
  bool has(std::string_view key) const { return table_.contains(key); }
  // A key read by hand (or not to be judged): not reported as unknown.
  void accept(std::string_view key) { known_.insert(std::string(key)); }

  void number(std::string_view key, double& out) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    if (auto v = number_of(node)) {
      // TOML has inf and nan; no field of either file means either.
      if (std::isfinite(*v)) out = *v;
      else issue(*node, key, "must be a finite number (inf and nan are not accepted)");
    } else {
      issue(*node, key, "must be a number");
    }
  }

  template <typename Int>
  void integer(std::string_view key, Int& out, long long min, long long max) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto v = node->value_exact<std::int64_t>();
    if (!v) {
      issue(*node, key, "must be a whole number");
    } else if (*v < min || *v > max) {
      issue(*node, key, fmt::format("must be between {} and {} (is {})", min, max, *v));
    } else {
      out = static_cast<Int>(*v);
    }
  }

  void boolean(std::string_view key, bool& out) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    if (auto v = node->value_exact<bool>()) {
      out = *v;
    } else {
      issue(*node, key, "must be true or false");
    }
  }

  void text(std::string_view key, std::string& out) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    if (auto v = node->value_exact<std::string>()) {
      out = *v;
    } else {
      issue(*node, key, "must be a string");
    }
  }

  void vector3(std::string_view key, Eigen::Vector3d& out) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const toml::array* a = node->as_array();
    if (a == nullptr || a->size() != 3 || !read_numbers(*a, out.data(), 3))
      issue(*node, key, "must be an array of three finite numbers");
  }

  void matrix3(std::string_view key, Eigen::Matrix3d& out) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const toml::array* rows = node->as_array();
    bool ok = rows != nullptr && rows->size() == 3;
    for (std::size_t r = 0; ok && r < 3; ++r) {
      const toml::node* row_node = rows->get(r);
      const toml::array* row = row_node != nullptr ? row_node->as_array() : nullptr;
      Eigen::Vector3d v;
      ok = row != nullptr && row->size() == 3 && read_numbers(*row, v.data(), 3);
      if (ok) out.row(static_cast<Eigen::Index>(r)) = v.transpose();
    }
    if (!ok) issue(*node, key, "must be three rows of three finite numbers, e.g. [[1,0,0],[0,1,0],[0,0,1]]");
  }

  void strings(std::string_view key, std::vector<std::string>& out) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const toml::array* a = node->as_array();
    std::vector<std::string> values;
    bool ok = a != nullptr;
    for (std::size_t i = 0; ok && i < a->size(); ++i) {
      const auto v = a->get(i)->value_exact<std::string>();
      ok = v.has_value();
      if (ok) values.push_back(*v);
    }
    if (ok) {
      out = std::move(values);
    } else {
      issue(*node, key, "must be an array of strings");
    }
  }

  // An array of tables (`[[name]]`) that another reader reads: known here, checked for its shape only.
  const toml::array* table_array(std::string_view key) {
    const toml::node* node = find(key);
    if (node == nullptr) return nullptr;
    const toml::array* a = node->as_array();
    if (a != nullptr && (a->empty() || a->is_array_of_tables())) return a;
    issue(*node, key, "must be tables, each starting [[" + std::string(key) + "]]");
    return nullptr;
  }

  const toml::table* subtable(std::string_view key) {
    const toml::node* node = find(key);
    if (node == nullptr) return nullptr;
    if (const toml::table* t = node->as_table()) return t;
    issue(*node, key, "must be a table");
    return nullptr;
  }

  int line(std::string_view key) const {
    const toml::node* node = table_.get(key);
    return node != nullptr ? line_of(*node) : 0;
  }

 private:
  const toml::node* find(std::string_view key) {
    known_.insert(std::string(key));
    return table_.get(key);
  }
  static bool read_numbers(const toml::array& a, double* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto v = number_of(a.get(i));
      if (!v || !std::isfinite(*v)) return false;
      out[i] = *v;
    }
    return true;
  }
  void issue(const toml::node& node, std::string_view key, std::string message) {
    issues_.push_back({file_, line_of(node), field(key), std::move(message)});
  }

  const toml::table& table_;
  std::string prefix_;
  const std::string& file_;
  std::vector<ConfigIssue>& issues_;
  std::set<std::string> known_;
};

// A whole file's text, or nullopt with why it could not be read recorded.
inline std::optional<std::string> read_file_text(const std::string& path, std::vector<ConfigIssue>& issues) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    issues.push_back({path, 0, "(file)", "cannot be read (does it exist, and may this user read it?)"});
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Loads a file with `load_text(text, path)`, or says it cannot be read in a Load's issues.
template <typename Load, typename LoadText>
Load load_file(const std::string& path, LoadText&& load_text) {
  Load result;
  const std::optional<std::string> text = read_file_text(path, result.issues);
  return text ? load_text(*text, path) : result;
}

// The parsed document, or nullopt with the syntax error (file, line) recorded.
inline std::optional<toml::table> parse_document(const std::string& text, const std::string& source_name,
                                                 std::vector<ConfigIssue>& issues) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    issues.push_back({source_name, static_cast<int>(e.source().begin.line), "(syntax)", std::string(e.description())});
    return std::nullopt;
  }
}

}  // namespace driftless::fw::detail
