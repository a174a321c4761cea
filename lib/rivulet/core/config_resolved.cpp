// A resolved config: typed getters by dotted key, the canonical YAML text (keys sorted, defaults
// included, config_emit.cpp) and its FNV-1a 64 hash, which output metadata and checkpoints carry;
// and the dotted-key helpers of the config trees.
#include <algorithm>
#include <charconv>
#include <stdexcept>

#include <fmt/format.h>

#include "rivulet/core/config.h"
#include "rivulet/core/config_tree.h"
#include "rivulet/core/message_text.h"

namespace rivulet::core {

namespace config_detail {

std::string format_number(double value) {
  if (value == 0) return "0";  // no "-0"
  return fmt::format("{}", value);
}

void set_path(ConfigNode& root, const std::string& key, ConfigNode value) {
  ConfigNode* node = &root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (dot == std::string::npos) {
      node->set(std::move(part), std::move(value));
      return;
    }
    ConfigNode* child = node->find(part);
    if (!child || !child->is_map()) child = &node->set(std::move(part), ConfigNode::map());
    node = child;
    start = dot + 1;
  }
}

std::string join_key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string describe(const ConfigNode& node) {
  if (node.is_null()) return "nothing";
  if (node.is_map()) return "a map";
  if (node.is_sequence()) return "a list";
  return "'" + shown(node.text()) + "'";
}

std::string shown(const std::string& text) {
  return shortened(text, 64);
}

const ConfigNode* get_path(const ConfigNode& root, const std::string& key) {
  const ConfigNode* node = &root;
  std::size_t start = 0;
  while (node) {
    const std::size_t dot = key.find('.', start);
    const std::string_view part =
        std::string_view(key).substr(start, dot == std::string::npos ? dot : dot - start);
    node = node->find(part);
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
  return nullptr;
}

const ConfigNode* find_key(const ConfigNode& root, const std::string& key,
                           const ConfigNode::Entry** entry) {
  const ConfigNode* node = &root;
  const ConfigNode::Entry* last_entry = nullptr;
  std::size_t pos = 0;
  while (node && pos <= key.size()) {
    const std::size_t end = key.find_first_of(".[", pos);
    const std::string_view name =
        std::string_view(key).substr(pos, end == std::string::npos ? end : end - pos);
    last_entry = nullptr;
    if (!name.empty()) {
      if (!node->is_map()) return nullptr;
      const auto& entries = node->entries();
      const auto it = std::find_if(entries.begin(), entries.end(),
                                   [&](const ConfigNode::Entry& e) { return e.key == name; });
      if (it == entries.end()) return nullptr;
      last_entry = &*it;
      node = &it->value;
    }
    pos = end;
    while (pos != std::string::npos && key[pos] == '[') {  // list indices
      const std::size_t close = key.find(']', pos);
      if (close == std::string::npos || !node->is_sequence()) return nullptr;
      std::size_t index = 0;
      const auto [p, ec] = std::from_chars(key.data() + pos + 1, key.data() + close, index);
      if (ec != std::errc() || p != key.data() + close || index >= node->size()) return nullptr;
      node = &node->items()[index];
      last_entry = nullptr;
      pos = close + 1 < key.size() ? close + 1 : std::string::npos;
    }
    if (pos == std::string::npos) break;
    if (key[pos] != '.') return nullptr;
    ++pos;
  }
  if (entry) *entry = last_entry;
  return node;
}

}  // namespace config_detail

namespace {

using config_detail::get_path;

double to_double(const ConfigNode& node, const std::string& key) {
  const std::optional<double> value = node.to_double();
  if (!value) throw std::logic_error(fmt::format("config key '{}' is not a number", key));
  return *value;
}

std::pair<double, double> to_pair(const ConfigNode& node, const std::string& key) {
  if (!node.is_sequence() || node.size() != 2) {
    throw std::logic_error(fmt::format("config key '{}' is not [x, y]", key));
  }
  return {to_double(node.items()[0], key), to_double(node.items()[1], key)};
}

const ConfigNode& required(const ConfigNode& tree, const std::string& key) {
  const ConfigNode* node = get_path(tree, key);
  if (!node || node->is_null()) {
    throw std::logic_error(fmt::format("config key '{}' is not in the resolved config", key));
  }
  return *node;
}

}  // namespace

const ConfigNode& ResolvedConfig::tree() const {
  static const ConfigNode empty = ConfigNode::map();  // a default-constructed ResolvedConfig
  return tree_ ? *tree_ : empty;
}

double ResolvedConfig::number(const std::string& key) const {
  return to_double(required(tree(), key), key);
}

long long ResolvedConfig::integer(const std::string& key) const {
  const std::optional<long long> value = required(tree(), key).to_integer();
  if (!value) throw std::logic_error(fmt::format("config key '{}' is not an integer", key));
  return *value;
}

bool ResolvedConfig::boolean(const std::string& key) const {
  const std::optional<bool> value = required(tree(), key).to_bool();
  if (!value) throw std::logic_error(fmt::format("config key '{}' is not a boolean", key));
  return *value;
}

std::string ResolvedConfig::string(const std::string& key) const {
  const ConfigNode& node = required(tree(), key);
  if (!node.is_scalar()) {
    throw std::logic_error(fmt::format("config key '{}' is not a string", key));
  }
  return node.text();
}

bool ResolvedConfig::has(const std::string& key) const {
  const ConfigNode* node = get_path(tree(), key);
  return node && !node->is_null();
}

std::pair<double, double> ResolvedConfig::vec2(const std::string& key) const {
  return to_pair(required(tree(), key), key);
}

std::array<double, 3> ResolvedConfig::vec3(const std::string& key) const {
  const ConfigNode& node = required(tree(), key);
  if (!node.is_sequence() || node.size() != 3) {
    throw std::logic_error(fmt::format("config key '{}' is not [x, y, z]", key));
  }
  return {to_double(node.items()[0], key), to_double(node.items()[1], key),
          to_double(node.items()[2], key)};
}

Animated ResolvedConfig::animated(const std::string& key) const {
  const ConfigNode& node = required(tree(), key);
  if (node.is_scalar()) return Animated(to_double(node, key));
  std::vector<std::pair<double, double>> keys;
  for (const auto& item : node.items()) keys.push_back(to_pair(item, key));
  return Animated(std::move(keys));
}

AnimatedVec2 ResolvedConfig::animated_vec2(const std::string& key) const {
  const ConfigNode& node = required(tree(), key);
  if (node.is_sequence() && node.size() == 2 && node.items()[0].is_scalar()) {
    const auto [x, y] = to_pair(node, key);
    return AnimatedVec2(x, y);
  }
  std::vector<std::pair<double, double>> xs, ys;
  for (const auto& k : node.items()) {
    if (!k.is_sequence() || k.size() != 2) {
      throw std::logic_error(fmt::format("config key '{}' is not animated [x, y]", key));
    }
    const double frame = to_double(k.items()[0], key);
    const auto [x, y] = to_pair(k.items()[1], key);
    xs.emplace_back(frame, x);
    ys.emplace_back(frame, y);
  }
  return AnimatedVec2(Animated(std::move(xs)), Animated(std::move(ys)));
}

std::vector<ResolvedConfig> ResolvedConfig::list(const std::string& key) const {
  const ConfigNode& node = required(tree(), key);
  if (!node.is_sequence()) {
    throw std::logic_error(fmt::format("config key '{}' is not a list", key));
  }
  std::vector<ResolvedConfig> items;
  items.reserve(node.size());
  for (const auto& item : node.items()) {
    ResolvedConfig resolved;
    resolved.root_ = root_;
    resolved.tree_ = &item;
    items.push_back(std::move(resolved));
  }
  return items;
}

std::string ResolvedConfig::to_yaml() const {
  return config_detail::emit_yaml(tree());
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
