// file_info dispatch: files are told apart by their magic numbers, not their names; missing,
// folder and foreign files are refused with a message naming them.
#include "rivulet/io/file_info.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "error_text.h"
#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

namespace fs = std::filesystem;

fs::path write_bytes(const std::string& name, const std::string& bytes) {
  const fs::path p =
      fs::temp_directory_path() / ("rivulet-file-info-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string error_of(const std::string& path) {
  return test::error_text<IoError>([&] { file_info(path); });
}

TEST(FileInfo, SniffsMagicNumbersWhateverTheName) {
  const fs::path exr = write_bytes("image.vdb", std::string("\x76\x2f\x31\x01\x02\0\0\0", 8));
  const fs::path vdb = write_bytes("volume.exr", std::string("\x20\x42\x44\x56\0\0\0\0", 8));
  const fs::path yaml = write_bytes("c.yaml", "seed: 1\n");
  const fs::path text = write_bytes("notes.txt", "hello world\n");
  EXPECT_EQ(sniff_file_kind(exr.string()), FileKind::Exr);
  EXPECT_EQ(sniff_file_kind(vdb.string()), FileKind::Vdb);
  EXPECT_EQ(sniff_file_kind(yaml.string()), FileKind::Config);
  EXPECT_EQ(sniff_file_kind(text.string()), FileKind::Unknown);
  for (const auto& p : {exr, vdb, yaml, text}) fs::remove(p);
}

TEST(FileInfo, RefusesMissingFoldersAndForeignFilesNamingThem) {
  EXPECT_NE(
      error_of("/nonexistent/rivulet/x.exr").find("'/nonexistent/rivulet/x.exr' does not exist"),
      std::string::npos);
  const std::string folder = fs::temp_directory_path().string();
  EXPECT_NE(error_of(folder).find("is a folder"), std::string::npos);
  EXPECT_NE(error_of("/dev/null").find("'/dev/null' is not a regular file"), std::string::npos);
  const fs::path text = write_bytes("notes.txt", "hello world\n");
  const std::string message = error_of(text.string());
  fs::remove(text);
  EXPECT_NE(message.find(text.string()), std::string::npos) << message;
  EXPECT_NE(message.find("not an OpenEXR image"), std::string::npos) << message;
}

TEST(FileInfo, ConfigIsResolvedWithDefaultsAndHashed) {
  const fs::path a = write_bytes("a.yaml", "seed: 7\npane: { tilt_deg: 45 }\n");
  const fs::path b = write_bytes("b.yaml", "pane: { tilt_deg: 45 }\nseed: 7\n");
  const nlohmann::json ra = file_info(a.string()), rb = file_info(b.string());
  fs::remove(a);
  fs::remove(b);
  EXPECT_EQ(ra["format"], "rivulet config");
  const std::string hash = ra["hash"];
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(hash.find_first_not_of("0123456789abcdef"), std::string::npos) << hash;
  // The same config written in another order resolves to the same text and hash.
  EXPECT_EQ(ra["hash"], rb["hash"]);
  EXPECT_EQ(ra["yaml"], rb["yaml"]);
  const std::string yaml = ra["yaml"];
  EXPECT_NE(yaml.find("seed: 7"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("tilt_deg: 45"), std::string::npos) << yaml;
  // Defaults are filled in (DESIGN.md: drops_side far, 5 mm glass).
  EXPECT_NE(yaml.find("drops_side: far"), std::string::npos) << yaml;
  EXPECT_NE(format_file_info(ra).find("rivulet config, hash " + hash), std::string::npos);
}

TEST(FileInfo, BadConfigKeyIsAConfigErrorNamingFileAndKey) {
  const fs::path c = write_bytes("bad.yaml", "seed: 1\npane: { tilt_dge: 45 }\n");
  try {
    file_info(c.string());
    fs::remove(c);
    FAIL() << "a misspelt key was accepted";
  } catch (const ConfigError& e) {
    fs::remove(c);
    const std::string message = e.what();
    EXPECT_NE(message.find(c.string()), std::string::npos) << message;
    EXPECT_NE(message.find("tilt_dge"), std::string::npos) << message;
  }
}

TEST(FileInfo, TextReportShowsWindowsAndChannels) {
  const nlohmann::json report = {
      {"path", "a.exr"},
      {"format", "OpenEXR"},
      {"parts",
       {{{"storage", "scanlineimage"},
         {"compression", "zip"},
         {"dataWindow", {{"min", {0, 0}}, {"max", {9, 4}}, {"width", 10}, {"height", 5}}},
         {"displayWindow", {{"min", {0, 0}}, {"max", {9, 4}}, {"width", 10}, {"height", 5}}},
         {"channels", {{{"name", "mask.Y"}, {"type", "half"}, {"xSampling", 1}, {"ySampling", 1}}}},
         {"attributes", nlohmann::json::object()}}}}};
  const std::string text = format_file_info(report);
  EXPECT_NE(text.find("a.exr: OpenEXR, 1 part"), std::string::npos) << text;
  EXPECT_NE(text.find("compression zip"), std::string::npos) << text;
  EXPECT_NE(text.find("(0, 0) - (9, 4)  10 x 5"), std::string::npos) << text;
  EXPECT_NE(text.find("mask.Y"), std::string::npos) << text;
}

TEST(FileInfo, DamagedCorpusIsDescribedOrRefusedNamingTheFile) {
  const fs::path damaged = std::string(RIVULET_SHARED_DIR) + "/plates/openexr-images/Damaged";
  if (!fs::is_directory(damaged)) GTEST_SKIP() << "damaged corpus not found at " << damaged;
  int files = 0, refused = 0;
  for (const auto& e : fs::directory_iterator(damaged)) {
    if (!e.is_regular_file() || e.path().extension() == ".rst") continue;
    ++files;
    const std::string path = e.path().string();
    try {
      const nlohmann::json report = file_info(path);
      EXPECT_FALSE(format_file_info(report).empty());
    } catch (const IoError& error) {
      ++refused;
      const std::string message = error.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  EXPECT_GE(files, 180);
  // Measured with OpenEXR 3.1.5: 143 of the 185 headers cannot be parsed.
  EXPECT_GT(refused, files / 2);
}

}  // namespace
}  // namespace rivulet::io
