// Config loading: YAML files (libyaml, config_node.cpp) with `extends:` presets merged deeply (the
// extending file's keys win), `--set a.b=value` overrides, and the file:line:column of every key
// and value kept for error messages. Validation against a Schema is in config_schema.cpp.
#include "rivulet/core/config.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "rivulet/core/config_tree.h"
#include "rivulet/core/error.h"

namespace rivulet::core {

namespace fs = std::filesystem;
using config_detail::describe;
using config_detail::join_key;
using config_detail::shown;

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  if (column <= 0) return fmt::format("{}:{}", file, line);
  return fmt::format("{}:{}:{}", file, line, column);
}

namespace {

// Deep-merges map `src` into map `dst`: maps merge (taking the location of `src`), anything else
// replaces.
void merge_maps(ConfigNode& dst, ConfigNode&& src) {
  for (auto& entry : src.entries()) {
    ConfigNode* existing = dst.find(entry.key);
    if (existing && existing->is_map() && entry.value.is_map()) {
      existing->set_mark(entry.value.mark());
      for (auto& dst_entry : dst.entries()) {
        if (dst_entry.key == entry.key) dst_entry.key_mark = entry.key_mark;
      }
      merge_maps(*existing, std::move(entry.value));
    } else {
      dst.set(std::move(entry.key), std::move(entry.value), entry.key_mark);
    }
  }
}

// A config file is a regular file: a folder, FIFO or device (/dev/zero) is refused before it is
// read, so a read never runs without end.
std::string read_text(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw ConfigError(fmt::format("cannot read config file '{}': it is {}", path,
                                  S_ISDIR(st.st_mode) ? "a folder" : "not a regular file"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("cannot read config file '{}'", path));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(fmt::format("cannot read config file '{}'", path));
  return text.str();
}

std::string prefix_of(const SourceLocation& where) {
  const std::string s = where.str();
  return s.empty() ? "" : s + ": ";
}

}  // namespace

/// Loads config files, following `extends:`, each file once however often it is named, refusing
/// cycles and chains deeper than kMaxExtendsDepth.
class ConfigLoader {
 public:
  static constexpr std::size_t kMaxExtendsDepth = 32;

  explicit ConfigLoader(std::vector<std::string> preset_dirs)
      : preset_dirs_(std::move(preset_dirs)) {}

  Config load_file(const std::string& path, const SourceLocation& included_from) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(fs::absolute(path), ec);
    if (ec) canonical = fs::absolute(path);
    if (std::find(stack_.begin(), stack_.end(), canonical.string()) != stack_.end()) {
      std::string chain;
      for (const auto& p : stack_) chain += fs::path(p).filename().string() + " -> ";
      throw ConfigError(fmt::format("{}extends cycle: {}{}", prefix_of(included_from), chain,
                                    canonical.filename().string()));
    }
    if (stack_.size() >= kMaxExtendsDepth) {
      throw ConfigError(fmt::format("{}extends: '{}' is more than {} files deep (from {})",
                                    prefix_of(included_from), path, kMaxExtendsDepth,
                                    fs::path(stack_.front()).filename().string()));
    }
    if (const auto cached = loaded_.find(canonical.string()); cached != loaded_.end()) {
      Config config;
      config.root_ = cached->second;
      config.files_ = files_;
      return config;
    }
    std::string text;
    try {
      text = read_text(path);
    } catch (Error& e) {
      if (!included_from.file.empty()) e.add_context(included_from.str());
      throw;
    }
    stack_.push_back(canonical.string());
    Config config = load_text(text, path, canonical.parent_path().string());
    stack_.pop_back();
    loaded_.emplace(canonical.string(), config.root_);
    return config;
  }

