// Every `rivulet` command example in README.md and docs/*.md is run, so the docs cannot drift
// from the program (as OpenImageIO runs its docs examples). The rules, also in docs/index.md
// ("Examples in these docs are tested"):
//  - a fenced block marked ```sh (or ```bash, ```shell) with at least one line that starts with
//    `rivulet` is an example; other blocks (build commands, output, YAML) are not run;
//  - the examples of one file run in order, with bash -e, in one fresh folder, so a later block
//    may use what an earlier one wrote; `rivulet` is the binary under test;
//  - `../shared` from that folder is the shared/ folder with the test plates: an example that
//    names it is skipped when the plates are absent;
//  - `<!-- docs-test: skip -->` on the line before a fence leaves that block out (say why);
//  - an example must write what it names: after it ran, every frame pattern given to --aov,
//    --vdb, --points, --checkpoint or --out (with `#`) has at least one file.
#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shell_run.h"

namespace rivulet::test {
namespace {

namespace fs = std::filesystem;

struct Example {
  std::string file;
  int line = 0;  ///< of the opening fence, 1-based
  std::string script;
  bool needs_shared = false;
};

bool is_shell_fence(const std::string& info) {
  return info == "sh" || info == "bash" || info == "shell";
}

bool runs_rivulet(const std::string& script) {
  static const std::regex command(R"((^|\n)[ \t]*rivulet([ \t]|\n|$))");
  return std::regex_search(script, command);
}

std::vector<Example> extract_examples(const std::string& markdown, const std::string& file) {
  std::vector<Example> out;
  std::istringstream in(markdown);
  std::string line;
  int number = 0;
  bool skip_next = false;
  bool in_block = false;
  bool keep = false;
  std::string fence;
  Example current;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t indent = line.find_first_not_of(' ');
    const std::string trimmed = indent == std::string::npos ? "" : line.substr(indent);
    if (!in_block) {
      if (trimmed.rfind("```", 0) == 0) {
        in_block = true;
        fence = trimmed.substr(0, trimmed.find_first_not_of('`'));
        std::string info = trimmed.substr(fence.size());
        info = info.substr(0, info.find_first_of(" {"));
        keep = is_shell_fence(info) && !skip_next;
        current = Example{file, number, "", false};
      } else if (!trimmed.empty()) {
        skip_next = trimmed.rfind("<!-- docs-test: skip", 0) == 0;
      }
      continue;
    }
    if (trimmed.rfind(fence, 0) == 0 && trimmed.find_first_not_of('`') == std::string::npos) {
      in_block = false;
      skip_next = false;
      if (keep && runs_rivulet(current.script)) {
        current.needs_shared = current.script.find("../shared") != std::string::npos;
        out.push_back(current);
      }
      continue;
    }
    current.script += line + "\n";
  }
  return out;
}

bool shared_plates_present() {
  return fs::is_directory(fs::path(RIVULET_SHARED_DIR) / "plates");
}

// The frame patterns an example names as outputs (--aov, --vdb, --points, --checkpoint, --out
// with `#`), where they can be read plainly (no quotes or variables).
std::vector<std::string> named_patterns(const std::string& script) {
  static const std::regex option(R"(--(aov|vdb|points|checkpoint|out)[ =]([^\s'"$]+))");
  std::vector<std::string> out;
  for (std::sregex_iterator it(script.begin(), script.end(), option), end; it != end; ++it) {
    const std::string pattern = (*it)[2];
    if (pattern.find('#') != std::string::npos) out.push_back(pattern);
  }
  return out;
}

// True when a file of `pattern` (`#` one digit each) exists under `work`.
bool pattern_has_a_file(const fs::path& work, const std::string& pattern) {
  const fs::path p = work / pattern;
  std::string re;
  for (const char c : p.filename().string()) {
    static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
    re += c == '#' ? std::string("[0-9-]") : std::regex_replace(std::string(1, c), special, "\\$&");
  }
  const std::regex name(re);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(p.parent_path(), ec)) {
    if (std::regex_match(e.path().filename().string(), name)) return true;
  }
  return false;
}

/// Runs the examples of one file in `root`/work; returns one message per failure (the first
/// failure stops the file, since later examples may need its outputs).
std::vector<std::string> run_examples(const std::vector<Example>& examples, const fs::path& root,
                                      int* skipped) {
  std::vector<std::string> failures;
  const fs::path work = root / "work";
  fs::create_directories(work);
  if (shared_plates_present()) {
    fs::create_directory_symlink(fs::absolute(RIVULET_SHARED_DIR), root / "shared");
  }
  for (const Example& ex : examples) {
    if (ex.needs_shared && !shared_plates_present()) {
      ++*skipped;
      continue;
    }
    const ShellResult r = run_shell(ex.script, work);
    if (r.status != 0) {
      const std::string tail =
          r.output.size() > 3000 ? r.output.substr(r.output.size() - 3000) : r.output;
      failures.push_back(ex.file + ":" + std::to_string(ex.line) + ": example exited with " +
                         std::to_string(r.status) + "\n--- example:\n" + ex.script +
                         "--- output:\n" + tail);
      break;
    }
    for (const std::string& pattern : named_patterns(ex.script)) {
      if (!pattern_has_a_file(work, pattern)) {
        failures.push_back(ex.file + ":" + std::to_string(ex.line) + ": example names " + pattern +
                           " but wrote no file of it");
      }
    }
  }
  return failures;
}

std::vector<std::string> markdown_files() {
  std::vector<std::string> files{"README.md"};
  std::error_code ec;
  std::vector<std::string> docs;
  for (const auto& e : fs::directory_iterator(fs::path(RIVULET_SOURCE_DIR) / "docs", ec)) {
    if (e.path().extension() == ".md") docs.push_back("docs/" + e.path().filename().string());
  }
  std::sort(docs.begin(), docs.end());
  files.insert(files.end(), docs.begin(), docs.end());
  return files;
}

