// The docs' claims about config keys are checked against the simulation's schema
// (sim/sim_config.h), so a key that does not exist or a range that differs cannot stay in them:
//  - docs/config.md's key reference (between `<!-- config-keys: begin -->` and `end`) is the
//    schema's own listing; RIVULET_UPDATE_DOCS=1 rewrites it from the schema;
//  - every ```yaml block of README.md and docs/*.md whose top-level keys are config groups
//    resolves against the schema (unknown keys and bad values fail, naming file and line);
//  - every backticked dotted key of a config group (`pane.tilt_deg`) is a key of the schema;
//  - every quoted range error ("pane.tilt_deg = 200 is out of range [0, 180]") has the
//    schema's range.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "rivulet/core/config.h"
#include "rivulet/core/error.h"
#include "rivulet/sim/sim_config.h"
#include "shell_run.h"

namespace rivulet::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> markdown_files() {
  std::vector<fs::path> files{fs::path(RIVULET_SOURCE_DIR) / "README.md"};
  for (const auto& e : fs::directory_iterator(fs::path(RIVULET_SOURCE_DIR) / "docs")) {
    if (e.path().extension() == ".md") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// A value as it is written in YAML flow style.
std::string flow(const core::ConfigNode& node) {
  switch (node.type()) {
    case core::ConfigNode::Type::Scalar:
      return node.plain() ? node.text() : "\"" + node.text() + "\"";
    case core::ConfigNode::Type::Sequence: {
      std::vector<std::string> items;
      for (const auto& item : node.items()) items.push_back(flow(item));
      return "[" + fmt::format("{}", fmt::join(items, ", ")) + "]";
    }
    default:
      return "";
  }
}

std::string range_of(const core::KeySpec& k) {
  using core::ValueKind;
  switch (k.kind) {
    case ValueKind::Bool:
      return "true, false";
    case ValueKind::String:
      return k.choices.empty() ? "a path" : fmt::format("{}", fmt::join(k.choices, ", "));
    case ValueKind::List:
      return "a list of maps";
    default:
      return fmt::format("[{}, {}]", k.min, k.max);
  }
}

std::string kind_of(const core::KeySpec& k) {
  using core::ValueKind;
  switch (k.kind) {
    case ValueKind::Number:
      return "number";
    case ValueKind::Integer:
      return "integer";
    case ValueKind::Bool:
      return "boolean";
    case ValueKind::String:
      return "string";
    case ValueKind::Vec2:
      return "[x, y]";
    case ValueKind::Vec3:
      return "[x, y, z]";
    case ValueKind::Animated:
      return "number or keys";
    case ValueKind::AnimatedVec2:
      return "[x, y] or keys";
    case ValueKind::List:
      return "list";
  }
  return "";
}

void add_rows(const core::Schema& schema, const std::string& prefix, std::string& out) {
  for (const core::KeySpec& k : schema.keys()) {
    const std::string dflt = k.default_value.is_null() ? "none" : "`" + flow(k.default_value) + "`";
    out += fmt::format("| `{}{}` | {} | {} | {} | {} |\n", prefix, k.key, kind_of(k), dflt,
                       range_of(k), k.help);
    if (const core::Schema* item = schema.item_schema(k.key)) {
      add_rows(*item, prefix + k.key + "[].", out);
    }
  }
}

// The reference table of every key, as docs/config.md holds it.
std::string reference_table() {
  std::string out =
      "| key | type | default | range (inclusive) or values | meaning |\n|---|---|---|---|---|\n";
  add_rows(sim::sim_schema(), "", out);
  return out;
}

const core::KeySpec* find_key(const std::string& dotted) {
  static const core::Schema schema = sim::sim_schema();
  const std::string key = std::regex_replace(dotted, std::regex(R"(\[\d*\])"), "");
  for (const core::KeySpec& k : schema.keys()) {
    if (k.key == key) return &k;
    if (const core::Schema* item = schema.item_schema(k.key)) {
      for (const core::KeySpec& i : item->keys()) {
        if (k.key + "." + i.key == key) return &i;
      }
    }
  }
  return nullptr;
}

std::set<std::string> config_groups() {
  std::set<std::string> groups;
  const core::Schema schema = sim::sim_schema();
  for (const core::KeySpec& k : schema.keys()) {
    groups.insert(k.key.substr(0, k.key.find('.')));
  }
  return groups;
}

const std::string kBegin = "<!-- config-keys: begin -->\n";
const std::string kEnd = "<!-- config-keys: end -->";

TEST(ConfigDocs, ReferenceTableIsTheSchemas) {
  const fs::path path = fs::path(RIVULET_SOURCE_DIR) / "docs" / "config.md";
  std::string text = read_text(path);
  const std::size_t begin = text.find(kBegin), end = text.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << path << " has no " << kBegin;
  ASSERT_NE(end, std::string::npos) << path << " has no " << kEnd;
  const std::string expected = reference_table();
  const std::size_t from = begin + kBegin.size();
  if (std::getenv("RIVULET_UPDATE_DOCS") != nullptr) {
    text.replace(from, end - from, expected);
    std::ofstream(path, std::ios::binary) << text;
    return;
  }
  EXPECT_EQ(text.substr(from, end - from), expected)
      << "docs/config.md's key reference differs from the schema; rerun this test with "
         "RIVULET_UPDATE_DOCS=1 to rewrite it";
}

TEST(ConfigDocs, YamlExamplesResolveAgainstTheSchema) {
  const std::set<std::string> groups = config_groups();
  int checked = 0;
  for (const fs::path& file : markdown_files()) {
    std::istringstream in(read_text(file));
    std::string line, block;
    int number = 0, start = 0;
    bool inside = false;
    while (std::getline(in, line)) {
      ++number;
      if (!inside && line.rfind("```yaml", 0) == 0) {
        inside = true;
        start = number;
        block.clear();
        continue;
      }
      if (!inside) continue;
      if (line.rfind("```", 0) != 0) {
        block += line + "\n";
        continue;
      }
      inside = false;
      const std::string where = fmt::format("{}:{}", file.filename().string(), start);
      const core::Config config = core::Config::load_string(block, where);
      bool sim_config = config.root().is_map() && !config.root().entries().empty();
      for (const auto& entry : config.root().entries()) {
        sim_config = sim_config && (groups.count(entry.key) > 0 || entry.key == "extends");
      }
      if (!sim_config) continue;
      ++checked;
      try {
        sim::sim_schema().resolve(config);
      } catch (const Error& e) {
        ADD_FAILURE() << where << ": the example does not resolve: " << e.what();
      }
    }
  }
  EXPECT_GE(checked, 2);
}

TEST(ConfigDocs, DottedKeysInTheDocsExist) {
  const std::set<std::string> groups = config_groups();
  const std::regex dotted(R"(`([a-z_]+)((\[\d*\])?\.[a-z_0-9]+(\[\d*\])?(\.[a-z_0-9]+)*)[`= \[])");
  int checked = 0;
  for (const fs::path& file : markdown_files()) {
    const std::string text = read_text(file);
    for (std::sregex_iterator it(text.begin(), text.end(), dotted), end; it != end; ++it) {
      const std::string group = (*it)[1];
      if (groups.count(group) == 0) continue;
      const std::string key = group + std::string((*it)[2]);
      static const std::regex file_name(R"(.*\.(h|cpp|py|md|yaml|exr|vdb)$)");
      if (std::regex_match(key, file_name)) continue;  // a file (`wind.h`), not a key
      ++checked;
      EXPECT_NE(find_key(key), nullptr) << file.filename() << ": `" << key << "` is no config key";
    }
  }
  EXPECT_GE(checked, 20);
}

TEST(ConfigDocs, QuotedRangesAreTheSchemas) {
  const std::regex quoted(
      R"(([a-z_]+(\[\d*\])?\.[a-z_0-9.]+)(\[\d\])?( at frame \S+)? = \S+ is out of range \[([^,\]]+), ([^\]]+)\])");
  int checked = 0;
  for (const fs::path& file : markdown_files()) {
    const std::string text = read_text(file);
    for (std::sregex_iterator it(text.begin(), text.end(), quoted), end; it != end; ++it) {
      const core::KeySpec* k = find_key((*it)[1]);
      if (k == nullptr) {
        ADD_FAILURE() << file.filename() << ": `" << (*it)[1] << "` is no config key";
        continue;
      }
      ++checked;
      EXPECT_EQ(std::stod((*it)[5]), k->min) << file.filename() << ": " << (*it)[0];
      EXPECT_EQ(std::stod((*it)[6]), k->max) << file.filename() << ": " << (*it)[0];
    }
  }
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace rivulet::test
