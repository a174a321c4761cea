/// @file config_tree.h
/// @brief Internal helpers of the config code: dotted-key access into config trees, the
/// canonical text of numbers (shortest round-trip form) and of whole trees (the resolved
/// config's YAML), shared by loading, schema and resolved config.
#pragma once

#include <string>

#include "rivulet/core/config_node.h"

namespace rivulet::core::config_detail {

/// Shortest text that reads back as the same double ("0.1", "200", "1e-06").
std::string format_number(double value);
/// Sets `value` at dotted `key` in map `root`, creating intermediate maps.
void set_path(ConfigNode& root, const std::string& key, ConfigNode value);
/// "a.b" from "a" and "b" ("b" when the prefix is empty).
std::string join_key(const std::string& prefix, const std::string& key);
/// A node as error messages show it: 'text', a list, a map, or nothing.
std::string describe(const ConfigNode& node);
/// A value as messages echo it: whole up to 64 bytes, else its start and its size
/// ("7777...7777… (100000 bytes)"), so that a bad 10 MB value is not echoed whole.
std::string shown(const std::string& text);
/// The node at dotted `key` (map keys only) in `root`, or nullptr.
const ConfigNode* get_path(const ConfigNode& root, const std::string& key);
/// The node at a dotted key with list indices ("drops[2].volume_ul"), or nullptr; `entry` gets
/// the map entry holding it when the key ends in a map key.
const ConfigNode* find_key(const ConfigNode& root, const std::string& key,
                           const ConfigNode::Entry** entry = nullptr);
/// The canonical YAML of a tree: keys sorted, block maps, lists of maps as block lists and other
/// lists in flow style, strings quoted only where YAML needs it (as yaml-cpp's emitter wrote it,
/// so hashes of earlier configs hold).
std::string emit_yaml(const ConfigNode& root);

}  // namespace rivulet::core::config_detail
