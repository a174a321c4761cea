// Config loading: YAML files (yaml-cpp) with `extends:` presets merged deeply (the extending
// file's keys win), `--set a.b=value` overrides, and the file:line:column of every key and value
// kept for error messages. Validation against a Schema is in config_schema.cpp.
#include "rivulet/core/config.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "rivulet/core/config_tree.h"
#include "rivulet/core/error.h"

namespace rivulet::core {

namespace fs = std::filesystem;
using config_detail::describe;
using config_detail::join_key;

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  if (column <= 0) return fmt::format("{}:{}", file, line);
  return fmt::format("{}:{}:{}", file, line, column);
}

namespace {

using LocationMap = std::map<std::string, SourceLocation>;

SourceLocation location_of(const YAML::Node& node, const std::string& file, bool use_marks) {
  const YAML::Mark mark = node.Mark();
  if (!use_marks || mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

// Records where every key and value under `node` (at dotted `path`) sits in `file`.
void record_locations(const YAML::Node& node, const std::string& path, const std::string& file,
                      bool use_marks, LocationMap& values, LocationMap& keys) {
  if (!path.empty()) values[path] = location_of(node, file, use_marks);
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = join_key(path, it->first.Scalar());
      const SourceLocation here = location_of(it->first, file, use_marks);
      if (const auto first = keys.find(key); first != keys.end() && first->second.file == file) {
        throw ConfigError(fmt::format("{}: duplicate key '{}' (first at {})", here.str(), key,
                                      first->second.str()));
      }
      keys[key] = here;
      record_locations(it->second, key, file, use_marks, values, keys);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      record_locations(node[i], fmt::format("{}[{}]", path, i), file, use_marks, values, keys);
    }
  }
}

bool is_under(const std::string& key, const std::string& path) {
  if (key.size() < path.size() || key.compare(0, path.size(), path) != 0) return false;
  return key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[';
}

void erase_under(LocationMap& map, const std::string& path) {
  for (auto it = map.lower_bound(path);
       it != map.end() && it->first.compare(0, path.size(), path) == 0;) {
    it = is_under(it->first, path) ? map.erase(it) : std::next(it);
  }
}

// Deep-merges map `src` into map `dst`: maps merge, anything else replaces. Collects the dotted
// paths whose old contents were replaced.
void merge_maps(YAML::Node dst, const YAML::Node& src, const std::string& prefix,
                std::vector<std::string>& replaced) {
  for (auto it = src.begin(); it != src.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string path = join_key(prefix, key);
    const YAML::Node& const_dst = dst;
    YAML::Node existing = const_dst[key];
    if (existing && existing.IsMap() && it->second.IsMap()) {
      merge_maps(existing, it->second, path, replaced);
    } else {
      dst[key] = YAML::Clone(it->second);
      replaced.push_back(path);
    }
  }
}

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw ConfigError(fmt::format("cannot read config file '{}': it is a folder", path));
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

/// Loads config files, following `extends:` and refusing cycles.
class ConfigLoader {
 public:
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
    return config;
  }

  Config load_text(const std::string& text, const std::string& name, const std::string& dir) {
    Config config;
    try {
      config.root_ = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      const SourceLocation where{name, e.mark.is_null() ? 0 : e.mark.line + 1,
                                 e.mark.is_null() ? 0 : e.mark.column + 1};
      throw ConfigError(fmt::format("{}{}", prefix_of(where), e.msg));
    }
    if (!config.root_ || config.root_.IsNull()) config.root_ = YAML::Node(YAML::NodeType::Map);
    if (!config.root_.IsMap()) {
      throw ConfigError(fmt::format("{}a config must be a map of keys, got {}",
                                    prefix_of(location_of(config.root_, name, true)),
                                    describe(config.root_)));
    }
    record_locations(config.root_, "", name, true, config.locations_, config.key_locations_);

    const YAML::Node& const_root = config.root_;
    const YAML::Node extends = const_root["extends"];
    if (!extends) return config;
    Config merged;
    merged.root_ = YAML::Node(YAML::NodeType::Map);
    const SourceLocation extends_at = config.location("extends");
    std::vector<YAML::Node> names;
    if (extends.IsScalar()) {
      names.push_back(extends);
    } else if (extends.IsSequence()) {
      for (const auto& item : extends) names.push_back(item);
    }
    if (names.empty()) {
      throw ConfigError(fmt::format("{}extends: expected a preset name or a path, got {}",
                                    prefix_of(extends_at), describe(extends)));
    }
    for (const auto& item : names) {
      const SourceLocation item_at = location_of(item, name, true);
      if (!item.IsScalar() || item.Scalar().empty()) {
        throw ConfigError(fmt::format("{}extends: expected a preset name or a path, got {}",
                                      prefix_of(item_at), describe(item)));
      }
      merge(merged, load_file(find_preset(item.Scalar(), dir, item_at), item_at));
    }
    config.root_.remove("extends");
    erase_under(config.locations_, "extends");
    erase_under(config.key_locations_, "extends");
    merge(merged, config);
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

  static void merge(Config& dst, const Config& src) {
    std::vector<std::string> replaced;
    merge_maps(dst.root_, src.root_, "", replaced);
    for (const auto& path : replaced) {
      erase_under(dst.locations_, path);
      erase_under(dst.key_locations_, path);
    }
    for (const auto& [k, v] : src.locations_) dst.locations_[k] = v;
    for (const auto& [k, v] : src.key_locations_) dst.key_locations_[k] = v;
  }

  std::vector<std::string> preset_dirs_;
  std::vector<std::string> stack_;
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
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("--set '{}': cannot parse the value '{}' as YAML: {}", assignment,
                                  value_text, e.msg));
  }
  const std::vector<KeyPart> parts = split_set_key(key, assignment);
  if (!root_ || !root_.IsMap()) root_ = YAML::Node(YAML::NodeType::Map);

