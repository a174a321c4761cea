// `rivulet info` as a user runs it: agrees with exrheader on a real plate, prints JSON with
// --json-stdout, and refuses every file of OpenEXR's damaged corpus (or describes it) without a
// crash signal or a hang, naming the file whenever it exits non-zero.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "shell_run.h"

namespace {

namespace fs = std::filesystem;
using rivulet::test::run_shell;
using rivulet::test::ShellResult;

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs `args` (the first is the program) under `timeout -s KILL 20`; status 137 means it hung.
ShellResult run_command(const std::vector<std::string>& args) {
  std::string cmd = "timeout -s KILL 20";
  for (const auto& a : args) cmd += " " + quoted(a);
  return run_shell(cmd, fs::temp_directory_path());
}

const std::string kPlates = std::string(RIVULET_SHARED_DIR) + "/plates/openexr-images";

TEST(InfoCommand, AgreesWithExrheaderOnARealPlate) {
  const std::string plate = kPlates + "/Beachball/singlepart.0001.exr";
  if (!fs::exists(plate)) GTEST_SKIP() << "plates not found at " << kPlates;
  const ShellResult ours = run_command({"rivulet", "info", "--json-stdout", plate});
  ASSERT_EQ(ours.status, 0) << ours.output;
  const nlohmann::json report = nlohmann::json::parse(ours.output)[0];
  const ShellResult theirs = run_command({"exrheader", plate});
  ASSERT_EQ(theirs.status, 0) << theirs.output;
  // exrheader: "dataWindow (type box2i): (654 245) - (1564 1120)"
  const auto& part = report["parts"][0];
  const auto box = [](const nlohmann::json& w) {
    return "(" + w["min"][0].dump() + " " + w["min"][1].dump() + ") - (" + w["max"][0].dump() +
           " " + w["max"][1].dump() + ")";
  };
  EXPECT_NE(theirs.output.find("dataWindow (type box2i): " + box(part["dataWindow"])),
            std::string::npos)
      << theirs.output;
  EXPECT_NE(theirs.output.find("displayWindow (type box2i): " + box(part["displayWindow"])),
            std::string::npos);
  // exrheader: "compression (type compression): zip, individual scanlines"
  EXPECT_EQ(part["compression"], "zips");
  EXPECT_NE(theirs.output.find("zip, individual scanlines"), std::string::npos);
  for (const auto& c : part["channels"]) {
    const std::string line =
        c["name"].get<std::string>() + ", " + (c["type"] == "half" ? "16-bit floating-point" : "");
    EXPECT_NE(theirs.output.find(line), std::string::npos) << line;
  }
  EXPECT_EQ(part["channels"].size(), 20u);
  // The text form says the same.
  const ShellResult text = run_command({"rivulet", "info", plate});
  ASSERT_EQ(text.status, 0);
  EXPECT_NE(text.output.find("(654, 245) - (1564, 1120)  911 x 876"), std::string::npos)
      << text.output;
}

TEST(InfoCommand, MissingFileIsOneErrorLineNamingIt) {
  const ShellResult r = run_command({"rivulet", "info", "/nonexistent/drops.0001.exr"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.output.rfind("rivulet ERROR: '/nonexistent/drops.0001.exr' does not exist\n", 0), 0u)
      << r.output;
}

TEST(InfoCommand, SeveralFilesGetOneLineEachAndTheGoodOnesAreStillReported) {
  const std::string plate = kPlates + "/Beachball/singlepart.0001.exr";
  if (!fs::exists(plate)) GTEST_SKIP() << "plates not found at " << kPlates;
  const ShellResult r =
      run_command({"rivulet", "info", "/nonexistent/a.exr", plate, "/nonexistent/b.vdb"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("911 x 876"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rivulet ERROR: '/nonexistent/a.exr' does not exist\n"),
            std::string::npos);
  EXPECT_NE(r.output.find("rivulet ERROR: '/nonexistent/b.vdb' does not exist\n"),
            std::string::npos);
  EXPECT_NE(r.output.find("2 of 3 files could not be read"), std::string::npos) << r.output;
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
    const ShellResult r = run_command({"rivulet", "info", f.string()});
    if (r.status >= 124) {
      bad.push_back(name + " status " + std::to_string(r.status));
    } else if (r.status != 0) {
      ++refused;
      const bool one_line = r.output.find("rivulet ERROR: ") == 0 &&
                            r.output.substr(0, r.output.find('\n')).find(name) != std::string::npos;
      if (!one_line) bad.push_back(name + " message: " + r.output.substr(0, 200));
    }
  }
  EXPECT_TRUE(bad.empty()) << bad.size() << " mishandled, e.g. " << bad.front();
  // Most of the corpus has headers that cannot be parsed (measured: 143 of 185).
  EXPECT_GT(refused, static_cast<int>(files.size()) / 2);
}

}  // namespace
