// OpenEXR's thread pool follows TBB's allowed parallelism.
#include "rivulet/io/exr_threads.h"

#include <mutex>

#include <OpenEXR/ImfThreading.h>
#include <tbb/global_control.h>

namespace rivulet::io {

int exr_thread_count() {
  static std::mutex mutex;
  const int threads = static_cast<int>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  const std::lock_guard<std::mutex> lock(mutex);
  if (Imf::globalThreadCount() != threads) Imf::setGlobalThreadCount(threads);
  return threads;
}

}  // namespace rivulet::io