  YAML::Node node = root_;
  std::string path;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const KeyPart& part = parts[p];
    const bool last_part = p + 1 == parts.size();
    path = join_key(path, part.name);
    if (last_part && part.indices.empty()) {
      node[part.name] = value;
      break;
    }
    const YAML::Node existing = static_cast<const YAML::Node&>(node)[part.name];
    if (!existing || existing.IsNull()) {
      if (!part.indices.empty()) {
        throw ConfigError(fmt::format("--set '{}': '{}' is not a list", assignment, path));
      }
      node[part.name] = YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node child = node[part.name];
    for (std::size_t i = 0; i < part.indices.size(); ++i) {
      const long index = part.indices[i];
      if (!child.IsSequence() || index >= static_cast<long>(child.size())) {
        throw ConfigError(fmt::format(
            "--set '{}': '{}' has no item [{}]{}", assignment, path, index,
            child.IsSequence() ? fmt::format(" (it has {})", child.size()) : " (not a list)"));
      }
      path += fmt::format("[{}]", index);
      if (last_part && i + 1 == part.indices.size()) {
        child[static_cast<std::size_t>(index)] = value;
        break;
      }
      YAML::Node item = static_cast<const YAML::Node&>(child)[static_cast<std::size_t>(index)];
      child.reset(item);
    }
    if (last_part) break;
    if (!child.IsMap()) {
      throw ConfigError(fmt::format("--set '{}': '{}' is not a map (it holds {})", assignment, path,
                                    describe(child)));
    }
    node.reset(child);
  }
  erase_under(locations_, path);
  erase_under(key_locations_, path);
  key_locations_[path] = {"--set", 0, 0};
  record_locations(value, path, "--set", false, locations_, key_locations_);
  if (locations_.count(path) == 0) locations_[path] = {"--set", 0, 0};
}

std::string Config::path_from(const std::string& key, const std::string& path) const {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  const SourceLocation where = location(key);
  if (where.file.empty() || where.line == 0) return path;  // --set, or no file: the cwd
  return (fs::path(where.file).parent_path() / path).lexically_normal().string();
}

SourceLocation Config::location(const std::string& key) const {
  const auto it = locations_.find(key);
  return it == locations_.end() ? SourceLocation{} : it->second;
}

SourceLocation Config::key_location(const std::string& key) const {
  const auto it = key_locations_.find(key);
  return it == key_locations_.end() ? location(key) : it->second;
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
