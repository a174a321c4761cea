/// @file config_test_util.h
/// @brief Shared fixtures of the config tests: a schema like the modules' (groups, a top-level
/// key, every kind, a list), resolving YAML text, catching ConfigError text, temporary folders.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "error_text.h"
#include "rivulet/core/config.h"
#include "rivulet/core/error.h"

namespace rivulet::core::test {

namespace fs = std::filesystem;

inline Schema test_schema() {
  Schema drop;
  drop.number("volume_ul", 10, 0.01, 1000).vec2("position_m", std::nullopt, -100, 100);
  Schema s;
  s.number("pane.tilt_deg", 90, 0, 180)
      .number("pane.glass_thickness_mm", 5, 0.1, 100)
      .number("surface.receding_deg", 20, 0, 180)
      .number("surface.advancing_deg", 40, 0, 180)
      .number("air.humidity", 0.5, 0, 1)
      .integer("seed", 1, 0, 1000000)
      .boolean("vdb.enabled", false)
      .string("pane.drops_side", "far", {"far", "near"})
      .optional_string("surface.affinity_map")
      .vec2("pane.size_m", std::pair{1.0, 0.8}, 0.001, 100)
      .animated("rain.rate_mm_h", 5, 0, 500)
      .animated_vec2("wind.velocity_m_s", std::pair{0.0, 0.0}, -50, 50)
      .list("drops", drop);
  return s;
}

inline ResolvedConfig resolve(const std::string& yaml) {
  return test_schema().resolve(Config::load_string(yaml, "c.yaml", {}));
}

// The message of the ConfigError that f() throws, or "no error".
template <class F>
std::string what_of(F&& f) {
  return rivulet::test::error_text<ConfigError>(std::forward<F>(f));
}

inline std::string error_of(const std::string& yaml) {
  return what_of([&] { resolve(yaml); });
}

// A temporary folder of YAML files, removed at the end.
class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("rivulet-config-test-" + std::to_string(::getpid()) + "-" + std::to_string(count_++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
  static inline int count_ = 0;
};

}  // namespace rivulet::core::test
