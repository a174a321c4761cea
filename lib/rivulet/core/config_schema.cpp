// Config schemas: the valid keys with their kinds, ranges and defaults, and the resolution of a
// loaded Config against them (type and range checks, unknown keys with the nearest valid key
// suggested, defaults filled in).
#include <algorithm>
#include <cmath>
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
  }
  return "a value";
}

// Resolves one config (or one list item) against one schema.
class Resolver {
 public:
  Resolver(const Schema& schema, const Config& config, std::string path_prefix)
      : schema_(schema), config_(config), path_prefix_(std::move(path_prefix)) {
    for (const auto& spec : schema.keys()) {
      for (std::string group = parent_of(spec.key); !group.empty(); group = parent_of(group)) {
        groups_.insert(group);
      }
    }
  }

  YAML::Node resolve(const YAML::Node& node) {
    YAML::Node out(YAML::NodeType::Map);
    walk(node, "", out);
    for (const auto& spec : schema_.keys()) {
      if (seen_.count(spec.key) || !spec.default_value || spec.default_value.IsNull()) continue;
      set_path(out, spec.key, YAML::Clone(spec.default_value));
    }
    return out;
  }

 private:
  std::string full(const std::string& rel) const {
    if (path_prefix_.empty()) return rel;
    return rel.empty() ? path_prefix_ : path_prefix_ + "." + rel;
  }

  [[noreturn]] void fail(const std::string& rel, const std::string& what) const {
    throw_at(config_.location(full(rel)), what);
  }

  [[noreturn]] static void throw_at(const SourceLocation& where, const std::string& what) {
    const std::string at = where.str();
    throw ConfigError(at.empty() ? what : at + ": " + what);
  }

