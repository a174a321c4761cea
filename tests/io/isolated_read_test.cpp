// A read in a child process (io/isolated_read.h): its result comes back; its rivulet error comes
// back with its message; a child that aborts (as OpenVDB's assertions do on damaged data) or
// runs out of its memory limit gives an IoError naming the file, and the caller goes on.
#include "rivulet/io/isolated_read.h"

#include <cstdlib>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

using ::testing::HasSubstr;

std::string failure(const std::function<std::string()>& read, std::size_t limit = 1u << 30) {
  try {
    read_isolated("d.vdb", limit, read);
    ADD_FAILURE() << "the read succeeded";
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(IsolatedRead, TheChildsResultComesBack) {
  const std::string big(300000, 'x');  // more than a pipe holds at once
  EXPECT_EQ(read_isolated("d.vdb", 1u << 30, [&] { return "ok " + big; }), "ok " + big);
}

TEST(IsolatedRead, AnErrorInTheChildKeepsItsMessage) {
  EXPECT_EQ(failure([]() -> std::string { throw IoError("'d.vdb' is damaged: grid 'a'"); }),
            "'d.vdb' is damaged: grid 'a'");
}

TEST(IsolatedRead, AChildThatAbortsIsNamedAndTheCallerGoesOn) {
  EXPECT_THAT(failure([]() -> std::string { std::abort(); }),
              HasSubstr("'d.vdb' is damaged: the library reading it stopped with signal 6"));
}

TEST(IsolatedRead, AChildOverItsMemoryLimitIsNamed) {
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizer's allocator ends the child itself when its mapping is refused.
  const std::string expected = "'d.vdb' is damaged: its reader failed";
#else
  const std::string expected = "'d.vdb' is damaged: reading it asks for more than 512 MB of memory";
#endif
  const std::size_t limit = std::size_t{512} << 20;
  EXPECT_THAT(failure(
                  [] {
                    std::vector<char> v(std::size_t{2} << 30, 1);
                    return std::string(1, v.back());
                  },
                  limit),
              HasSubstr(expected));
}

}  // namespace
}  // namespace rivulet::io
