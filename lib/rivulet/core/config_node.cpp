// The config document tree (config_node.h) and its parsing from libyaml's events: one pass
// over the events with a stack of open maps and sequences, so a scene of 100k drops loads in a
// fraction of a second (docs/building.md, "Why libyaml").
#include "rivulet/core/config_node.h"

#include <yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <unordered_set>

#include <fmt/format.h>

namespace rivulet::core {

ConfigNode ConfigNode::scalar(std::string text, bool plain, NodeMark mark) {
  ConfigNode node;
  node.type_ = Type::Scalar;
  node.data_ = std::move(text);
  node.plain_ = plain;
  node.mark_ = mark;
  return node;
}

ConfigNode ConfigNode::map(NodeMark mark) {
  ConfigNode node;
  node.type_ = Type::Map;
  node.data_.emplace<std::vector<Entry>>();
  node.mark_ = mark;
  return node;
}

ConfigNode ConfigNode::sequence(NodeMark mark) {
  ConfigNode node;
  node.type_ = Type::Sequence;
  node.data_.emplace<std::vector<ConfigNode>>();
  node.mark_ = mark;
  return node;
}

ConfigNode ConfigNode::null(NodeMark mark) {
  ConfigNode node;
  node.mark_ = mark;
  return node;
}

namespace {

const std::string kNoText;
const std::vector<ConfigNode::Entry> kNoEntries;
const std::vector<ConfigNode> kNoItems;

}  // namespace

const std::string& ConfigNode::text() const {
  const auto* text = std::get_if<std::string>(&data_);
  return text ? *text : kNoText;
}

const std::vector<ConfigNode::Entry>& ConfigNode::entries() const {
  const auto* entries = std::get_if<std::vector<Entry>>(&data_);
  return entries ? *entries : kNoEntries;
}

std::vector<ConfigNode::Entry>& ConfigNode::entries() {
  if (!std::holds_alternative<std::vector<Entry>>(data_)) data_.emplace<std::vector<Entry>>();
  return std::get<std::vector<Entry>>(data_);
}

const std::vector<ConfigNode>& ConfigNode::items() const {
  const auto* items = std::get_if<std::vector<ConfigNode>>(&data_);
  return items ? *items : kNoItems;
}

std::vector<ConfigNode>& ConfigNode::items() {
  if (!std::holds_alternative<std::vector<ConfigNode>>(data_)) {
    data_.emplace<std::vector<ConfigNode>>();
  }
  return std::get<std::vector<ConfigNode>>(data_);
}

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// The text without trailing white space (a quoted "5 " still reads as a number, as before).
std::string_view trimmed(const std::string& text) {
  std::string_view s(text);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool starts_number(std::string_view s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '.');
}

bool flexible_case_equal(std::string_view text, std::string_view lower) {
  if (text.size() != lower.size()) return false;
  const auto upper_of = [](char c) { return static_cast<char>(c - 'a' + 'A'); };
  bool all_lower = true, all_upper = true, capital = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    all_lower = all_lower && text[i] == lower[i];
    all_upper = all_upper && text[i] == upper_of(lower[i]);
    capital = capital && text[i] == (i == 0 ? upper_of(lower[i]) : lower[i]);
  }
  return all_lower || all_upper || capital;
}

}  // namespace

std::optional<double> ConfigNode::to_double() const {
  if (type_ != Type::Scalar) return std::nullopt;
  std::string_view s = trimmed(text());
  bool negative = false;
  std::string_view body = s;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) {
    negative = body[0] == '-';
    body.remove_prefix(1);
  }
  for (const char* inf : {".inf", ".Inf", ".INF"}) {
    if (body == inf) {
      return negative ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::infinity();
    }
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (!starts_number(body)) return std::nullopt;
  double value = 0;
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
  if (ec != std::errc() || end != body.data() + body.size()) return std::nullopt;
  return negative ? -value : value;
}