class DocsExamples : public ::testing::TestWithParam<std::string> {};

TEST_P(DocsExamples, RunAndSucceed) {
  const std::string file = GetParam();
  const std::string text = read_text(fs::path(RIVULET_SOURCE_DIR) / file);
  ASSERT_FALSE(text.empty()) << file << " is missing or empty";
  const std::vector<Example> examples = extract_examples(text, file);
  if (examples.empty()) GTEST_SKIP() << file << " has no rivulet examples";
  TempDir root("docs-examples");
  int skipped = 0;
  for (const std::string& f : run_examples(examples, root.path(), &skipped)) ADD_FAILURE() << f;
  if (skipped > 0 && skipped == static_cast<int>(examples.size())) {
    GTEST_SKIP() << "every example of " << file << " needs ../shared, which is absent";
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Markdown, DocsExamples, ::testing::ValuesIn(markdown_files()), test_name);

TEST(DocsExampleRules, ReadmeHasExamplesForTheEverydayCommands) {
  const std::vector<Example> examples =
      extract_examples(read_text(fs::path(RIVULET_SOURCE_DIR) / "README.md"), "README.md");
  std::string all;
  for (const Example& ex : examples) all += ex.script;
  const ShellResult help = run_shell("rivulet --help", fs::temp_directory_path());
  for (const std::string cmd : {"demo", "sim", "comp", "review"}) {
    if (help.output.find("\n  " + cmd + " ") == std::string::npos) continue;  // not built yet
    EXPECT_NE(all.find("rivulet " + cmd + " "), std::string::npos)
        << "README has no tested example of rivulet " << cmd;
  }
  EXPECT_NE(all.find("rivulet demo "), std::string::npos);
}

TEST(DocsExampleRules, OnlyShellBlocksThatRunRivuletAreExamples) {
  const std::string md =
      "Text\n"
      "```sh\nrivulet --version\n```\n"               // 2: an example
      "```sh\ncmake -S . -B build\n```\n"             // 5: no rivulet command
      "```yaml\nrivulet: 1\n```\n"                    // 8: not shell
      "<!-- docs-test: skip (needs a GPU) -->\n"      // 11
      "```bash\nrivulet comp --mode raytrace\n```\n"  // 12: skipped
      "````shell\n  rivulet info ../shared/x.exr\n```\nstill inside\n````\n";  // 15
  const std::vector<Example> ex = extract_examples(md, "t.md");
  ASSERT_EQ(ex.size(), 2u);
  EXPECT_EQ(ex[0].line, 2);
  EXPECT_EQ(ex[0].script, "rivulet --version\n");
  EXPECT_FALSE(ex[0].needs_shared);
  EXPECT_EQ(ex[1].line, 15);
  EXPECT_EQ(ex[1].script, "  rivulet info ../shared/x.exr\n```\nstill inside\n");
  EXPECT_TRUE(ex[1].needs_shared);
}

TEST(DocsExampleRules, AFailingExampleIsReportedWithItsFileAndLine) {
  const std::string md =
      "```sh\nrivulet --version > version.txt\n```\n"
      "```sh\nrivulet --no-such-option\n```\n"
      "```sh\nrivulet --version\n```\n";
  TempDir root("docs-rules");
  int skipped = 0;
  const std::vector<std::string> failures =
      run_examples(extract_examples(md, "guide.md"), root.path(), &skipped);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].rfind("guide.md:4: example exited with", 0), 0u) << failures[0];
  EXPECT_NE(failures[0].find("no-such-option"), std::string::npos) << failures[0];
  EXPECT_TRUE(fs::exists(root.path() / "work" / "version.txt"))
      << "examples run in order in one folder";
}

TEST(DocsExampleRules, AnExampleMustWriteTheOutputsItNames) {
  const std::string md =
      "```sh\nrivulet --version > v.0001.txt\n: --out v.####.txt --vdb w.####.vdb\n```\n";
  TempDir root("docs-rules");
  int skipped = 0;
  const std::vector<std::string> failures =
      run_examples(extract_examples(md, "g.md"), root.path(), &skipped);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_NE(failures[0].find("g.md:1: example names w.####.vdb but wrote no file of it"),
            std::string::npos)
      << failures[0];
}

TEST(DocsExampleRules, ReadmeSimExampleWritesAovsAndVdbs) {
  const std::vector<Example> examples =
      extract_examples(read_text(fs::path(RIVULET_SOURCE_DIR) / "README.md"), "README.md");
  bool found = false;
  for (const Example& ex : examples) {
    if (ex.script.find("rivulet sim ") == std::string::npos) continue;
    found = true;
    // "every frame gets an AOV EXR and a VDB level set of the drops", says the README
    EXPECT_NE(ex.script.find("--aov "), std::string::npos) << ex.script;
    EXPECT_NE(ex.script.find("--vdb "), std::string::npos) << ex.script;
  }
  EXPECT_TRUE(found);
}

TEST(DocsExampleRules, ExamplesRunInOneFolderInOrder) {
  const std::string md =
      "```sh\nrivulet --version > v.txt\n```\n"
      "```sh\nrivulet --help >> v.txt\ngrep -q '^rivulet ' v.txt\n```\n";
  TempDir root("docs-rules");
  int skipped = 0;
  EXPECT_TRUE(run_examples(extract_examples(md, "g.md"), root.path(), &skipped).empty());
  EXPECT_NE(read_text(root.path() / "work" / "v.txt").find("Usage: rivulet"), std::string::npos);
}

}  // namespace
}  // namespace rivulet::test
