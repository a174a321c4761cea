// Tests of the canonical YAML text of config trees. The expected texts are what yaml-cpp 0.7's
// emitter wrote for the same trees (the text the config hash was taken of before libyaml), so a
// change here changes the hashes of existing configs.
#include <gtest/gtest.h>

#include "rivulet/core/config_tree.h"

namespace rivulet::core {
namespace {

using config_detail::emit_yaml;

ConfigNode s(const std::string& text) {
  return ConfigNode::scalar(text);
}

ConfigNode list(std::vector<ConfigNode> items) {
  ConfigNode node = ConfigNode::sequence();
  for (auto& item : items) node.push_back(std::move(item));
  return node;
}

std::string value_text(const std::string& value) {
  ConfigNode root = ConfigNode::map();
  root.set("k", s(value));
  return emit_yaml(root);
}

TEST(ConfigEmit, LayoutOfMapsAndLists) {
  ConfigNode inner = ConfigNode::map();
  inner.set("c", s("2"));
  inner.set("b", s("1"));
  ConfigNode item = ConfigNode::map();
  item.set("d", list({s("1"), s("2")}));
  item.set("a", inner);
  ConfigNode nested = ConfigNode::map();
  ConfigNode x = ConfigNode::map();
  x.set("x", s("1"));
  nested.set("l", list({x}));
  ConfigNode root = ConfigNode::map();
  root.set("seq", list({item, ConfigNode::map(), nested}));
  root.set("empty_map", ConfigNode::map());
  root.set("empty_seq", ConfigNode::sequence());
  root.set("null", ConfigNode::null());
  root.set("keys", list({list({s("1"), s("0.1")}), list({s("5"), list({s("2"), s("3")})})}));
  EXPECT_EQ(emit_yaml(root),
            "empty_map:\n"
            "  {}\n"
            "empty_seq: []\n"
            "keys: [[1, 0.1], [5, [2, 3]]]\n"
            "\"null\": ~\n"
            "seq:\n"
            "  - a:\n"
            "      b: 1\n"
            "      c: 2\n"
            "    d: [1, 2]\n"
            "  - {}\n"
            "  - l:\n"
            "      - x: 1\n");
  EXPECT_EQ(emit_yaml(ConfigNode::map()), "{}\n");
}

TEST(ConfigEmit, PlainWhereYamlAllows) {
  for (const char* plain : {"abc",      "maps/smudge.exr",
                            "a b",      "a:b",
                            "a#b",      "-a",
                            "?a",       ":a",
                            "a,b",      "a[b]",
                            "a}",       "true",
                            "5",        "~a",
                            "--",       "a\"b",
                            "a\\b",     "a'b",
                            "\xc3\xa9", "nULL"}) {
    EXPECT_EQ(value_text(plain), std::string("k: ") + plain + "\n") << plain;
  }
}

TEST(ConfigEmit, QuotedWhereYamlNeedsIt) {
  const std::pair<const char*, const char*> cases[] = {{"a: b", "\"a: b\""},
                                                       {"a #b", "\"a #b\""},
                                                       {"#a", "\"#a\""},
                                                       {"- a", "\"- a\""},
                                                       {"-", "\"-\""},
                                                       {"? a", "\"? a\""},
                                                       {",a", "\",a\""},
                                                       {"[a", "\"[a\""},
                                                       {"{a", "\"{a\""},
                                                       {"&a", "\"&a\""},
                                                       {"*a", "\"*a\""},
                                                       {"!a", "\"!a\""},
                                                       {"|a", "\"|a\""},
                                                       {">a", "\">a\""},
                                                       {"'a", "\"'a\""},
                                                       {"\"a", "\"\\\"a\""},
                                                       {"%a", "\"%a\""},
                                                       {"@a", "\"@a\""},
                                                       {"`a", "\"`a\""},
                                                       {"a ", "\"a \""},
                                                       {" a", "\" a\""},
                                                       {"a\tb", "\"a\\tb\""},
                                                       {"a\nb", "\"a\\nb\""},
                                                       {"~", "\"~\""},
                                                       {"", "\"\""},
                                                       {"null", "\"null\""},
                                                       {"NULL", "\"NULL\""},
                                                       {"Null", "\"Null\""},
                                                       {"a:", "\"a:\""},
                                                       {"a\x01", "\"a\\x01\""},
                                                       {"\x1b", "\"\\x1b\""},
                                                       {"a\xc2\x9f"
                                                        "b",
                                                        "\"a\\x9fb\""},
                                                       {"\xef\xbb\xbf"
                                                        "a",
                                                        "\"\\ufeffa\""},
                                                       {"a\bb", "\"a\\bb\""}};
  for (const auto& [text, quoted] : cases) {
    EXPECT_EQ(value_text(text), std::string("k: ") + quoted + "\n") << text;
  }
}

TEST(ConfigEmit, FlowListsQuoteFlowIndicators) {
  ConfigNode root = ConfigNode::map();
  root.set("f", list({s("a,b"), s("a b"), s("[x"), s("a:b"), s("a]")}));
  EXPECT_EQ(emit_yaml(root), "f: [\"a,b\", a b, \"[x\", a:b, \"a]\"]\n");
}

}  // namespace
}  // namespace rivulet::core
