// Typed reading of YAML documents for the loaders (world files, map files): every problem is a
// WorldFileError that names the file, the line and the field.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "rrt_replanner/world/world_loader.h"

namespace rrt_replanner {

// Reads typed fields out of YAML nodes and turns every problem into a WorldFileError that names
// the file, the line and the field. `line` of a missing field is the line of its parent.
class FieldReader {
 public:
  explicit FieldReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const {
    const int line = node.Mark().is_null() ? 1 : node.Mark().line + 1;
    throw WorldFileError(file_, line, field, what);
  }

  // A map whose keys are all in `allowed`, each at most once.
  void expectMap(const YAML::Node& node, const std::string& field,
                 const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(node, field, "expected a map");
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      const std::string key_field = field.empty() ? key : field + "." + key;
      if (allowed.count(key) == 0) fail(entry.first, key_field, "unknown key");
      if (!seen.insert(key).second) fail(entry.first, key_field, "duplicate key");
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key,
                     const std::string& field) const {
    const YAML::Node value = map[key];
    if (!value) fail(map, join(field, key), "missing field");
    return value;
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected a number");
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, field, "expected a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) fail(node, field, "must be finite");
    return value;
  }

  double positive(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (!(value > 0.0)) fail(node, field, "must be positive");
    return value;
  }

  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, field, "expected a non-empty string");
    return node.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& field,
                              const size_t count) const {
    if (!node.IsSequence() || node.size() != count) {
      fail(node, field, "expected a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> values;
    for (size_t i = 0; i < count; ++i) {
      values.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
    }
    return values;
  }

  static std::string join(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// One of a fixed set of words, e.g. a path mode.
template <typename Enum>
Enum readChoice(const FieldReader& reader, const YAML::Node& node, const std::string& field,
                const std::vector<std::pair<std::string, Enum>>& choices) {
  const std::string value = reader.text(node, field);
  std::string expected;
  for (const auto& [word, choice] : choices) {
    if (word == value) return choice;
    expected += (expected.empty() ? "'" : " or '") + word + "'";
  }
  reader.fail(node, field, "expected " + expected + ", got '" + value + "'");
}

// The file's text; a WorldFileError at line 0 when it cannot be opened.
std::string readTextFile(const std::string& file);

// The document's root node; a YAML error is a WorldFileError at its line, an empty document one
// at line 1.
YAML::Node loadYaml(const std::string& yaml_text, const std::string& file);

}  // namespace rrt_replanner