  Config load_text(const std::string& text, const std::string& name, const std::string& dir) {
    Config config;
    const int file = file_index(name);
    ConfigNode root = parse_yaml(text, name, file);
    if (root.is_null()) root = ConfigNode::map(root.mark());
    config.files_ = files_;
    if (!root.is_map()) {
      // The kind only, never the text: an `extends:` may name any file (../../etc/passwd).
      throw ConfigError(fmt::format("{}a config must be a map of keys, got {}",
                                    prefix_of(config.location_of(root.mark())),
                                    root.is_sequence() ? "a list" : "a single value"));
    }
    config.root_ = std::move(root);

    const ConfigNode* extends = config.root_.find("extends");
    if (!extends) return config;
    Config merged;
    const SourceLocation extends_at = config.location_of(extends->mark());
    std::vector<const ConfigNode*> names;
    if (extends->is_scalar()) {
      names.push_back(extends);
    } else if (extends->is_sequence()) {
      for (const auto& item : extends->items()) names.push_back(&item);
    }
    if (names.empty()) {
      throw ConfigError(fmt::format("{}extends: expected a preset name or a path, got {}",
                                    prefix_of(extends_at), describe(*extends)));
    }
    for (const ConfigNode* item : names) {
      const SourceLocation item_at = config.location_of(item->mark());
      if (!item->is_scalar() || item->text().empty()) {
        throw ConfigError(fmt::format("{}extends: expected a preset name or a path, got {}",
                                      prefix_of(item_at), describe(*item)));
      }
      merge_maps(merged.root_, load_file(find_preset(item->text(), dir, item_at), item_at).root_);
    }
    config.root_.erase("extends");
    merge_maps(merged.root_, std::move(config.root_));
    merged.files_ = files_;
    return merged;
  }

 private:
  // `name` is a path (absolute, or relative to the including file's folder) when it has a '/'
  // or a .yaml/.yml extension; otherwise a preset NAME.yaml in the preset folders.
  std::string find_preset(const std::string& name, const std::string& dir,
                          const SourceLocation& where) const {
    const fs::path as_path(name);
    const std::string ext = as_path.extension().string();
    if (name.find('/') != std::string::npos || ext == ".yaml" || ext == ".yml") {
      return as_path.is_absolute() ? name : (fs::path(dir) / as_path).string();
    }
    std::vector<std::string> available;
    for (const auto& folder : preset_dirs_) {
      const fs::path candidate = fs::path(folder) / (name + ".yaml");
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec)) return candidate.string();
      for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->path().extension() == ".yaml") available.push_back(it->path().stem().string());
      }
    }
    std::sort(available.begin(), available.end());
    available.erase(std::unique(available.begin(), available.end()), available.end());
    std::string message = fmt::format("{}extends: no preset named '{}'", prefix_of(where), name);
    const std::string best = nearest_name(name, available);
    if (!best.empty()) message += fmt::format("; did you mean '{}'?", best);
    message += fmt::format(" (looked for {}.yaml in: {})", name,
                           preset_dirs_.empty() ? std::string("no preset folders")
                                                : fmt::format("{}", fmt::join(preset_dirs_, ", ")));
    throw ConfigError(message);
  }

  // The index of `name` in the table of file names that the marks of this load share.
  int file_index(const std::string& name) {
    const auto it = std::find(files_.begin(), files_.end(), name);
    if (it != files_.end()) return static_cast<int>(it - files_.begin());
    files_.push_back(name);
    return static_cast<int>(files_.size()) - 1;
  }

  std::vector<std::string> preset_dirs_;
  std::vector<std::string> files_;
  std::vector<std::string> stack_;
  std::map<std::string, ConfigNode> loaded_;  ///< canonical path -> the file's merged tree
};

Config Config::load_file(const std::string& path, const std::vector<std::string>& preset_dirs) {
  return ConfigLoader(preset_dirs).load_file(path, {});
}

Config Config::load_string(const std::string& yaml, const std::string& name,
                           const std::vector<std::string>& preset_dirs) {
  return ConfigLoader(preset_dirs).load_text(yaml, name, fs::current_path().string());
}

