// Config schemas: the valid keys with their kinds, ranges and defaults, and the resolution of a
// loaded Config against them (type and range checks, unknown keys with the nearest valid key
// suggested, defaults filled in).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "rivulet/core/config.h"
#include "rivulet/core/config_tree.h"
#include "rivulet/core/error.h"

namespace rivulet::core {

using config_detail::describe;
using config_detail::format_number;
using config_detail::join_key;
using config_detail::set_path;
using config_detail::shown;

namespace {

std::string last_component(const std::string& key) {
  const std::size_t dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string parent_of(const std::string& key) {
  const std::size_t dot = key.find_last_of('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

// The closest of `candidates` to `wanted`, comparing whole dotted keys and also last components
// (so 'pane.receding_deg' finds 'surface.receding_deg'), or "" when none is reasonably close.
std::string nearest_key(const std::string& wanted, const std::vector<std::string>& candidates) {
  const std::string wanted_last = last_component(wanted);
  const std::size_t limit = std::max<std::size_t>(2, wanted_last.size() / 3);
  std::string best;
  std::size_t best_score = limit + 2;
  std::size_t best_full = 0;
  for (const auto& candidate : candidates) {
    const std::string last = last_component(candidate);
    const std::size_t full = edit_distance(wanted, candidate);
    std::size_t partial = edit_distance(wanted_last, last);
    if (last.size() > wanted_last.size() + 1 &&
        last.compare(0, wanted_last.size() + 1, wanted_last + "_") == 0) {
      partial = std::min<std::size_t>(partial, 1);  // the unit suffix is missing: tilt -> tilt_deg
    }
    if (std::min(full, partial) > limit) continue;
    const std::size_t score = std::min(full, partial + 1);
    if (score < best_score || (score == best_score && full < best_full)) {
      best = candidate, best_score = score, best_full = full;
    }
  }
  return best;
}

std::string range_text(double min, double max) {
  const auto bound = [](double v) {
    if (v <= -1e299) return std::string("-inf");
    if (v >= 1e299) return std::string("inf");
    return format_number(v);
  };
  return fmt::format("[{}, {}]", bound(min), bound(max));
}

const char* kind_text(ValueKind kind) {
  switch (kind) {
    case ValueKind::Number:
      return "a number";
    case ValueKind::Integer:
      return "an integer";
    case ValueKind::Bool:
      return "true or false";
    case ValueKind::String:
      return "a string";
    case ValueKind::Vec2:
      return "[x, y]";
    case ValueKind::Animated:
      return "a number or a list of [frame, value] keys";
    case ValueKind::AnimatedVec2:
      return "[x, y] or a list of [frame, [x, y]] keys";
    case ValueKind::List:
      return "a list of maps";
    case ValueKind::Vec3:
      return "[x, y, z]";
  }
  return "a value";
}

// Resolves one config (or the items of one list, one after the other) against one schema. The
// work per item is proportional to its keys: locations come from the nodes' marks, and the
// dotted names of keys are only built for messages.
class Resolver {
 public:
  Resolver(const Schema& schema, const Config& config) : schema_(schema), config_(config) {
    for (const auto& spec : schema.keys()) {
      for (std::string group = parent_of(spec.key); !group.empty(); group = parent_of(group)) {
        groups_.insert(group);
      }
    }
  }

  // `prefix`: the dotted key of the list item being resolved ("" for a whole config).
  ConfigNode resolve(const ConfigNode& node, const std::string& prefix) const {
    ConfigNode out = ConfigNode::map();
    if (!prefix.empty()) out.entries().reserve(schema_.keys().size());  // a list item
    Seen seen(schema_.keys().size());
    walk(node, "", prefix, out, seen);
    for (std::size_t i = 0; i < schema_.keys().size(); ++i) {
      const KeySpec& spec = schema_.keys()[i];
      if (seen.has(i) || spec.default_value.is_null()) continue;
      set_path(out, spec.key, spec.default_value);
    }
    return out;
  }

 private:
  // Which keys of the schema a map gave (no allocation for up to 64 keys: one per list item).
  class Seen {
   public:
    explicit Seen(std::size_t n) : many_(n > 64 ? n : 0, false) {}
    void add(std::size_t i) {
      if (many_.empty()) {
        few_ |= std::uint64_t{1} << i;
      } else {
        many_[i] = true;
      }
    }
    bool has(std::size_t i) const { return many_.empty() ? (few_ >> i) & 1 : many_[i]; }

   private:
    std::uint64_t few_ = 0;
    std::vector<bool> many_;
  };

  static std::string full(const std::string& prefix, const std::string& rel) {
    if (prefix.empty()) return rel;
    return rel.empty() ? prefix : prefix + "." + rel;
  }

  [[noreturn]] void throw_at(const NodeMark& mark, const std::string& what) const {
    const std::string at = config_.location_of(mark).str();
    throw ConfigError(at.empty() ? what : at + ": " + what);
  }

  void walk(const ConfigNode& node, const std::string& rel_prefix, const std::string& prefix,
            ConfigNode& out, Seen& seen) const {
    for (const auto& entry : node.entries()) {
      const std::string rel = join_key(rel_prefix, entry.key);
      const std::size_t index = find(rel);
      if (index < schema_.keys().size()) {
        seen.add(index);
        set_path(out, rel, check(schema_.keys()[index], entry.value, rel, prefix));
      } else if (groups_.count(rel)) {
        if (entry.value.is_null()) continue;
        if (!entry.value.is_map()) {
          throw_at(entry.value.mark(), fmt::format("{}: expected a map of keys, got {}",
                                                   full(prefix, rel), describe(entry.value)));
        }
        walk(entry.value, rel, prefix, out, seen);
      } else {
        unknown(rel, prefix, entry);
      }
    }
  }

  [[noreturn]] void unknown(const std::string& rel, const std::string& prefix,
                            const ConfigNode::Entry& entry) const {
    std::vector<std::string> candidates;
    for (const auto& spec : schema_.keys()) candidates.push_back(full(prefix, spec.key));
    for (const auto& group : groups_) candidates.push_back(full(prefix, group));
    std::string message = fmt::format("unknown key '{}'", full(prefix, rel));
    const std::string best = nearest_key(full(prefix, rel), candidates);
    if (!best.empty()) {
      message += fmt::format("; did you mean '{}'?", best);
    } else {
      const std::string parent = parent_of(rel);
      std::set<std::string> siblings;
      for (const auto& spec : schema_.keys()) {
        if (parent.empty() || spec.key.compare(0, parent.size() + 1, parent + ".") == 0) {
          const std::string rest = parent.empty() ? spec.key : spec.key.substr(parent.size() + 1);
          siblings.insert(rest.substr(0, rest.find('.')));
        }
      }
      if (!siblings.empty()) {
        message += fmt::format(" (valid keys{}: {})",
                               parent.empty() ? "" : " in '" + full(prefix, parent) + "'",
                               fmt::join(siblings, ", "));
      }
    }
    throw_at(entry.key_mark.file >= 0 ? entry.key_mark : entry.value.mark(), message);
  }

  // The index of the spec of `rel`, or the number of specs.
  std::size_t find(const std::string& rel) const {
    const auto& keys = schema_.keys();
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i].key == rel) return i;
    }
    return keys.size();
  }

  // A finite number in range; `label` names it in messages.
  ConfigNode number(const KeySpec& spec, const ConfigNode& node, const std::string& label) const {
    const std::optional<double> value = node.is_scalar() ? node.to_double() : std::nullopt;
    if (!value || !std::isfinite(*value)) {
      throw_at(node.mark(), fmt::format("{}: expected a number, got {}", label, describe(node)));
    }
    if (*value < spec.min || *value > spec.max) {
      throw_at(node.mark(), fmt::format("{} = {} is out of range {}", label, shown(node.text()),
                                        range_text(spec.min, spec.max)));
    }
    return ConfigNode::scalar(format_number(*value));
  }

  ConfigNode pair(const KeySpec& spec, const ConfigNode& node, const std::string& label) const {
    if (!node.is_sequence() || node.size() != 2 || !node.items()[0].is_scalar() ||
        !node.items()[1].is_scalar()) {
      throw_at(node.mark(), fmt::format("{}: expected [x, y], got {}", label, describe(node)));
    }
    ConfigNode out = ConfigNode::sequence();
    for (std::size_t i = 0; i < 2; ++i) {
      out.push_back(number(spec, node.items()[i], fmt::format("{}[{}]", label, i)));
    }
    return out;
  }

  ConfigNode triple(const KeySpec& spec, const ConfigNode& node, const std::string& label) const {
    if (!node.is_sequence() || node.size() != 3) {
      throw_at(node.mark(), fmt::format("{}: expected [x, y, z], got {}", label, describe(node)));
    }
    ConfigNode out = ConfigNode::sequence();
    for (std::size_t i = 0; i < 3; ++i) {
      out.push_back(number(spec, node.items()[i], fmt::format("{}[{}]", label, i)));
    }
    return out;
  }

  ConfigNode animated(const KeySpec& spec, const ConfigNode& node, const std::string& key,
                      bool vec2) const {
    if (!node.is_sequence() || node.size() == 0) {
      throw_at(node.mark(),
               fmt::format("{}: expected {}, got {}", key, kind_text(spec.kind), describe(node)));
    }
    ConfigNode out = ConfigNode::sequence();
    double previous_frame = 0;
    for (std::size_t k = 0; k < node.size(); ++k) {
      const ConfigNode& item = node.items()[k];
      if (!item.is_sequence() || item.size() != 2 || !item.items()[0].is_scalar()) {
        throw_at(item.mark(), fmt::format("{}: expected {}, got {} as key {}", key,
                                          kind_text(spec.kind), describe(item), k));
      }
      const ConfigNode& frame_node = item.items()[0];
      const std::optional<double> frame = frame_node.to_double();
      if (!frame || !std::isfinite(*frame)) {
        throw_at(frame_node.mark(),
                 fmt::format("{}: expected a frame number, got {}", key, describe(frame_node)));
      }
      if (k > 0 && !(*frame > previous_frame)) {
        throw_at(frame_node.mark(),
                 fmt::format("{}: key frames must increase, but frame {} follows frame {}", key,
                             format_number(*frame), format_number(previous_frame)));
      }
      previous_frame = *frame;
      const std::string label = fmt::format("{} at frame {}", key, format_number(*frame));
      ConfigNode out_key = ConfigNode::sequence();
      out_key.push_back(ConfigNode::scalar(format_number(*frame)));
      out_key.push_back(vec2 ? pair(spec, item.items()[1], label)
                             : number(spec, item.items()[1], label));
      out.push_back(std::move(out_key));
    }
    return out;
  }

  ConfigNode list(const KeySpec& spec, const ConfigNode& node, const std::string& key) const {
    ConfigNode out = ConfigNode::sequence();
    if (node.is_null()) return out;
    if (!node.is_sequence()) {
      throw_at(node.mark(),
               fmt::format("{}: expected a list of maps, got {}", key, describe(node)));
    }
    const Resolver items(*schema_.item_schema(spec.key), config_);
    out.items().reserve(node.size());
    std::string item_key;
    for (std::size_t i = 0; i < node.size(); ++i) {
      item_key = key;
      item_key += '[';
      item_key += std::to_string(i);
      item_key += ']';
      const ConfigNode& item = node.items()[i];
      if (!item.is_map()) {
        throw_at(item.mark(),
                 fmt::format("{}: expected a map of keys, got {}", item_key, describe(item)));
      }
      out.push_back(items.resolve(item, item_key));
    }
    return out;
  }

  // The checked, normalised value of one key (null: an optional key given no value).
  ConfigNode check(const KeySpec& spec, const ConfigNode& node, const std::string& rel,
                   const std::string& prefix) const {
    if (spec.kind == ValueKind::Number && node.is_scalar()) {  // the common case, no names built
      const std::optional<double> v = node.to_double();
      if (v && std::isfinite(*v) && *v >= spec.min && *v <= spec.max) {
        return ConfigNode::scalar(format_number(*v));
      }
    }
    const std::string key = full(prefix, rel);
    if (node.is_null() && spec.kind != ValueKind::List) {
      if (spec.default_value.is_null()) return ConfigNode::null();
      throw_at(node.mark(), fmt::format("{}: expected {}, got nothing", key, kind_text(spec.kind)));
    }
    switch (spec.kind) {
      case ValueKind::Number:
        return number(spec, node, key);
      case ValueKind::Integer: {
        const std::optional<long long> value = node.is_scalar() ? node.to_integer() : std::nullopt;
        if (!value) {
          throw_at(node.mark(),
                   fmt::format("{}: expected an integer, got {}", key, describe(node)));
        }
        if (static_cast<double>(*value) < spec.min || static_cast<double>(*value) > spec.max) {
          throw_at(node.mark(), fmt::format("{} = {} is out of range {}", key, shown(node.text()),
                                            range_text(spec.min, spec.max)));
        }
        return ConfigNode::scalar(std::to_string(*value));
      }
      case ValueKind::Bool: {
        const std::optional<bool> value = node.to_bool();
        if (!value) {
          throw_at(node.mark(),
                   fmt::format("{}: expected true or false, got {}", key, describe(node)));
        }
        return ConfigNode::scalar(*value ? "true" : "false");
      }
      case ValueKind::String: {
        if (!node.is_scalar()) {
          throw_at(node.mark(), fmt::format("{}: expected a string, got {}", key, describe(node)));
        }
        const std::string& value = node.text();
        if (!spec.choices.empty() &&
            std::find(spec.choices.begin(), spec.choices.end(), value) == spec.choices.end()) {
          std::string message = fmt::format("{} = '{}' is not one of: {}", key, shown(value),
                                            fmt::join(spec.choices, ", "));
          const std::string best = nearest_name(value, spec.choices);
          if (!best.empty()) message += fmt::format("; did you mean '{}'?", best);
          throw_at(node.mark(), message);
        }
        return ConfigNode::scalar(value, false);
      }
      case ValueKind::Vec2:
        return pair(spec, node, key);
      case ValueKind::Animated:
        if (node.is_scalar()) return number(spec, node, key);
        return animated(spec, node, key, false);
      case ValueKind::AnimatedVec2:
        if (node.is_sequence() && node.size() == 2 && node.items()[0].is_scalar() &&
            node.items()[1].is_scalar()) {
          return pair(spec, node, key);
        }
        return animated(spec, node, key, true);
      case ValueKind::List:
        return list(spec, node, key);
      case ValueKind::Vec3:
        return triple(spec, node, key);
    }
    return ConfigNode::null();
  }

  const Schema& schema_;
  const Config& config_;
  std::set<std::string> groups_;
};

ConfigNode number_node(double v) {
  return ConfigNode::scalar(format_number(v));
}

ConfigNode pair_node(const std::pair<double, double>& v) {
  ConfigNode node = ConfigNode::sequence();
  node.push_back(number_node(v.first));
  node.push_back(number_node(v.second));
  return node;
}

}  // namespace

Schema& Schema::number(const std::string& key, double default_value, double min, double max,
                       const std::string& help) {
  return add({key, ValueKind::Number, number_node(default_value), min, max, {}, help});
}

Schema& Schema::integer(const std::string& key, long long default_value, long long min,
                        long long max, const std::string& help) {
  return add({key,
              ValueKind::Integer,
              ConfigNode::scalar(std::to_string(default_value)),
              static_cast<double>(min),
              static_cast<double>(max),
              {},
              help});
}

Schema& Schema::boolean(const std::string& key, bool default_value, const std::string& help) {
  return add(
      {key, ValueKind::Bool, ConfigNode::scalar(default_value ? "true" : "false"), 0, 1, {}, help});
}

Schema& Schema::string(const std::string& key, const std::string& default_value,
                       std::vector<std::string> choices, const std::string& help) {
  return add({key, ValueKind::String, ConfigNode::scalar(default_value, false), 0, 0,
              std::move(choices), help});
}

Schema& Schema::optional_string(const std::string& key, const std::string& help) {
  return add({key, ValueKind::String, ConfigNode(), 0, 0, {}, help});
}

Schema& Schema::vec2(const std::string& key, std::optional<std::pair<double, double>> default_value,
                     double min, double max, const std::string& help) {
  return add({key,
              ValueKind::Vec2,
              default_value ? pair_node(*default_value) : ConfigNode(),
              min,
              max,
              {},
              help});
}

Schema& Schema::vec3(const std::string& key, std::array<double, 3> default_value, double min,
                     double max, const std::string& help) {
  ConfigNode node = ConfigNode::sequence();
  for (double v : default_value) node.push_back(number_node(v));
  return add({key, ValueKind::Vec3, std::move(node), min, max, {}, help});
}

Schema& Schema::animated(const std::string& key, double default_value, double min, double max,
                         const std::string& help) {
  return add({key, ValueKind::Animated, number_node(default_value), min, max, {}, help});
}

Schema& Schema::animated_vec2(const std::string& key, std::optional<std::pair<double, double>> dflt,
                              double min, double max, const std::string& help) {
  return add(
      {key, ValueKind::AnimatedVec2, dflt ? pair_node(*dflt) : ConfigNode(), min, max, {}, help});
}

Schema& Schema::list(const std::string& key, Schema item, const std::string& help) {
  add({key, ValueKind::List, ConfigNode::sequence(), 0, 0, {}, help});
  items_.insert_or_assign(key, std::move(item));
  return *this;
}

Schema& Schema::add(KeySpec spec) {
  for (const auto& other : keys_) {
    const std::string& a = other.key;
    const std::string& b = spec.key;
    const bool nested = (a.size() > b.size() && a.compare(0, b.size() + 1, b + ".") == 0) ||
                        (b.size() > a.size() && b.compare(0, a.size() + 1, a + ".") == 0);
    if (a == b || nested) {
      throw std::logic_error(fmt::format("config schema: key '{}' clashes with '{}'", b, a));
    }
  }
  if ((spec.kind == ValueKind::Number || spec.kind == ValueKind::Animated ||
       spec.kind == ValueKind::Integer) &&
      !spec.default_value.is_null()) {
    const double v = spec.default_value.to_double().value_or(0);
    if (v < spec.min || v > spec.max) {
      throw std::logic_error(
          fmt::format("config schema: default of '{}' is outside its range", spec.key));
    }
  }
  keys_.push_back(std::move(spec));
  return *this;
}

Schema& Schema::include(const Schema& other) {
  for (const auto& spec : other.keys_) add(spec);
  for (const auto& [key, item] : other.items_) items_.insert_or_assign(key, item);
  return *this;
}

const Schema* Schema::item_schema(const std::string& list_key) const {
  const auto it = items_.find(list_key);
  return it == items_.end() ? nullptr : &it->second;
}

ResolvedConfig Schema::resolve(const Config& config) const {
  ResolvedConfig resolved;
  resolved.root_ =
      std::make_shared<const ConfigNode>(Resolver(*this, config).resolve(config.root(), ""));
  resolved.tree_ = resolved.root_.get();
  return resolved;
}

}  // namespace rivulet::core
