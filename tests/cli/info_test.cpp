// `rivulet info` as a user runs it: agrees with exrheader on a real plate, prints JSON with
// --json-stdout, and refuses every file of OpenEXR's damaged corpus (or describes it) without a
// crash signal or a hang, naming the file whenever it exits non-zero.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int status = -1;  ///< exit code; 128 + signal for a signal; 124 for the 20 s timeout
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs `args` through the shell under `timeout 20`, capturing stdout and stderr.
CommandResult run_command(const std::vector<std::string>& args) {
  static int counter = 0;
  const fs::path base =
      fs::temp_directory_path() /
      ("rivulet-info-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::string cmd = "timeout -s KILL 20";
  for (const auto& a : args) cmd += " " + quoted(a);
  cmd += " >" + quoted(base.string() + ".out") + " 2>" + quoted(base.string() + ".err");
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = slurp(base.string() + ".out");
  r.err = slurp(base.string() + ".err");
  fs::remove(base.string() + ".out");
  fs::remove(base.string() + ".err");
  return r;
}

const std::string kPlates = std::string(RIVULET_SHARED_DIR) + "/plates/openexr-images";

TEST(InfoCommand, AgreesWithExrheaderOnARealPlate) {
  const std::string plate = kPlates + "/Beachball/singlepart.0001.exr";
  if (!fs::exists(plate)) GTEST_SKIP() << "plates not found at " << kPlates;
  const CommandResult ours = run_command({RIVULET_BINARY, "info", "--json-stdout", plate});
  ASSERT_EQ(ours.status, 0) << ours.err;
  const nlohmann::json report = nlohmann::json::parse(ours.out)[0];
  const CommandResult theirs = run_command({"exrheader", plate});
  ASSERT_EQ(theirs.status, 0) << theirs.err;
  // exrheader: "dataWindow (type box2i): (654 245) - (1564 1120)"
  const auto& part = report["parts"][0];
  const auto box = [](const nlohmann::json& w) {
    return "(" + w["min"][0].dump() + " " + w["min"][1].dump() + ") - (" + w["max"][0].dump() +
           " " + w["max"][1].dump() + ")";
  };
  EXPECT_NE(theirs.out.find("dataWindow (type box2i): " + box(part["dataWindow"])),
            std::string::npos)
      << theirs.out;
  EXPECT_NE(theirs.out.find("displayWindow (type box2i): " + box(part["displayWindow"])),
            std::string::npos);
  // exrheader: "compression (type compression): zip, individual scanlines"
  EXPECT_EQ(part["compression"], "zips");
  EXPECT_NE(theirs.out.find("zip, individual scanlines"), std::string::npos);
  for (const auto& c : part["channels"]) {
    const std::string line =
        c["name"].get<std::string>() + ", " + (c["type"] == "half" ? "16-bit floating-point" : "");
    EXPECT_NE(theirs.out.find(line), std::string::npos) << line;
  }
  EXPECT_EQ(part["channels"].size(), 20u);
  // The text form says the same.
  const CommandResult text = run_command({RIVULET_BINARY, "info", plate});
  ASSERT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("(654, 245) - (1564, 1120)  911 x 876"), std::string::npos) << text.out;
}

TEST(InfoCommand, MissingFileIsOneErrorLineNamingIt) {
  const CommandResult r = run_command({RIVULET_BINARY, "info", "/nonexistent/drops.0001.exr"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("rivulet ERROR: '/nonexistent/drops.0001.exr' does not exist\n", 0), 0u)
      << r.err;
}

TEST(InfoCommand, SeveralFilesGetOneLineEachAndTheGoodOnesAreStillReported) {
  const std::string plate = kPlates + "/Beachball/singlepart.0001.exr";
  if (!fs::exists(plate)) GTEST_SKIP() << "plates not found at " << kPlates;
  const CommandResult r =
      run_command({RIVULET_BINARY, "info", "/nonexistent/a.exr", plate, "/nonexistent/b.vdb"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("911 x 876"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("rivulet ERROR: '/nonexistent/a.exr' does not exist\n"), std::string::npos);
  EXPECT_NE(r.err.find("rivulet ERROR: '/nonexistent/b.vdb' does not exist\n"), std::string::npos);
  EXPECT_NE(r.err.find("2 of 3 files could not be read"), std::string::npos) << r.err;
}

TEST(InfoCommand, DamagedSampleNeverCrashesOrHangsAndErrorsNameTheFile) {
  const fs::path damaged = kPlates + "/Damaged";
  if (!fs::is_directory(damaged)) GTEST_SKIP() << "damaged corpus not found at " << damaged;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(damaged)) {
    if (e.is_regular_file() && e.path().extension() != ".rst") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 180u);
  // Every 10th file through the binary (the whole corpus runs in-process in tests/io and through
  // the binary in the damaged-plates acceptance check; a process start costs ~0.3-1.5 s here).
  std::vector<fs::path> sample;
  for (std::size_t i = 0; i < files.size(); i += 10) sample.push_back(files[i]);
  files = sample;
  std::vector<std::string> bad;
  int refused = 0;
  for (const auto& f : files) {
    const std::string name = f.filename().string();
    const CommandResult r = run_command({RIVULET_BINARY, "info", f.string()});
    if (r.status >= 124) {
      bad.push_back(name + " status " + std::to_string(r.status));
    } else if (r.status != 0) {
      ++refused;
      const bool one_line = r.err.find("rivulet ERROR: ") == 0 &&
                            r.err.substr(0, r.err.find('\n')).find(name) != std::string::npos;
      if (!one_line) bad.push_back(name + " message: " + r.err.substr(0, 200));
    }
  }
  EXPECT_TRUE(bad.empty()) << bad.size() << " mishandled, e.g. " << bad.front();
  // Most of the corpus has headers that cannot be parsed (measured: 143 of 185).
  EXPECT_GT(refused, static_cast<int>(files.size()) / 2);
}

}  // namespace
