/// @file temp_dir_fixture.h
/// @brief A GoogleTest fixture with a fresh temporary folder per test, removed afterwards.
#pragma once

#include <unistd.h>

#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace rivulet::io {

class TempDirTest : public ::testing::Test {
 protected:
  std::filesystem::path dir;
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = std::filesystem::temp_directory_path() /
          fmt::format("rivulet-{}-{}-{}", info->test_suite_name(), ::getpid(), info->name());
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
};

}  // namespace rivulet::io
