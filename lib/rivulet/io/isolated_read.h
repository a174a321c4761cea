/// @file isolated_read.h
/// @brief Runs a read of an untrusted file in a child process, so that what the library doing the
/// read does with damaged data (an assertion that aborts, gigabytes allocated, a read past a
/// buffer) ends the child, not the caller.
///
/// Used where rivulet cannot check a format's blocks before the library reads them: the attribute
/// buffers of OpenVDB point grids, written in several passes of paged, compressed streams that
/// OpenVDB 10.0's reader trusts (docs/vdb-spec.md, "rivulet info").
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace rivulet::io {

/// Calls `read` in a forked child with its data (heap) limited to `memory_limit_bytes` and
/// returns the string it returns. An
/// rivulet::Error it throws is thrown again here with its message; a child that dies (a signal,
/// running out of its memory) or fails otherwise gives an IoError naming `path` and how it ended.
std::string read_isolated(const std::string& path, std::size_t memory_limit_bytes,
                          const std::function<std::string()>& read);

}  // namespace rivulet::io
