// Atomic output files: temporary name in the same folder, fsync, rename (POSIX).
#include "rivulet/core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::core {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> g_counter{0};

// The temporaries of live AtomicFiles, for the signal handler: fixed slots of malloc'd names,
// taken and given back with atomic exchanges, so that whoever exchanges a name out owns it and the
// handler does nothing but unlink().
constexpr std::size_t kTempSlots = 4096;
std::atomic<char*> g_temp_slots[kTempSlots];
static_assert(std::atomic<char*>::is_always_lock_free, "the signal handler needs lock-free slots");

int register_temp(const std::string& path) {
  char* name = ::strdup(path.c_str());
  if (!name) return -1;
  for (std::size_t i = 0; i < kTempSlots; ++i) {
    char* empty = nullptr;
    if (g_temp_slots[i].compare_exchange_strong(empty, name)) return static_cast<int>(i);
  }
  std::free(name);  // more live files than slots: only the destructor removes this one
  return -1;
}

void unregister_temp(int slot) {
  if (slot >= 0) std::free(g_temp_slots[slot].exchange(nullptr));
}

extern "C" void remove_temps_and_reraise(int signal_number) {
  for (auto& slot : g_temp_slots) {
    if (char* name = slot.exchange(nullptr)) ::unlink(name);
  }
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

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

AtomicFile::AtomicFile(std::string final_path) : final_path_(resolve_output_path(final_path)) {
  struct stat st {};
  if (::stat(final_path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    const std::string via =
        final_path_ == final_path ? "" : fmt::format(" (the target of the link '{}')", final_path);
    throw IoError(fmt::format("cannot write '{}'{}: it is {}, not a regular file", final_path_, via,
                              kind_of(st.st_mode)));
  }
  check_folder(final_path_);
  const fs::path p(final_path_);
  temp_path_ = (p.parent_path() / fmt::format(".{}.rivulet-tmp-{}-{}{}", p.stem().string(),
                                              ::getpid(), g_counter++, p.extension().string()))
                   .string();
  temp_slot_ = register_temp(temp_path_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_path_.c_str());
  unregister_temp(temp_slot_);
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

std::string resolve_output_path(const std::string& path) {
  fs::path current(path);
  for (int hops = 0; hops < 40; ++hops) {  // 40: the kernel's own limit on a chain of links
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(current, ec))) return current.string();
    const fs::path target = fs::read_symlink(current, ec);
    if (ec) return current.string();
    current = target.is_absolute() ? target : current.parent_path() / target;
  }
  throw IoError(fmt::format("cannot write '{}': too many levels of symbolic links", path));
}

void install_signal_cleanup() {
  for (int signal_number : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    ::sigaction(signal_number, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // nohup and friends: stay ignored
    struct sigaction action {};
    action.sa_handler = remove_temps_and_reraise;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal_number, &action, nullptr);
  }
}

}  // namespace rivulet::core
