/// @file tool_output.h
/// @brief Test helpers that read what exrheader and oiiotool print: a channel's pixel type in
/// exrheader's channel list, the figures of an oiiotool --printstats line.
#pragma once

#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rivulet::test {

/// Expects exrheader's `output` to list each of `channels` with `type` ("32-bit floating-point").
inline void expect_exr_channels(const std::string& output,
                                std::initializer_list<const char*> channels,
                                const std::string& type) {
  for (const char* c : channels) {
    EXPECT_THAT(output, ::testing::HasSubstr(std::string("\n    ") + c + ", " + type)) << c;
  }
}

/// The values after "Stats `label`:" ("Min", "Max", "Avg") on the first oiiotool --printstats
/// line after `marker` in `output`; empty when there is none.
inline std::vector<double> oiiotool_stats(const std::string& output, const std::string& marker,
                                          const std::string& label) {
  const auto from = output.find(marker);
  if (from == std::string::npos) return {};
  const std::string key = "Stats " + label + ":";
  const auto at = output.find(key, from);
  if (at == std::string::npos) return {};
  const auto begin = at + key.size();
  std::istringstream line(output.substr(begin, output.find('\n', at) - begin));
  std::vector<double> values;
  double v = 0;
  while (line >> v) values.push_back(v);
  return values;
}

}  // namespace rivulet::test