namespace {

struct KeyPart {
  std::string name;           // a map key ("" for a bare index)
  std::vector<long> indices;  // list indices that follow it: drops[2] -> {2}
};

// Splits "a.b[2].c" into parts; throws on an empty part or a bad index.
std::vector<KeyPart> split_set_key(const std::string& key, const std::string& assignment) {
  std::vector<KeyPart> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string token = key.substr(start, dot == std::string::npos ? dot : dot - start);
    KeyPart part;
    const std::size_t bracket = token.find('[');
    part.name = token.substr(0, bracket);
    if (part.name.empty()) {
      throw ConfigError(fmt::format("--set '{}': empty key name in '{}'", assignment, key));
    }
    for (std::size_t pos = bracket; pos != std::string::npos;) {
      const std::size_t close = token.find(']', pos);
      const std::string digits =
          close == std::string::npos ? "" : token.substr(pos + 1, close - pos - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
          (close + 1 < token.size() && token[close + 1] != '[')) {
        throw ConfigError(fmt::format("--set '{}': bad list index in '{}'", assignment, token));
      }
      if (digits.size() > 9) {  // past any list a config holds, and past long on some machines
        throw ConfigError(fmt::format("--set '{}': list index {} in '{}' is too large",
                                      shown(assignment), shown(digits), key));
      }
      part.indices.push_back(std::stol(digits));
      pos = close + 1 < token.size() ? close + 1 : std::string::npos;
    }
    parts.push_back(std::move(part));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

}  // namespace

void Config::apply_set(const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(
        fmt::format("--set '{}': expected key=value, e.g. pane.tilt_deg=80", assignment));
  }
  std::string key = assignment.substr(0, eq);
  key.erase(key.find_last_not_of(" \t") + 1);
  const std::string value_text = assignment.substr(eq + 1);
  auto file = std::find(files_.begin(), files_.end(), "--set");
  if (file == files_.end()) file = files_.insert(files_.end(), "--set");
  const NodeMark set_mark{static_cast<int>(file - files_.begin()), 0, 0};
  ConfigNode value;
  try {
    value = parse_yaml(value_text, "--set", set_mark.file);
  } catch (const YamlError& e) {
    throw ConfigError(fmt::format("--set '{}': cannot parse the value '{}' as YAML: {}", assignment,
                                  value_text, e.problem()));
  }
  value.mark_all(set_mark);
  const std::vector<KeyPart> parts = split_set_key(key, assignment);

  ConfigNode* node = &root_;
  std::string path;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const KeyPart& part = parts[p];
    const bool last_part = p + 1 == parts.size();
    path = join_key(path, part.name);
    if (last_part && part.indices.empty()) {
      node->set(part.name, std::move(value), set_mark);
      return;
    }
    ConfigNode* child = node->find(part.name);
    if (!child || child->is_null()) {
      if (!part.indices.empty()) {
        throw ConfigError(fmt::format("--set '{}': '{}' is not a list", assignment, path));
      }
      child = &node->set(part.name, ConfigNode::map());
    }
    for (std::size_t i = 0; i < part.indices.size(); ++i) {
      const long index = part.indices[i];
      if (!child->is_sequence() || index >= static_cast<long>(child->size())) {
        throw ConfigError(fmt::format(
            "--set '{}': '{}' has no item [{}]{}", assignment, path, index,
            child->is_sequence() ? fmt::format(" (it has {})", child->size()) : " (not a list)"));
      }
      path += fmt::format("[{}]", index);
      child = &child->items()[static_cast<std::size_t>(index)];
      if (last_part && i + 1 == part.indices.size()) {
        *child = std::move(value);
        return;
      }
    }
    if (!child->is_map()) {
      throw ConfigError(fmt::format("--set '{}': '{}' is not a map (it holds {})", assignment, path,
                                    describe(*child)));
    }
    node = child;
  }
}

std::string Config::path_from(const std::string& key, const std::string& path) const {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  const SourceLocation where = location(key);
  if (where.file.empty() || where.line == 0) return path;  // --set, or no file: the cwd
  return (fs::path(where.file).parent_path() / path).lexically_normal().string();
}

SourceLocation Config::location_of(const NodeMark& mark) const {
  if (mark.file < 0 || mark.file >= static_cast<int>(files_.size())) return {};
  return {files_[static_cast<std::size_t>(mark.file)], mark.line, mark.column};
}

SourceLocation Config::location(const std::string& key) const {
  const ConfigNode* node = config_detail::find_key(root_, key);
  return node ? location_of(node->mark()) : SourceLocation{};
}

SourceLocation Config::key_location(const std::string& key) const {
  const ConfigNode::Entry* entry = nullptr;
  const ConfigNode* node = config_detail::find_key(root_, key, &entry);
  if (entry && entry->key_mark.file >= 0) return location_of(entry->key_mark);
  return node ? location_of(node->mark()) : SourceLocation{};
}

std::vector<std::string> Config::default_preset_dirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("RIVULET_PRESETS"); env && *env) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');) {
      if (!dir.empty()) dirs.push_back(dir);
    }
  }
  dirs.push_back(std::string(RIVULET_SOURCE_CONFIG_DIR) + "/presets");
  dirs.push_back(std::string(RIVULET_INSTALL_CONFIG_DIR) + "/presets");
  return dirs;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& name : names) {
    const std::size_t d = edit_distance(word, name);
    if (d < best_distance) best = name, best_distance = d;
  }
  return best;
}

}  // namespace rivulet::core