  void walk(const YAML::Node& node, const std::string& rel_prefix, YAML::Node& out) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string rel = join_key(rel_prefix, it->first.Scalar());
      const KeySpec* spec = find(rel);
      if (spec) {
        seen_.insert(rel);
        YAML::Node value = check(*spec, it->second, rel);
        if (value) set_path(out, rel, value);
      } else if (groups_.count(rel)) {
        if (it->second.IsNull()) continue;
        if (!it->second.IsMap()) {
          fail(rel,
               fmt::format("{}: expected a map of keys, got {}", full(rel), describe(it->second)));
        }
        walk(it->second, rel, out);
      } else {
        unknown(rel);
      }
    }
  }

  [[noreturn]] void unknown(const std::string& rel) const {
    std::vector<std::string> candidates;
    for (const auto& spec : schema_.keys()) candidates.push_back(full(spec.key));
    for (const auto& group : groups_) candidates.push_back(full(group));
    std::string message = fmt::format("unknown key '{}'", full(rel));
    const std::string best = nearest_key(full(rel), candidates);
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
        message +=
            fmt::format(" (valid keys{}: {})", parent.empty() ? "" : " in '" + full(parent) + "'",
                        fmt::join(siblings, ", "));
      }
    }
    throw_at(config_.key_location(full(rel)), message);
  }

  const KeySpec* find(const std::string& rel) const {
    for (const auto& spec : schema_.keys()) {
      if (spec.key == rel) return &spec;
    }
    return nullptr;
  }

  // A finite number in range; `label` names it in messages.
  std::string number(const KeySpec& spec, const YAML::Node& node, const std::string& label,
                     const SourceLocation& where) const {
    double value = 0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      throw_at(where, fmt::format("{}: expected a number, got {}", label, describe(node)));
    }
    if (value < spec.min || value > spec.max) {
      throw_at(where, fmt::format("{} = {} is out of range {}", label, node.Scalar(),
                                  range_text(spec.min, spec.max)));
    }
    return format_number(value);
  }

  YAML::Node pair(const KeySpec& spec, const YAML::Node& node, const std::string& label,
                  const std::string& loc_key) const {
    if (!node.IsSequence() || node.size() != 2 || !node[0].IsScalar() || !node[1].IsScalar()) {
      throw_at(config_.location(loc_key),
               fmt::format("{}: expected [x, y], got {}", label, describe(node)));
    }
    YAML::Node out(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < 2; ++i) {
      const std::string item_key = fmt::format("{}[{}]", loc_key, i);
      out.push_back(
          number(spec, node[i], fmt::format("{}[{}]", label, i), config_.location(item_key)));
    }
    return out;
  }

  YAML::Node animated(const KeySpec& spec, const YAML::Node& node, const std::string& rel,
                      bool vec2) const {
    const std::string key = full(rel);
    if (!node.IsSequence() || node.size() == 0) {
      throw_at(config_.location(key),
               fmt::format("{}: expected {}, got {}", key, kind_text(spec.kind), describe(node)));
    }
    YAML::Node out(YAML::NodeType::Sequence);
    double previous_frame = 0;
    for (std::size_t k = 0; k < node.size(); ++k) {
      const YAML::Node item = node[k];
      const std::string item_key = fmt::format("{}[{}]", key, k);
      if (!item.IsSequence() || item.size() != 2 || !item[0].IsScalar()) {
        throw_at(config_.location(item_key), fmt::format("{}: expected {}, got {} as key {}", key,
                                                         kind_text(spec.kind), describe(item), k));
      }
      double frame = 0;
      if (!YAML::convert<double>::decode(item[0], frame) || !std::isfinite(frame)) {
        throw_at(config_.location(item_key + "[0]"),
                 fmt::format("{}: expected a frame number, got {}", key, describe(item[0])));
      }
      if (k > 0 && !(frame > previous_frame)) {
        throw_at(config_.location(item_key + "[0]"),
                 fmt::format("{}: key frames must increase, but frame {} follows frame {}", key,
                             format_number(frame), format_number(previous_frame)));
      }
      previous_frame = frame;
      const std::string label = fmt::format("{} at frame {}", key, format_number(frame));
      YAML::Node out_key(YAML::NodeType::Sequence);
      out_key.push_back(format_number(frame));
      if (vec2) {
        out_key.push_back(pair(spec, item[1], label, item_key + "[1]"));
      } else {
        out_key.push_back(number(spec, item[1], label, config_.location(item_key + "[1]")));
      }
      out.push_back(out_key);
    }
    return out;
  }

  YAML::Node list(const KeySpec& spec, const YAML::Node& node, const std::string& rel) const {
    const std::string key = full(rel);
    YAML::Node out(YAML::NodeType::Sequence);
    if (node.IsNull()) return out;
    if (!node.IsSequence()) {
      fail(rel, fmt::format("{}: expected a list of maps, got {}", key, describe(node)));
    }
    const Schema* item_schema = schema_.item_schema(spec.key);
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item_key = fmt::format("{}[{}]", key, i);
      if (!node[i].IsMap()) {
        throw_at(config_.location(item_key),
                 fmt::format("{}: expected a map of keys, got {}", item_key, describe(node[i])));
      }
      out.push_back(Resolver(*item_schema, config_, item_key).resolve(node[i]));
    }
    return out;
  }

  // The checked, normalised value of one key (null: leave it absent).
  YAML::Node check(const KeySpec& spec, const YAML::Node& node, const std::string& rel) const {
    const std::string key = full(rel);
    const SourceLocation where = config_.location(key);
    const bool optional = !spec.default_value || spec.default_value.IsNull();
    if ((!node || node.IsNull()) && spec.kind != ValueKind::List) {
      if (optional) return YAML::Node();
      throw_at(where, fmt::format("{}: expected {}, got nothing", key, kind_text(spec.kind)));
    }
    switch (spec.kind) {
      case ValueKind::Number:
        return YAML::Node(number(spec, node, key, where));
      case ValueKind::Integer: {
        long long value = 0;
        if (!node.IsScalar() || !YAML::convert<long long>::decode(node, value)) {
          throw_at(where, fmt::format("{}: expected an integer, got {}", key, describe(node)));
        }
        if (static_cast<double>(value) < spec.min || static_cast<double>(value) > spec.max) {
          throw_at(where, fmt::format("{} = {} is out of range {}", key, node.Scalar(),
                                      range_text(spec.min, spec.max)));
        }
        return YAML::Node(std::to_string(value));
      }
      case ValueKind::Bool: {
        bool value = false;
        if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
          throw_at(where, fmt::format("{}: expected true or false, got {}", key, describe(node)));
        }
        return YAML::Node(value ? "true" : "false");
      }
      case ValueKind::String: {
        if (!node.IsScalar()) {
          throw_at(where, fmt::format("{}: expected a string, got {}", key, describe(node)));
        }
        const std::string& value = node.Scalar();
        if (!spec.choices.empty() &&
            std::find(spec.choices.begin(), spec.choices.end(), value) == spec.choices.end()) {
          std::string message =
              fmt::format("{} = '{}' is not one of: {}", key, value, fmt::join(spec.choices, ", "));
          const std::string best = nearest_name(value, spec.choices);
          if (!best.empty()) message += fmt::format("; did you mean '{}'?", best);
          throw_at(where, message);
        }
        return YAML::Node(value);
      }
      case ValueKind::Vec2:
        return pair(spec, node, key, key);
      case ValueKind::Animated:
        if (node.IsScalar()) return YAML::Node(number(spec, node, key, where));
        return animated(spec, node, rel, false);
      case ValueKind::AnimatedVec2:
        if (node.IsSequence() && node.size() == 2 && node[0].IsScalar() && node[1].IsScalar()) {
          return pair(spec, node, key, key);
        }
        return animated(spec, node, rel, true);
      case ValueKind::List:
        return list(spec, node, rel);
    }
    return YAML::Node();
  }

  const Schema& schema_;
  const Config& config_;
  std::string path_prefix_;
  std::set<std::string> groups_;
  std::set<std::string> seen_;
};

