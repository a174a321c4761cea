/// @file config_node.h
/// @brief The document tree of config files: null, scalar, map and sequence nodes, each with the
/// line and column it came from, parsed from YAML text with libyaml's event parser.
///
/// Scalars keep their text and whether they were written plain (unquoted, untagged): a plain
/// `~`, `null`, `Null`, `NULL` or an empty value is a null node, as in YAML 1.2's core schema,
/// while `"null"` or `"5"` stay strings. Maps keep their keys in the order written; a key written
/// twice in one map is an error. Aliases (`*name`) are resolved by copying the anchored node.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rivulet/core/error.h"

namespace rivulet::core {

/// Where a node or key sits: an index into the owner's table of file names, 1-based line and
/// column (0 when unknown, as for --set values). `file` < 0: nowhere recorded.
struct NodeMark {
  int file = -1;
  int line = 0;
  int column = 0;
};

/// One node of a config document.
class ConfigNode {
 public:
  enum class Type : std::uint8_t { Null, Scalar, Map, Sequence };
  struct Entry;

  ConfigNode() = default;
  static ConfigNode scalar(std::string text, bool plain = true, NodeMark mark = {});
  static ConfigNode map(NodeMark mark = {});
  static ConfigNode sequence(NodeMark mark = {});
  static ConfigNode null(NodeMark mark = {});

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::Null; }
  bool is_scalar() const { return type_ == Type::Scalar; }
  bool is_map() const { return type_ == Type::Map; }
  bool is_sequence() const { return type_ == Type::Sequence; }
  const NodeMark& mark() const { return mark_; }
  void set_mark(const NodeMark& mark) { mark_ = mark; }

  /// A scalar's text ("" for other nodes).
  const std::string& text() const;
  /// True for a scalar written without quotes or tag: one whose text may read as a number.
  bool plain() const { return plain_; }
  /// A scalar read as a number: decimal or exponent notation (`90`, `+1.5`, `9e1`), or `.inf`,
  /// `-.inf`, `.nan` (any case). Nothing for other text or nodes.
  std::optional<double> to_double() const;
  /// A scalar read as a whole number: decimal, or `0x`/`0o` hexadecimal/octal.
  std::optional<long long> to_integer() const;
  /// true/false (any case, as YAML 1.2), or YAML 1.1's yes/no/on/off (docs/config.md).
  std::optional<bool> to_bool() const;

  /// A map's entries, in the order written.
  const std::vector<Entry>& entries() const;
  std::vector<Entry>& entries();
  /// The value of a map's key, or nullptr (also for other nodes).
  const ConfigNode* find(std::string_view key) const;
  ConfigNode* find(std::string_view key);
  /// Sets `key` of a map (replacing its value where it exists, else appending); returns it.
  ConfigNode& set(std::string key, ConfigNode value, NodeMark key_mark = {});
  /// Removes `key` from a map; false when absent.
  bool erase(std::string_view key);

  /// A sequence's items.
  const std::vector<ConfigNode>& items() const;
  std::vector<ConfigNode>& items();
  void push_back(ConfigNode item) { items().push_back(std::move(item)); }
  /// Entries of a map, items of a sequence, else 0.
  std::size_t size() const;

  /// This node and every node below it get `mark` (for values given on the command line).
  void mark_all(const NodeMark& mark);

 private:
  Type type_ = Type::Null;
  bool plain_ = true;
  NodeMark mark_;
  // A scalar's text, a map's entries or a sequence's items: a 56-byte node, where a scene of
  // 100k drops holds a million of them.
  std::variant<std::string, std::vector<Entry>, std::vector<ConfigNode>> data_;
};

/// One key of a map and its value.
struct ConfigNode::Entry {
  std::string key;
  NodeMark key_mark;
  ConfigNode value;
};

/// A YAML syntax error (or a duplicate key): `problem()` is the message without its location.
class YamlError : public ConfigError {
 public:
  YamlError(const std::string& located, std::string problem)
      : ConfigError(located), problem_(std::move(problem)) {}
  const std::string& problem() const { return problem_; }

 private:
  std::string problem_;
};

/// Parses the first document of YAML `text` into a tree whose marks carry `file`. An empty
/// document is a null node. Throws YamlError "name:line:column: problem" (`name` stands for the
/// file in the message).
ConfigNode parse_yaml(std::string_view text, const std::string& name, int file = 0);

}  // namespace rivulet::core
