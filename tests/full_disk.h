/// @file full_disk.h
/// @brief For the tests of writes to a full disk: a small tmpfs the test mounts (we run as root)
/// and fills, unmounted at the end. Where it cannot be mounted the test skips, saying why.
#pragma once

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace rivulet::test {

class FullDisk {
 public:
  /// Mounts a tmpfs of `size_kib` KiB; ok() says whether it worked, why() why not.
  explicit FullDisk(int size_kib = 256) {
    path_ = std::filesystem::temp_directory_path() /
            ("rivulet-full-disk-" + std::to_string(::getpid()) + "-" + std::to_string(count_++));
    std::filesystem::create_directories(path_);
    const std::string options = "size=" + std::to_string(size_kib) + "k";
    if (::mount("tmpfs", path_.c_str(), "tmpfs", 0, options.c_str()) != 0) {
      why_ = std::string("cannot mount a tmpfs to fill (") + std::strerror(errno) +
             "); run as root to test writes to a full disk";
    } else {
      mounted_ = true;
    }
  }
  ~FullDisk() {
    if (mounted_) ::umount2(path_.c_str(), MNT_DETACH);
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  FullDisk(const FullDisk&) = delete;
  FullDisk& operator=(const FullDisk&) = delete;

  bool ok() const { return mounted_; }
  const std::string& why() const { return why_; }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

  /// Fills the file system up to its last byte with a hidden file.
  void fill() const {
    std::FILE* f = std::fopen(path(".filler").c_str(), "wb");
    if (!f) return;
    const std::vector<char> block(4096, 'x');
    while (std::fwrite(block.data(), 1, block.size(), f) == block.size()) {
    }
    for (char c = 'x'; std::fwrite(&c, 1, 1, f) == 1 && std::fflush(f) == 0;) {
    }
    std::fclose(f);
  }

 private:
  std::filesystem::path path_;
  bool mounted_ = false;
  std::string why_;
  static inline int count_ = 0;
};

}  // namespace rivulet::test