std::optional<long long> ConfigNode::to_integer() const {
  if (type_ != Type::Scalar) return std::nullopt;
  std::string_view s = trimmed(text());
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X' || s[1] == 'o')) {
    base = s[1] == 'o' ? 8 : 16;
    s.remove_prefix(2);
  }
  if (s.empty() || !std::isxdigit(static_cast<unsigned char>(s[0]))) return std::nullopt;
  unsigned long long magnitude = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), magnitude, base);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  const auto max = static_cast<unsigned long long>(std::numeric_limits<long long>::max());
  if (magnitude > max + (negative ? 1 : 0)) return std::nullopt;
  if (negative)
    return magnitude == max + 1 ? std::numeric_limits<long long>::min()
                                : -static_cast<long long>(magnitude);
  return static_cast<long long>(magnitude);
}

std::optional<bool> ConfigNode::to_bool() const {
  if (type_ != Type::Scalar) return std::nullopt;
  static constexpr std::string_view names[][2] = {
      {"true", "false"}, {"yes", "no"}, {"on", "off"}, {"y", "n"}};
  for (const auto& pair : names) {
    if (flexible_case_equal(text(), pair[0])) return true;
    if (flexible_case_equal(text(), pair[1])) return false;
  }
  return std::nullopt;
}

const ConfigNode* ConfigNode::find(std::string_view key) const {
  for (const Entry& entry : entries()) {
    if (entry.key == key) return &entry.value;
  }
  return nullptr;
}

ConfigNode* ConfigNode::find(std::string_view key) {
  return const_cast<ConfigNode*>(static_cast<const ConfigNode&>(*this).find(key));
}

ConfigNode& ConfigNode::set(std::string key, ConfigNode value, NodeMark key_mark) {
  for (Entry& entry : entries()) {
    if (entry.key == key) {
      entry.key_mark = key_mark;
      entry.value = std::move(value);
      return entry.value;
    }
  }
  entries().push_back({std::move(key), key_mark, std::move(value)});
  return entries().back().value;
}

bool ConfigNode::erase(std::string_view key) {
  auto& list = entries();
  const auto it =
      std::find_if(list.begin(), list.end(), [&](const Entry& entry) { return entry.key == key; });
  if (it == list.end()) return false;
  list.erase(it);
  return true;
}

std::size_t ConfigNode::size() const {
  if (type_ == Type::Map) return entries().size();
  if (type_ == Type::Sequence) return items().size();
  return 0;
}

void ConfigNode::mark_all(const NodeMark& mark) {
  mark_ = mark;
  if (type_ == Type::Map) {
    for (Entry& entry : entries()) {
      entry.key_mark = mark;
      entry.value.mark_all(mark);
    }
  }
  if (type_ == Type::Sequence) {
    for (ConfigNode& item : items()) item.mark_all(mark);
  }
}

namespace {

std::size_t count_nodes(const ConfigNode& node) {
  std::size_t n = 1;
  for (const auto& entry : node.entries()) n += count_nodes(entry.value);
  for (const auto& item : node.items()) n += count_nodes(item);
  return n;
}

// Builds a tree from libyaml's events.
class TreeBuilder {
 public:
  TreeBuilder(std::string_view text, const std::string& name, int file) : name_(name), file_(file) {
    yaml_parser_initialize(&parser_);
    yaml_parser_set_input_string(&parser_, reinterpret_cast<const unsigned char*>(text.data()),
                                 text.size());
  }
  ~TreeBuilder() { yaml_parser_delete(&parser_); }
  TreeBuilder(const TreeBuilder&) = delete;
  TreeBuilder& operator=(const TreeBuilder&) = delete;

  ConfigNode build() {
    while (!done_) {
      yaml_event_t event;
      if (!yaml_parser_parse(&parser_, &event)) syntax_error();
      try {
        handle(event);
      } catch (...) {
        yaml_event_delete(&event);
        throw;
      }
      yaml_event_delete(&event);
    }
    return std::move(root_);
  }

