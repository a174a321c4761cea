// Atomic output files: temporary name in the same folder, fsync, rename (POSIX).
#include "rivulet/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::core {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> g_counter{0};

std::string folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

void check_folder(const std::string& path) {
  const std::string folder = folder_of(path);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw IoError(fmt::format("cannot write '{}': folder '{}' does not exist", path, folder));
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw IoError(fmt::format("cannot write '{}': folder '{}' is not writable ({})", path, folder,
                              std::strerror(errno)));
  }
}

void fsync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) {
    throw IoError(fmt::format("cannot reopen '{}' to sync it: {}", path, std::strerror(errno)));
  }
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw IoError(fmt::format("fsync of '{}' failed: {}", path, std::strerror(errno)));
}

}  // namespace

AtomicFile::AtomicFile(std::string final_path) : final_path_(std::move(final_path)) {
  check_folder(final_path_);
  const fs::path p(final_path_);
  temp_path_ = (p.parent_path() / fmt::format(".{}.rivulet-tmp-{}-{}{}", p.stem().string(),
                                              ::getpid(), g_counter++, p.extension().string()))
                   .string();
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_path_.c_str());
}

void AtomicFile::commit() {
  fsync_path(temp_path_);
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    throw IoError(fmt::format("cannot rename '{}' to '{}': {}", temp_path_, final_path_,
                              std::strerror(errno)));
  }
  committed_ = true;
  // Make the rename itself durable.
  const int dfd = ::open(folder_of(final_path_).c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  AtomicFile file(path);
  std::FILE* f = std::fopen(file.temp_path().c_str(), "wb");
  if (!f) throw IoError(fmt::format("cannot create '{}': {}", path, std::strerror(errno)));
  const std::size_t n = std::fwrite(contents.data(), 1, contents.size(), f);
  const bool ok = n == contents.size() && std::fclose(f) == 0;
  if (!ok) throw IoError(fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
  file.commit();
}

void check_writable(const std::string& path) {
  const std::string folder = folder_of(path);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    fs::create_directories(folder, ec);
    if (ec) {
      throw IoError(fmt::format("cannot write '{}': cannot create folder '{}': {}", path, folder,
                                ec.message()));
    }
  }
  AtomicFile probe(path);
  std::FILE* f = std::fopen(probe.temp_path().c_str(), "wb");
  if (!f) throw IoError(fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
  std::fclose(f);
}

}  // namespace rivulet::core
