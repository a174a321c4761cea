/// @file config.h
/// @brief YAML configs (read with libyaml into config_node.h trees) resolved against a schema into
/// typed, unit-suffixed values.
///
/// A Config is loaded from a file (following `extends: preset-name-or-path`, recursively, with
/// the including file's keys winning), then `--set a.b=value` overrides are applied, then a
/// Schema resolves it: every key is checked against the schema (unknown keys are errors that
/// suggest the nearest valid key), every value is type- and range-checked, and defaults fill
/// what is absent. Errors carry "file:line:column" of the offending value and the full key:
///
///   c.yaml:3:14: unknown key 'surface.recieving_deg'; did you mean 'surface.receding_deg'?
///   c.yaml:2:12: pane.tilt_deg = 200 is out of range [0, 180]
///
/// Unit suffixes: _m _mm _deg _ul _s _m_s _mm_h _c; plain fractions (humidity) are 0-1.
/// The resolved config prints back as YAML (keys sorted, defaults included) and hashes
/// (FNV-1a 64 of that YAML, as 16 hex digits) for output metadata and checkpoint checks.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rivulet/core/animated.h"
#include "rivulet/core/config_node.h"

namespace rivulet::core {

/// Where a value came from, for error messages.
struct SourceLocation {
  std::string file;  ///< path of the YAML file, "--set" for overrides, or a given name
  int line = 0;      ///< 1-based; 0 when unknown
  int column = 0;    ///< 1-based; 0 when unknown
  /// "file:line:column" (or just "file" when the line is unknown).
  std::string str() const;
};

/// A YAML document as loaded, before validation. Every node keeps its location.
class Config {
 public:
  /// Loads `path`, following `extends:` (a preset name looked up in `preset_dirs` as
  /// NAME.yaml, or a path relative to the including file). A cycle is an error.
  static Config load_file(const std::string& path,
                          const std::vector<std::string>& preset_dirs = default_preset_dirs());
  /// Parses YAML text; `name` stands for the file in messages.
  static Config load_string(const std::string& yaml, const std::string& name = "<string>",
                            const std::vector<std::string>& preset_dirs = default_preset_dirs());
  /// Applies one override "a.b.c=value"; the value is parsed as YAML (so "[1, 2]" is a list).
  void apply_set(const std::string& assignment);

  /// The merged tree (a map).
  const ConfigNode& root() const { return root_; }
  /// Location of the value at a dotted key, or {} if unknown.
  SourceLocation location(const std::string& key) const;
  /// Location of a node of root() (its mark, with the file name of the file that set it).
  SourceLocation location_of(const NodeMark& mark) const;
  /// Location of the key itself (where an unknown key is reported), or location(key).
  SourceLocation key_location(const std::string& key) const;
  /// A path read from `key`, made relative to the folder of the file that set it (a preset's
  /// map path is relative to the preset); paths from --set or absolute paths are unchanged.
  std::string path_from(const std::string& key, const std::string& path) const;

  /// The folders searched for presets: $RIVULET_PRESETS, the source tree's config/presets,
  /// the installed share/rivulet/config/presets.
  static std::vector<std::string> default_preset_dirs();

 private:
  ConfigNode root_ = ConfigNode::map();
  std::vector<std::string> files_;  ///< the file names that marks index
  friend class ConfigLoader;
};

/// What a key may hold.
enum class ValueKind { Number, Integer, Bool, String, Vec2, Animated, AnimatedVec2, List, Vec3 };

/// One key of a Schema.
struct KeySpec {
  std::string key;  ///< dotted, e.g. "pane.tilt_deg"; for list items see Schema::add_list
  ValueKind kind = ValueKind::Number;
  ConfigNode default_value;  ///< null: the key is optional with no value
  double min = -1e300;       ///< inclusive range for numbers (and each animated key value)
  double max = 1e300;
  std::vector<std::string> choices;  ///< allowed strings for String keys (empty: any)
  std::string help;                  ///< one line, for docs and --help
};

class ResolvedConfig;

/// The set of valid keys. Modules add their keys; one Schema resolves a whole config.
class Schema {
 public:
  Schema& number(const std::string& key, double default_value, double min, double max,
                 const std::string& help = "");
  Schema& integer(const std::string& key, long long default_value, long long min, long long max,
                  const std::string& help = "");
  Schema& boolean(const std::string& key, bool default_value, const std::string& help = "");
  Schema& string(const std::string& key, const std::string& default_value,
                 std::vector<std::string> choices = {}, const std::string& help = "");
  /// A string key with no default (e.g. an optional map path).
  Schema& optional_string(const std::string& key, const std::string& help = "");
  Schema& vec2(const std::string& key, std::optional<std::pair<double, double>> default_value,
               double min, double max, const std::string& help = "");
  /// A 3-vector [x, y, z] (world-space velocities), each component in [min, max].
  Schema& vec3(const std::string& key, std::array<double, 3> default_value, double min, double max,
               const std::string& help = "");
  /// A number or [[frame, value], ...] keys.
  Schema& animated(const std::string& key, double default_value, double min, double max,
                   const std::string& help = "");
  /// A [x, y] or [[frame, [x, y]], ...] keys.
  Schema& animated_vec2(const std::string& key, std::optional<std::pair<double, double>> dflt,
                        double min, double max, const std::string& help = "");
  /// A list of maps whose items are checked against `item` (keys relative to the item).
  Schema& list(const std::string& key, Schema item, const std::string& help = "");
  /// Adds every key of `other` (one module's keys into the schema of a whole command). A key in
  /// both is a programming error (std::logic_error).
  Schema& include(const Schema& other);

  /// Validates `config` and fills defaults. Throws ConfigError naming location, key, value,
  /// and range or nearest valid key.
  ResolvedConfig resolve(const Config& config) const;

  const std::vector<KeySpec>& keys() const { return keys_; }
  const Schema* item_schema(const std::string& list_key) const;

 private:
  Schema& add(KeySpec spec);
  std::vector<KeySpec> keys_;
  std::map<std::string, Schema> items_;
};

/// A validated config: typed getters by dotted key (a key not in the schema is a logic error).
/// The getters only read, so one ResolvedConfig may be read from several threads at once.
class ResolvedConfig {
 public:
  double number(const std::string& key) const;
  long long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  /// True when an optional key (optional_string, vec2 without default) has a value.
  bool has(const std::string& key) const;
  std::pair<double, double> vec2(const std::string& key) const;
  std::array<double, 3> vec3(const std::string& key) const;
  Animated animated(const std::string& key) const;
  AnimatedVec2 animated_vec2(const std::string& key) const;
  /// The items of a list key, each resolved against the item schema.
  std::vector<ResolvedConfig> list(const std::string& key) const;

  /// The whole resolved config as YAML text (sorted keys, defaults included).
  std::string to_yaml() const;
  /// 16 hex digits of FNV-1a 64 over to_yaml().
  std::string hash() const;
  /// The resolved tree (numbers in canonical text; strings as non-plain scalars).
  const ConfigNode& tree() const;

 private:
  std::shared_ptr<const ConfigNode> root_;  ///< shared by the items that list() returns
  const ConfigNode* tree_ = nullptr;
  friend class Schema;
};

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The name of `names` nearest to `word` by edit distance when it is reasonably close (at most
/// max(2, |word|/3) edits), else "". For "did you mean" in messages (presets, choices, commands).
std::string nearest_name(const std::string& word, const std::vector<std::string>& names);

}  // namespace rivulet::core