 private:
  struct Frame {
    ConfigNode node;
    std::string anchor;
    std::vector<ConfigNode::Entry> entries;  // a map's, moved into it when it closes
    bool have_key = false;
    std::string key;
    NodeMark key_mark;
    std::unordered_set<std::string> keys;  // filled once a map is large
  };

  static constexpr std::size_t kMaxAliasNodes = 1000000;
  static constexpr std::size_t kMaxDepth = 64;  // a config nests 5 deep; 64 is for generators

  NodeMark mark_of(const yaml_mark_t& mark) const {
    return {file_, static_cast<int>(mark.line) + 1, static_cast<int>(mark.column) + 1};
  }

  [[noreturn]] void fail(const NodeMark& at, const std::string& problem) const {
    throw YamlError(fmt::format("{}:{}:{}: {}", name_, at.line, at.column, problem), problem);
  }

  [[noreturn]] void syntax_error() const {
    std::string problem = parser_.problem ? parser_.problem : "YAML syntax error";
    if (parser_.error == YAML_READER_ERROR) {
      problem += fmt::format(" (at byte {})", parser_.problem_offset);
      throw YamlError(fmt::format("{}: {}", name_, problem), problem);
    }
    if (parser_.context) {
      const std::string context = parser_.context;
      if (context == "while parsing a flow sequence")
        problem = "end of sequence not found: " + problem;
      if (context == "while parsing a flow mapping") problem = "end of map not found: " + problem;
      const NodeMark from = mark_of(parser_.context_mark);
      problem += fmt::format(" ({} that starts at {}:{})", context, from.line, from.column);
    }
    fail(mark_of(parser_.problem_mark), problem);
  }

  static std::string anchor_of(const yaml_char_t* anchor) {
    return anchor ? reinterpret_cast<const char*>(anchor) : "";
  }

  // The dotted path of the innermost open map (for duplicate-key messages).
  std::string open_path() const {
    std::string path;
    for (std::size_t i = 0; i + 1 < stack_.size(); ++i) {
      const Frame& parent = stack_[i];
      if (parent.node.is_map()) {
        path += (path.empty() ? "" : ".") + parent.key;
      } else {
        path += fmt::format("[{}]", parent.node.items().size());
      }
    }
    return path;
  }

  void check_duplicate(Frame& frame) const {
    auto& entries = frame.entries;
    const auto same_key = [&](const ConfigNode::Entry& entry) { return entry.key == frame.key; };
    bool duplicate = false;
    if (entries.size() < 16) {
      duplicate = std::any_of(entries.begin(), entries.end(), same_key);
    } else {
      if (frame.keys.empty()) {
        for (const auto& entry : entries) frame.keys.insert(entry.key);
      }
      duplicate = !frame.keys.insert(frame.key).second;
    }
    if (!duplicate) return;
    const auto first = std::find_if(entries.begin(), entries.end(), same_key);
    const std::string path = open_path();
    fail(frame.key_mark,
         fmt::format("duplicate key '{}{}{}' (first at {}:{}:{})", path, path.empty() ? "" : ".",
                     frame.key, name_, first->key_mark.line, first->key_mark.column));
  }

  // Adds a finished node to the open collection (or makes it the document).
  void add(ConfigNode node, const std::string& anchor) {
    if (!anchor.empty()) {
      anchors_.insert_or_assign(anchor, std::pair{node, count_nodes(node)});
    }
    if (stack_.empty()) {
      root_ = std::move(node);
      return;
    }
    Frame& top = stack_.back();
    if (top.node.is_sequence()) {
      top.node.push_back(std::move(node));
    } else if (!top.have_key) {
      if (node.is_map() || node.is_sequence()) {
        fail(node.mark(),
             fmt::format("a key must be a plain value, not a {}", node.is_map() ? "map" : "list"));
      }
      top.key = node.text();
      top.key_mark = node.mark();
      top.have_key = true;
    } else {
      check_duplicate(top);
      top.entries.push_back({std::move(top.key), top.key_mark, std::move(node)});
      top.key.clear();
      top.have_key = false;
    }
  }