YAML::Node number_node(double v) {
  return YAML::Node(format_number(v));
}

YAML::Node pair_node(const std::pair<double, double>& v) {
  YAML::Node node(YAML::NodeType::Sequence);
  node.push_back(format_number(v.first));
  node.push_back(format_number(v.second));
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
              YAML::Node(std::to_string(default_value)),
              static_cast<double>(min),
              static_cast<double>(max),
              {},
              help});
}

Schema& Schema::boolean(const std::string& key, bool default_value, const std::string& help) {
  return add({key, ValueKind::Bool, YAML::Node(default_value ? "true" : "false"), 0, 1, {}, help});
}

Schema& Schema::string(const std::string& key, const std::string& default_value,
                       std::vector<std::string> choices, const std::string& help) {
  return add({key, ValueKind::String, YAML::Node(default_value), 0, 0, std::move(choices), help});
}

Schema& Schema::optional_string(const std::string& key, const std::string& help) {
  return add({key, ValueKind::String, YAML::Node(), 0, 0, {}, help});
}

Schema& Schema::vec2(const std::string& key, std::optional<std::pair<double, double>> default_value,
                     double min, double max, const std::string& help) {
  return add({key,
              ValueKind::Vec2,
              default_value ? pair_node(*default_value) : YAML::Node(),
              min,
              max,
              {},
              help});
}

Schema& Schema::animated(const std::string& key, double default_value, double min, double max,
                         const std::string& help) {
  return add({key, ValueKind::Animated, number_node(default_value), min, max, {}, help});
}

Schema& Schema::animated_vec2(const std::string& key, std::optional<std::pair<double, double>> dflt,
                              double min, double max, const std::string& help) {
  return add(
      {key, ValueKind::AnimatedVec2, dflt ? pair_node(*dflt) : YAML::Node(), min, max, {}, help});
}

Schema& Schema::list(const std::string& key, Schema item, const std::string& help) {
  add({key, ValueKind::List, YAML::Node(YAML::NodeType::Sequence), 0, 0, {}, help});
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
      spec.default_value) {
    const double v = spec.default_value.as<double>();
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
  resolved.tree_ = Resolver(*this, config, "").resolve(config.root());
  return resolved;
}

}  // namespace rivulet::core
