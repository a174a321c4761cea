// Tests that OpenEXR's thread pool follows TBB's allowed parallelism (--threads).
#include "rivulet/io/exr_threads.h"

#include <OpenEXR/ImfThreading.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

namespace rivulet::io {
namespace {

TEST(ExrThreads, FollowTbbsAllowedParallelism) {
  {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 3);
    EXPECT_EQ(exr_thread_count(), 3);
    EXPECT_EQ(Imf::globalThreadCount(), 3);
  }
  {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    EXPECT_EQ(exr_thread_count(), 1);
    EXPECT_EQ(Imf::globalThreadCount(), 1);
  }
}

}  // namespace
}  // namespace rivulet::io