  void open(ConfigNode node, const yaml_char_t* anchor) {
    if (stack_.size() >= kMaxDepth) {
      fail(node.mark(), fmt::format("lists and maps nested more than {} deep", kMaxDepth));
    }
    Frame frame;
    frame.node = std::move(node);
    frame.anchor = anchor_of(anchor);
    if (frame.node.is_map() && !spare_.empty()) {
      frame.entries = std::move(spare_.back());
      spare_.pop_back();
    }
    stack_.push_back(std::move(frame));
  }

  void handle(const yaml_event_t& event) {
    const NodeMark at = mark_of(event.start_mark);
    switch (event.type) {
      case YAML_SCALAR_EVENT: {
        const auto& s = event.data.scalar;
        std::string text(reinterpret_cast<const char*>(s.value), s.length);
        const bool str_tag =
            s.tag && std::string_view(reinterpret_cast<const char*>(s.tag)) == YAML_STR_TAG;
        const bool plain = s.style == YAML_PLAIN_SCALAR_STYLE && !str_tag;
        const bool null = plain && (text.empty() || text == "~" || text == "null" ||
                                    text == "Null" || text == "NULL");
        add(null ? ConfigNode::null(at) : ConfigNode::scalar(std::move(text), plain, at),
            anchor_of(s.anchor));
        break;
      }
      case YAML_SEQUENCE_START_EVENT:
        open(ConfigNode::sequence(at), event.data.sequence_start.anchor);
        break;
      case YAML_MAPPING_START_EVENT:
        open(ConfigNode::map(at), event.data.mapping_start.anchor);
        break;
      case YAML_SEQUENCE_END_EVENT:
      case YAML_MAPPING_END_EVENT: {
        Frame frame = std::move(stack_.back());
        stack_.pop_back();
        if (frame.node.is_map()) {  // sized exactly: a scene's 100k drops are small maps
          auto& entries = frame.node.entries();
          entries.reserve(frame.entries.size());
          std::move(frame.entries.begin(), frame.entries.end(), std::back_inserter(entries));
          frame.entries.clear();
          spare_.push_back(std::move(frame.entries));
        }
        add(std::move(frame.node), frame.anchor);
        break;
      }
      case YAML_ALIAS_EVENT: {
        const std::string name = anchor_of(event.data.alias.anchor);
        const auto it = anchors_.find(name);
        if (it == anchors_.end()) fail(at, fmt::format("unknown alias '*{}'", name));
        alias_nodes_ += it->second.second;
        if (alias_nodes_ > kMaxAliasNodes) {
          fail(at, fmt::format("aliases expand to more than {} nodes", kMaxAliasNodes));
        }
        ConfigNode copy = it->second.first;
        copy.set_mark(at);
        add(std::move(copy), "");
        break;
      }
      case YAML_DOCUMENT_END_EVENT:
      case YAML_STREAM_END_EVENT:
        done_ = true;  // only the first document counts
        break;
      default:
        break;
    }
  }

  yaml_parser_t parser_;
  const std::string& name_;
  int file_;
  std::vector<Frame> stack_;
  std::vector<std::vector<ConfigNode::Entry>> spare_;  // emptied entry buffers, for reuse
  ConfigNode root_;
  bool done_ = false;
  std::map<std::string, std::pair<ConfigNode, std::size_t>> anchors_;
  std::size_t alias_nodes_ = 0;
};

}  // namespace

ConfigNode parse_yaml(std::string_view text, const std::string& name, int file) {
  return TreeBuilder(text, name, file).build();
}

}  // namespace rivulet::core
