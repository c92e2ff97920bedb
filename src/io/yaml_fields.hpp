#pragma once
// Small helpers that read typed fields from yaml-cpp nodes and turn every problem into an
// io::InputError with the file, line and dotted field name.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "tss/core/number_text.hpp"
#include "tss/io/input_error.hpp"

namespace tss::io::detail {

// A number as a person would write it in the file (%g).
using core::number_text;

// 1-based line of a node; 1 for a node the file does not have (callers with a key that may be
// defaulted use FieldReader::fail_key, which points at the section instead).
inline int line_of(const YAML::Node& node) {
  if (!node.IsDefined()) return 1;
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 1;
}

// The line of the `---` that starts a file's second YAML document (a first `---` before any
// content opens the first one), or 0.
inline int second_document_line(const std::string& yaml_text) {
  int line = 0;
  bool content = false;
  std::size_t start = 0;
  while (start <= yaml_text.size()) {
    const std::size_t end = std::min(yaml_text.find('\n', start), yaml_text.size());
    const std::string text = yaml_text.substr(start, end - start);
    ++line;
    const bool marker = text.rfind("---", 0) == 0 &&
                        (text.size() == 3 || text[3] == ' ' || text[3] == '\t' || text[3] == '\r');
    if (marker && content) return line;
    const std::size_t first = text.find_first_not_of(" \t\r");
    if (!marker && first != std::string::npos && text[first] != '#') content = true;
    if (marker) content = true;  // `--- value` or a first marker: what follows is the document
    start = end + 1;
  }
  return 0;
}

// yaml-cpp keeps a key given twice and node[key] finds the first, so the second value would be
// ignored while the file shows it: every mapping's keys must be distinct, at any depth.
inline void reject_duplicate_keys(const YAML::Node& node, const std::string& path,
                                  const std::string& file_label, int depth = 0) {
  if (depth > 64) throw InputError(file_label, line_of(node), path + ": nested too deeply");
  if (node.IsMap()) {
    std::vector<std::pair<std::string, int>> seen;
    for (const auto& pair : node) {
      const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : "?";
      const std::string field = path.empty() ? key : path + "." + key;
      if (pair.first.IsScalar()) {
        const int line = line_of(pair.first);
        for (const auto& [other, other_line] : seen) {
          if (other == key)
            throw InputError(file_label, line,
                             field + ": given twice (first at line " +
                                 std::to_string(other_line) + "): a key may appear once");
        }
        seen.emplace_back(key, line);
      }
      reject_duplicate_keys(pair.second, field, file_label, depth + 1);
    }
  } else if (node.IsSequence()) {
    int i = 0;
    for (const auto& item : node)
      reject_duplicate_keys(item, path + "[" + std::to_string(i++) + "]", file_label, depth + 1);
  }
}

// Parses a whole file: one YAML document (a second one, after `---`, would be ignored), keys
// given once, and a mapping at the top level. The second document is found in the text, not by
// YAML::LoadAll, which loops without end on some broken input (a line starting with ','; the
// fuzzer's find) and would parse what is refused anyway.
inline YAML::Node load_document(const std::string& yaml_text, const std::string& file_label) {
  if (const int line = second_document_line(yaml_text); line > 0) {
    throw InputError(file_label, line,
                     "a second YAML document starts here ('---'): a file holds one document, "
                     "and the rest would be ignored");
  }
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(
        file_label, e.mark.line + 1,
        "YAML syntax error at column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file_label, 1, "expected a mapping at the top level");
  reject_duplicate_keys(root, "", file_label);
  return root;
}

// Runs `parse` and turns any yaml-cpp exception it lets through (a node used as the wrong kind
// somewhere no explicit check caught) into an InputError at the node's line.
template <typename Parse>
auto with_yaml_errors_located(const std::string& file_label, Parse&& parse) {
  try {
    return parse();
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own words ("bad conversion", "invalid node") mean nothing to a user of this
    // file format: say what kind of problem it is, at its line.
    (void)e.msg;
    throw InputError(file_label, e.mark.is_null() ? 1 : e.mark.line + 1,
                     "unexpected structure here: a mapping, a list or a value stands where the "
                     "maneuver format expects another (docs/maneuver-format.md)");
  }
}

struct FieldReader {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const {
    throw InputError(file, line_of(at), message);
  }

  // An error about `key` of `section` (field: its dotted name): at the key's line when the
  // file gives it, else at the section's line, saying that the value was the default.
  [[noreturn]] void fail_key(const YAML::Node& section, const char* key, const std::string& field,
                             const std::string& default_text, const std::string& message) const {
    if (section[key]) fail(section[key], field + ": " + message);
    fail(section, field + " (default " + default_text + "): " + message);
  }

  YAML::Node require(const YAML::Node& parent, const std::string& key,
                     const std::string& field) const {
    if (!parent.IsMap()) fail(parent, field + ": expected a mapping");
    YAML::Node child = parent[key];
    if (!child) fail(parent, "missing required field '" + field + "'");
    return child;
  }

  void reject_unknown_keys(const YAML::Node& map, std::initializer_list<const char*> allowed,
                           const std::string& where) const {
    reject_unknown_keys(map, std::vector<const char*>(allowed), where);
  }
  void reject_unknown_keys(const YAML::Node& map, const std::vector<const char*>& allowed,
                           const std::string& where) const {
    if (!map.IsMap()) fail(map, (where.empty() ? "the file" : where) + ": expected a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "(a non-scalar key)";
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known)
        fail(kv.first, "unknown key '" + key + "'" + (where.empty() ? "" : " in " + where));
    }
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field + ": expected a number");
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, field + ": expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) fail(node, field + ": must be finite");
    return value;
  }

  bool flag(const YAML::Node& node, const std::string& field) const {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
      const std::string given = node.IsScalar() ? node.Scalar() : "";
      fail(node, field + ": expected true or false, got '" + given + "'");
    }
    return value;
  }

  double positive(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (!(v > 0.0)) fail(node, field + ": must be positive, got " + node.Scalar());
    return v;
  }

  // A fixed-size matrix written as a sequence of rows.
  template <typename Matrix>
  Matrix matrix(const YAML::Node& node, const std::string& field) const {
    const int rows = static_cast<int>(Matrix::RowsAtCompileTime);
    const int cols = static_cast<int>(Matrix::ColsAtCompileTime);
    const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
    if (!node.IsSequence() || static_cast<int>(node.size()) != rows) {
      fail(node, field + ": expected a " + shape + " matrix (" + std::to_string(rows) + " rows)");
    }
    Matrix m;
    for (int i = 0; i < rows; ++i) {
      const YAML::Node row = node[i];
      if (!row.IsSequence() || static_cast<int>(row.size()) != cols) {
        fail(row, field + ": row " + std::to_string(i + 1) + " must have " + std::to_string(cols) +
                      " entries (" + shape + " matrix)");
      }
      for (int j = 0; j < cols; ++j) {
        m(i, j) = number(row[j],
                         field + "[" + std::to_string(i + 1) + "][" + std::to_string(j + 1) + "]");
      }
    }
    return m;
  }
};

}  // namespace tss::io::detail
