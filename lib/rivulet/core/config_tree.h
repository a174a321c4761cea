/// @file config_tree.h
/// @brief Internal helpers of the config code: dotted-key access into yaml-cpp trees and the
/// canonical text of numbers (shortest round-trip form), shared by schema and resolved config.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace rivulet::core::config_detail {

/// Shortest text that reads back as the same double ("0.1", "200", "1e-06").
std::string format_number(double value);
/// Sets `value` at dotted `key` in map `root`, creating intermediate maps.
void set_path(YAML::Node& root, const std::string& key, const YAML::Node& value);
/// "a.b" from "a" and "b" ("b" when the prefix is empty).
std::string join_key(const std::string& prefix, const std::string& key);
/// A node as error messages show it: 'text', a list, a map, or nothing.
std::string describe(const YAML::Node& node);
/// The node at dotted `key` in `root`, or an undefined node.
YAML::Node get_path(const YAML::Node& root, const std::string& key);

}  // namespace rivulet::core::config_detail
