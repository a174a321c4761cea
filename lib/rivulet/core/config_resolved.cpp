// A resolved config: typed getters by dotted key, the canonical YAML text (keys sorted, defaults
// included) and its FNV-1a 64 hash, which output metadata and checkpoints carry.
#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "rivulet/core/config.h"
#include "rivulet/core/config_tree.h"

namespace rivulet::core {

namespace config_detail {

std::string format_number(double value) {
  if (value == 0) return "0";  // no "-0"
  return fmt::format("{}", value);
}

void set_path(YAML::Node& root, const std::string& key, const YAML::Node& value) {
  YAML::Node node = root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (dot == std::string::npos) {
      node[part] = value;
      return;
    }
    const YAML::Node existing = static_cast<const YAML::Node&>(node)[part];
    if (!existing || !existing.IsMap()) node[part] = YAML::Node(YAML::NodeType::Map);
    const YAML::Node child = node[part];
    node.reset(child);
    start = dot + 1;
  }
}

std::string join_key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string describe(const YAML::Node& node) {
  if (!node || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "'" + node.Scalar() + "'";
}

YAML::Node get_path(const YAML::Node& root, const std::string& key) {
  YAML::Node node = root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    // Iterating, not operator[]: yaml-cpp's lookup by key allocates in the tree's shared memory,
    // which would make concurrent reads of one ResolvedConfig a data race.
    YAML::Node child(YAML::NodeType::Undefined);
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.Scalar() == part) {
        child.reset(it->second);
        break;
      }
    }
    if (!child.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    if (dot == std::string::npos) return child;
    node.reset(child);
    start = dot + 1;
  }
}

}  // namespace config_detail

namespace {

using config_detail::get_path;

bool has_map(const YAML::Node& node) {
  if (node.IsMap()) return true;
  if (!node.IsSequence()) return false;
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (has_map(node[i])) return true;
  }
  return false;
}

void emit(YAML::Emitter& out, const YAML::Node& node) {
  if (node.IsMap()) {
    std::vector<std::string> keys;
    for (auto it = node.begin(); it != node.end(); ++it) keys.push_back(it->first.Scalar());
    std::sort(keys.begin(), keys.end());
    out << YAML::BeginMap;
    for (const auto& key : keys) {
      out << YAML::Key << key << YAML::Value;
      emit(out, node[key]);
    }
    out << YAML::EndMap;
  } else if (node.IsSequence()) {
    out << (has_map(node) ? YAML::Block : YAML::Flow) << YAML::BeginSeq;
    for (std::size_t i = 0; i < node.size(); ++i) emit(out, node[i]);
    out << YAML::EndSeq;
  } else if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    const bool reads_as_null = s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
    if (reads_as_null) out << YAML::DoubleQuoted;
    out << s;
  } else {
    out << YAML::Null;
  }
}

double to_double(const YAML::Node& node, const std::string& key) {
  double value = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    throw std::logic_error(fmt::format("config key '{}' is not a number", key));
  }
  return value;
}

std::pair<double, double> to_pair(const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 2) {
    throw std::logic_error(fmt::format("config key '{}' is not [x, y]", key));
  }
  return {to_double(node[0], key), to_double(node[1], key)};
}

}  // namespace

namespace {

YAML::Node required(const YAML::Node& tree, const std::string& key) {
  YAML::Node node = get_path(tree, key);
  if (!node || node.IsNull()) {
    throw std::logic_error(fmt::format("config key '{}' is not in the resolved config", key));
  }
  return node;
}

}  // namespace

double ResolvedConfig::number(const std::string& key) const {
  return to_double(required(tree_, key), key);
}

long long ResolvedConfig::integer(const std::string& key) const {
  long long value = 0;
  if (!YAML::convert<long long>::decode(required(tree_, key), value)) {
    throw std::logic_error(fmt::format("config key '{}' is not an integer", key));
  }
  return value;
}

bool ResolvedConfig::boolean(const std::string& key) const {
  bool value = false;
  if (!YAML::convert<bool>::decode(required(tree_, key), value)) {
    throw std::logic_error(fmt::format("config key '{}' is not a boolean", key));
  }
  return value;
}

std::string ResolvedConfig::string(const std::string& key) const {
  const YAML::Node node = required(tree_, key);
  if (!node.IsScalar()) throw std::logic_error(fmt::format("config key '{}' is not a string", key));
  return node.Scalar();
}

bool ResolvedConfig::has(const std::string& key) const {
  const YAML::Node node = get_path(tree_, key);
  return node && !node.IsNull();
}

std::pair<double, double> ResolvedConfig::vec2(const std::string& key) const {
  return to_pair(required(tree_, key), key);
}

Animated ResolvedConfig::animated(const std::string& key) const {
  const YAML::Node node = required(tree_, key);
  if (node.IsScalar()) return Animated(to_double(node, key));
  std::vector<std::pair<double, double>> keys;
  for (std::size_t i = 0; i < node.size(); ++i) keys.push_back(to_pair(node[i], key));
  return Animated(std::move(keys));
}

AnimatedVec2 ResolvedConfig::animated_vec2(const std::string& key) const {
  const YAML::Node node = required(tree_, key);
  if (node.IsSequence() && node.size() == 2 && node[0].IsScalar()) {
    const auto [x, y] = to_pair(node, key);
    return AnimatedVec2(x, y);
  }
  std::vector<std::pair<double, double>> xs, ys;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node k = node[i];
    if (!k.IsSequence() || k.size() != 2) {
      throw std::logic_error(fmt::format("config key '{}' is not animated [x, y]", key));
    }
    const double frame = to_double(k[0], key);
    const auto [x, y] = to_pair(k[1], key);
    xs.emplace_back(frame, x);
    ys.emplace_back(frame, y);
  }
  return AnimatedVec2(Animated(std::move(xs)), Animated(std::move(ys)));
}

std::vector<ResolvedConfig> ResolvedConfig::list(const std::string& key) const {
  const YAML::Node node = required(tree_, key);
  if (!node.IsSequence()) throw std::logic_error(fmt::format("config key '{}' is not a list", key));
  std::vector<ResolvedConfig> items;
  for (std::size_t i = 0; i < node.size(); ++i) {
    ResolvedConfig resolved;
    resolved.tree_ = node[i];
    items.push_back(std::move(resolved));
  }
  return items;
}

std::string ResolvedConfig::to_yaml() const {
  YAML::Emitter out;
  emit(out, tree_);
  return std::string(out.c_str()) + "\n";
}

std::string ResolvedConfig::hash() const {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : to_yaml()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace rivulet::core
