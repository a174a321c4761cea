/// @file exr_threads.h
/// @brief OpenEXR's global thread pool sized to the parallelism TBB allows (`--threads`), so EXR
/// compression and decompression use the same cores as the rest of rivulet.
#pragma once

namespace rivulet::io {

/// Sets OpenEXR's global thread count to TBB's max_allowed_parallelism when it differs
/// (thread-safe) and returns it, for Imf::InputFile / Imf::OutputFile's numThreads.
int exr_thread_count();

}  // namespace rivulet::io
