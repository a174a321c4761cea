// `rivulet info FILE...`: what an EXR (windows, channels, compression, attributes), a VDB (grids,
// classes, voxel sizes, active voxels, bounding boxes, metadata) or a config (resolved, hash)
// holds. Each unreadable file gets one error line naming it; the exit status is then non-zero.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.h"
#include "rivulet/core/error.h"
#include "rivulet/core/output_check.h"
#include "rivulet/io/file_info.h"

namespace rivulet::cli {

namespace {

struct InfoOptions {
  std::vector<std::string> files;
  bool json_stdout = false;
};

/// The report on one file and its text, or the one-line reason it has none (never lets
/// anything escape).
nlohmann::json report_or_error(const std::string& path, std::string& text, std::string& error) {
  try {
    nlohmann::json report = io::file_info(path);
    text = io::format_file_info(report);
    return report;
  } catch (const Error& e) {
    error = e.message();
  } catch (const std::bad_alloc&) {
    error = fmt::format("'{}' cannot be read: it asks for more memory than there is", path);
  } catch (const std::exception& e) {
    error = fmt::format("'{}' cannot be read: {}", path, e.what());
  } catch (...) {
    error = fmt::format("'{}' cannot be read: unknown error", path);
  }
  if (error.find(path) == std::string::npos) error = fmt::format("'{}': {}", path, error);
  for (char& c : error) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return nullptr;
}

void run_info(const InfoOptions& options, const CommonOptions& common) {
  core::RunFiles files;
  for (const std::string& path : options.files) files.input("files", path);
  files.output("--json", common.json_path).check();
  nlohmann::json reports = nlohmann::json::array();
  std::vector<std::string> failed;
  std::string last_error;
  for (const std::string& path : options.files) {
    std::string text, error;
    nlohmann::json report = report_or_error(path, text, error);
    if (report.is_null()) {
      failed.push_back(path);
      reports.push_back({{"path", path}, {"error", error}});
      last_error = error;
      // With one file main prints the message; with several, each failure gets its own line.
      if (options.files.size() > 1) std::cerr << "rivulet ERROR: " << error << "\n";
      continue;
    }
    if (!options.json_stdout && !common.quiet) std::cout << text;
    reports.push_back(std::move(report));
  }
  // Paths and damaged headers may hold invalid UTF-8: JSON gets U+FFFD in their place.
  const auto replace = nlohmann::json::error_handler_t::replace;
  if (options.json_stdout) std::cout << reports.dump(2, ' ', false, replace) << "\n";
  std::cout.flush();
  write_json_summary(
      common,
      nlohmann::json::parse(
          nlohmann::json{{"command", "info"}, {"files", reports}, {"failed", failed.size()}}.dump(
              -1, ' ', false, replace)));
  if (failed.size() == 1 && options.files.size() == 1) throw IoError(last_error);
  if (!failed.empty()) {
    std::string names;
    for (const std::string& f : failed) names += (names.empty() ? "" : ", ") + f;
    throw IoError(fmt::format("info: {} of {} files could not be read: {}", failed.size(),
                              options.files.size(), names));
  }
}

void setup_info(CLI::App& app, CommonOptions& common) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "info",
      "Describe EXR images (windows, channels, compression, attributes), VDB volumes (grids, "
      "classes, voxel sizes, active voxels, bounding boxes, metadata) and rivulet configs "
      "(resolved, with hash)");
  cmd->add_option("files", options->files, "Files to describe (.exr, .vdb, .yaml)")
      ->required()
      ->type_name("FILE");
  cmd->add_flag("--json-stdout", options->json_stdout,
                "Print the reports as a JSON array on stdout instead of text (the global "
                "--json FILE writes the same reports to FILE)");
  cmd->callback([options, &common] { run_info(*options, common); });
}

}  // namespace

RIVULET_COMMAND("info", setup_info);

}  // namespace rivulet::cli
