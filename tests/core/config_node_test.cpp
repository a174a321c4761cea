// Tests of the config document tree and its libyaml parser: block and flow styles, nested lists,
// plain and quoted scalars (nulls, strings that look like numbers), scalar conversions, syntax
// errors and duplicate keys with line and column, aliases, and only the first document read.
#include "rivulet/core/config_node.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "error_text.h"

namespace rivulet::core {
namespace {

ConfigNode parse(const std::string& yaml) {
  return parse_yaml(yaml, "c.yaml", 3);
}

std::string error_of(const std::string& yaml) {
  return test::error_text<YamlError>([&] { parse(yaml); });
}

ConfigNode scalar(const std::string& text) {
  return ConfigNode::scalar(text);
}

TEST(ConfigNodeParse, BlockAndFlowStylesWithMarks) {
  const ConfigNode root = parse("a:\n  b: 1\n  c: [x, 'y', \"z\"]\nd: {e: f}\n");
  ASSERT_TRUE(root.is_map());
  ASSERT_EQ(root.size(), 2u);
  EXPECT_EQ(root.entries()[0].key, "a");  // in the order written
  EXPECT_EQ(root.entries()[1].key, "d");
  const ConfigNode& b = *root.find("a")->find("b");
  EXPECT_TRUE(b.is_scalar());
  EXPECT_EQ(b.text(), "1");
  EXPECT_TRUE(b.plain());
  EXPECT_EQ(b.mark().file, 3);
  EXPECT_EQ(b.mark().line, 2);
  EXPECT_EQ(b.mark().column, 6);
  EXPECT_EQ(root.find("a")->entries()[1].key_mark.line, 3);
  EXPECT_EQ(root.find("a")->entries()[1].key_mark.column, 3);
  const ConfigNode& c = *root.find("a")->find("c");
  ASSERT_TRUE(c.is_sequence());
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.items()[1].text(), "y");
  EXPECT_FALSE(c.items()[1].plain());
  EXPECT_FALSE(c.items()[2].plain());
  EXPECT_EQ(c.items()[2].mark().column, 15);  // at the opening quote
  EXPECT_EQ(root.find("d")->find("e")->text(), "f");
  EXPECT_EQ(root.find("nope"), nullptr);
}

TEST(ConfigNodeParse, NestedLists) {
  const ConfigNode root = parse("l:\n  - [1, [2, 3]]\n  - - 4\n    - 5\n  - {k: [6]}\n");
  const ConfigNode& l = *root.find("l");
  ASSERT_EQ(l.size(), 3u);
  ASSERT_EQ(l.items()[0].size(), 2u);
  EXPECT_EQ(l.items()[0].items()[1].items()[1].text(), "3");
  ASSERT_TRUE(l.items()[1].is_sequence());
  EXPECT_EQ(l.items()[1].items()[0].text(), "4");
  EXPECT_EQ(l.items()[1].items()[0].mark().line, 3);
  EXPECT_EQ(l.items()[1].items()[0].mark().column, 7);
  EXPECT_EQ(l.items()[1].items()[1].text(), "5");
  EXPECT_EQ(l.items()[2].find("k")->items()[0].text(), "6");
}

TEST(ConfigNodeParse, NullsAndQuotedScalars) {
  const ConfigNode root =
      parse("a:\nb: ~\nc: null\nd: \"null\"\ne: ''\nf: !!str 5\ng: 5\nh: NULL\ni: nULL\n");
  EXPECT_TRUE(root.find("a")->is_null());
  EXPECT_TRUE(root.find("b")->is_null());
  EXPECT_TRUE(root.find("c")->is_null());
  EXPECT_TRUE(root.find("h")->is_null());
  EXPECT_TRUE(root.find("i")->is_scalar());  // not one of YAML's spellings of null
  EXPECT_TRUE(root.find("d")->is_scalar());
  EXPECT_EQ(root.find("d")->text(), "null");
  EXPECT_FALSE(root.find("d")->plain());
  EXPECT_TRUE(root.find("e")->is_scalar());
  EXPECT_EQ(root.find("e")->text(), "");
  EXPECT_FALSE(root.find("f")->plain());
  EXPECT_EQ(root.find("f")->text(), "5");
  EXPECT_TRUE(root.find("g")->plain());
  // A quoted number still reads as one where a number is asked for (as before).
  EXPECT_EQ(root.find("f")->to_double(), 5.0);
}

TEST(ConfigNodeParse, EmptyAndMultipleDocuments) {
  EXPECT_TRUE(parse("").is_null());
  EXPECT_TRUE(parse("# only a comment\n").is_null());
  const ConfigNode root = parse("a: 1\n---\nb: 2\n");
  EXPECT_EQ(root.size(), 1u);
  EXPECT_EQ(root.find("b"), nullptr);
  const ConfigNode top = parse("--- 7\n");
  EXPECT_EQ(top.text(), "7");
}

TEST(ConfigNodeParse, AliasesAreCopies) {
  const ConfigNode root = parse("base: &b {x: 1}\ncopy: *b\n");
  const ConfigNode& copy = *root.find("copy");
  ASSERT_TRUE(copy.is_map());
  EXPECT_EQ(copy.find("x")->text(), "1");
  EXPECT_EQ(copy.mark().line, 2);  // the alias, not the anchor
  EXPECT_EQ(copy.mark().column, 7);
  EXPECT_EQ(error_of("a: *nope\n"), "c.yaml:1:4: unknown alias '*nope'");
}

TEST(ConfigNodeErrors, SyntaxErrorsHaveLineAndColumn) {
  EXPECT_EQ(error_of("a: [1, 2\n"),
            "c.yaml:2:1: end of sequence not found: did not find expected ',' or ']' (while "
            "parsing a flow sequence that starts at 1:4)");
  EXPECT_EQ(error_of("a: {b: 1\n"),
            "c.yaml:2:1: end of map not found: did not find expected ',' or '}' (while parsing a "
            "flow mapping that starts at 1:4)");
  EXPECT_EQ(error_of("a: 1\n b: 2\n"),
            "c.yaml:2:3: mapping values are not allowed in this context");
  EXPECT_EQ(error_of("a:\n\tb: 1\n"),
            "c.yaml:2:1: found character that cannot start any token (while scanning for the next "
            "token that starts at 2:1)");
  EXPECT_EQ(error_of("? [1]\n: 2\n"), "c.yaml:1:3: a key must be a plain value, not a list");
}

TEST(ConfigNodeErrors, ProblemWithoutLocation) {
  try {
    parse("a: [1\n");
    FAIL() << "no error";
  } catch (const YamlError& e) {
    EXPECT_EQ(e.problem().rfind("end of sequence not found", 0), 0u) << e.problem();
  }
}

TEST(ConfigNodeErrors, DuplicateKeys) {
  EXPECT_EQ(error_of("x:\n  - {a: 1, a: 2}\n"),
            "c.yaml:2:12: duplicate key 'x[0].a' (first at c.yaml:2:6)");
  // Past 16 keys a map looks keys up by hash.
  std::string many;
  for (int i = 0; i < 20; ++i) many += "k" + std::to_string(i) + ": 1\n";
  EXPECT_EQ(error_of(many + "k3: 2\n"), "c.yaml:21:1: duplicate key 'k3' (first at c.yaml:4:1)");
  EXPECT_EQ(parse(many).size(), 20u);
}

TEST(ConfigNodeScalars, Numbers) {
  EXPECT_EQ(scalar("90").to_double(), 90.0);
  EXPECT_EQ(scalar("9e1").to_double(), 90.0);
  EXPECT_EQ(scalar("+1.5").to_double(), 1.5);
  EXPECT_EQ(scalar("-.5").to_double(), -0.5);
  EXPECT_EQ(scalar("0.0030").to_double(), 0.003);
  EXPECT_EQ(scalar(".inf").to_double(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(scalar("-.Inf").to_double(), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(*scalar(".NaN").to_double()));
  EXPECT_EQ(scalar("inf").to_double(), std::nullopt);
  EXPECT_EQ(scalar("1.5rad").to_double(), std::nullopt);
  EXPECT_EQ(scalar(" 5").to_double(), std::nullopt);
  EXPECT_EQ(scalar("+-5").to_double(), std::nullopt);
  EXPECT_EQ(scalar("").to_double(), std::nullopt);
  EXPECT_EQ(ConfigNode::sequence().to_double(), std::nullopt);
}

TEST(ConfigNodeScalars, Integers) {
  EXPECT_EQ(scalar("42").to_integer(), 42);
  EXPECT_EQ(scalar("-3").to_integer(), -3);
  EXPECT_EQ(scalar("010").to_integer(), 10);  // YAML 1.2: decimal, not octal
  EXPECT_EQ(scalar("0o10").to_integer(), 8);
  EXPECT_EQ(scalar("0x1F").to_integer(), 31);
  EXPECT_EQ(scalar("9223372036854775807").to_integer(), std::numeric_limits<long long>::max());
  EXPECT_EQ(scalar("-9223372036854775808").to_integer(), std::numeric_limits<long long>::min());
  EXPECT_EQ(scalar("9223372036854775808").to_integer(), std::nullopt);
  EXPECT_EQ(scalar("2.5").to_integer(), std::nullopt);
  EXPECT_EQ(scalar("1e3").to_integer(), std::nullopt);
  EXPECT_EQ(scalar("x").to_integer(), std::nullopt);
}

TEST(ConfigNodeScalars, Booleans) {
  EXPECT_EQ(scalar("true").to_bool(), true);
  EXPECT_EQ(scalar("True").to_bool(), true);
  EXPECT_EQ(scalar("FALSE").to_bool(), false);
  EXPECT_EQ(scalar("yes").to_bool(), true);
  EXPECT_EQ(scalar("Off").to_bool(), false);
  EXPECT_EQ(scalar("tRue").to_bool(), std::nullopt);
  EXPECT_EQ(scalar("1").to_bool(), std::nullopt);
}

TEST(ConfigNodeEdit, SetEraseAndMarkAll) {
  ConfigNode map = ConfigNode::map();
  map.set("a", scalar("1"));
  map.set("b", scalar("2"));
  map.set("a", scalar("3"));  // replaces in place
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map.entries()[0].key, "a");
  EXPECT_EQ(map.find("a")->text(), "3");
  EXPECT_TRUE(map.erase("a"));
  EXPECT_FALSE(map.erase("a"));
  EXPECT_EQ(map.size(), 1u);
  ConfigNode list = ConfigNode::sequence();
  list.push_back(map);
  list.mark_all({1, 0, 0});
  EXPECT_EQ(list.items()[0].entries()[0].key_mark.file, 1);
  EXPECT_EQ(list.items()[0].find("b")->mark().file, 1);
}

}  // namespace
}  // namespace rivulet::core
