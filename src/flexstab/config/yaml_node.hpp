// A YAML node that knows its file and its path in the document (case.conditions[1].mach),
// so that every input error can name the file, the line, the field, what was expected and
// what was found. Shared by every YAML reader in config/.
#pragma once
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fmt/format.h>
#include <set>
#include <string>
#include <vector>

#include "flexstab/config/avl_model.hpp"
#include "flexstab/core/error.hpp"

namespace flexstab::config {

/// A YAML node with the file name, so that every error can say where it happened. A key
/// written without a value reports its own line; a missing key the line of the key that
/// encloses it (where it should have been written).
struct Node {
  const std::string& file;
  YAML::Node node;
  std::string path;
  int fallback_line = 0;  ///< line of the enclosing key, for a missing key
  int key_line = 0;       ///< line of this node's own key (0: absent, or the document root)

  int line() const {
    if (node.IsDefined() && !node.IsNull()) return node.Mark().line + 1;
    return key_line > 0 ? key_line : fallback_line;
  }
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw InputError(file, line(), path, expected, found);
  }
  std::string found() const {
    if (!node.IsDefined() || node.IsNull()) return "nothing";
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    return node.IsSequence() ? "a list" : "a mapping";
  }
  bool has(const std::string& key) const {
    return node.IsMap() && node[key].IsDefined() && !node[key].IsNull();
  }
  Node operator[](const std::string& key) const {
    // yaml-cpp answers a missing key with an invalid node whose every query throws
    // ("invalid node"); an undefined node instead, so that the error names file and line.
    const bool present = node.IsMap() && node[key].IsDefined();
    Node child{file, present ? node[key] : YAML::Node(YAML::NodeType::Undefined), path + "." + key,
               key_line > 0 ? key_line : line(), 0};
    if (node.IsMap())
      for (const auto& kv : node)
        if (kv.first.Scalar() == key) child.key_line = kv.first.Mark().line + 1;
    return child;
  }
  Node at(std::size_t i) const { return Node{file, node[i], fmt::format("{}[{}]", path, i), line(), 0}; }
  double number() const {
    if (!node.IsScalar()) fail("a number", found());
    try {
      const double v = node.as<double>();
      if (!std::isfinite(v)) fail("a finite number", found());
      return v;
    } catch (const YAML::Exception&) {
      fail("a number", found());
    }
  }
  double positive() const {
    const double v = number();
    if (!(v > 0)) fail("a positive number", found());
    return v;
  }
  double number_or(const std::string& key, double def) const { return has(key) ? (*this)[key].number() : def; }
  int integer() const {
    const double v = number();
    // The range first: converting a double beyond int's range is undefined behaviour (the
    // fuzzer's nchord: 1e30). 1e9 is the AVL reader's bound too (avl_reader.cpp, as_int).
    if (v != std::floor(v) || !(std::abs(v) < 1e9)) fail("an integer (|n| < 1e9)", found());
    return static_cast<int>(v);
  }
  std::string text() const {
    if (!node.IsScalar()) fail("a string", found());
    return node.Scalar();
  }
  bool flag() const {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail("true or false", found());
    }
  }
  Vec3 vec3() const {
    if (!node.IsSequence() || node.size() != 3) fail("a list of three numbers [x, y, z]", found());
    return {at(0).number(), at(1).number(), at(2).number()};
  }
  void mapping() const {
    if (!node.IsMap()) fail("a mapping", found());
  }
  void only(const std::set<std::string>& keys) const {
    mapping();
    for (const auto& kv : node) {
      const std::string k = kv.first.Scalar();
      if (!keys.count(k)) {
        std::string list;
        for (const auto& s : keys) list += (list.empty() ? "" : ", ") + s;
        throw InputError(file, kv.first.Mark().line + 1, path + "." + k, "one of: " + list, "'" + k + "' (an unknown key)");
      }
    }
  }
  /// Exactly one of the keys is given; returns it.
  std::string one_of(const std::vector<std::string>& keys) const {
    std::string given, list, all;
    int count = 0;
    for (const auto& k : keys) {
      all += (all.empty() ? "" : ", ") + k;
      if (has(k)) given = k, list += (list.empty() ? "" : ", ") + k, ++count;
    }
    if (count != 1) fail("exactly one of: " + all, count == 0 ? "none" : list);
    return given;
  }
};

/// Load a YAML file; InputError for a missing file, a syntax error, or a key given twice in
/// one mapping (naming both lines).
YAML::Node load_yaml(const std::string& path);

}  // namespace flexstab::config
