/// @file shell_run.h
/// @brief Test helpers for whole-command tests: run a shell script with the built `rivulet` first
/// on PATH, capturing its exit status and output; temporary folders removed at the end.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rivulet::test {

/// What a script did.
struct ShellResult {
  int status = -1;     ///< exit status (128 + signal when killed)
  std::string output;  ///< stdout and stderr together
};

/// The folder of the built `rivulet` binary.
inline std::string rivulet_bin_dir() {
  return std::filesystem::path(RIVULET_BINARY).parent_path().string();
}

/// Reads a whole file; empty when it cannot be read.
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `script` with bash (errexit and pipefail on) in `cwd`, the built binary's folder first
/// on PATH, so that `rivulet` in the script is the binary under test.
inline ShellResult run_shell(const std::string& script, const std::filesystem::path& cwd) {
  static std::atomic<int> counter{0};
  const auto base = std::filesystem::temp_directory_path() /
                    ("rivulet-sh-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  const std::string script_path = base.string() + ".sh";
  const std::string log_path = base.string() + ".log";
  {
    std::ofstream out(script_path);
    out << "set -eo pipefail\nexport PATH='" << rivulet_bin_dir() << "':\"$PATH\"\n"
        << script << "\n";
  }
  const std::string cmd = "cd '" + cwd.string() + "' && bash '" + script_path + "' > '" + log_path +
                          "' 2>&1 < /dev/null";
  const int raw = std::system(cmd.c_str());
  ShellResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
  r.output = read_text(log_path);
  std::filesystem::remove(script_path);
  std::filesystem::remove(log_path);
  return r;
}

/// A fresh temporary folder, removed with everything in it when the object goes.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("rivulet-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace rivulet::test
