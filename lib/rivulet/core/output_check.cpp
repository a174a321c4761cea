// The one output check of every command: outputs against inputs and each other, --no-clobber,
// non-regular files, writable folders (DESIGN.md "Errors and bad input").
#include "rivulet/core/output_check.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include <filesystem>
#include <set>
#include <system_error>
#include <unordered_map>

#include <fmt/format.h>

#include "rivulet/core/atomic_file.h"

namespace rivulet::core {

namespace fs = std::filesystem;

namespace {

// What the check knows of a path: the names it is known under (its canonical folder and file
// name, and for an existing file its device and inode, so that a hard link, a symlink or a second
// spelling is the same file) and whether it exists and is a regular file.
struct PathFacts {
  std::vector<std::string> ids;
  bool exists = false, regular = false;
};

// Canonicalises each folder once: a pattern over 100k frames costs one stat per file.
class PathFactCache {
 public:
  PathFacts of(const std::string& path) {
    const fs::path p(path);
    const std::string folder = p.parent_path().string();
    auto it = folders_.find(folder);
    if (it == folders_.end()) {
      std::error_code ec;
      const fs::path abs = fs::absolute(folder.empty() ? fs::path(".") : fs::path(folder), ec);
      fs::path canonical = fs::weakly_canonical(abs, ec);
      it = folders_.emplace(folder, ec ? abs.string() : canonical.string()).first;
    }
    PathFacts facts;
    facts.ids.push_back((fs::path(it->second) / p.filename()).string());
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
      facts.exists = true;
      facts.regular = S_ISREG(st.st_mode);
      facts.ids.push_back(fmt::format("inode {}:{}", static_cast<unsigned long long>(st.st_dev),
                                      static_cast<unsigned long long>(st.st_ino)));
    }
    return facts;
  }

 private:
  std::unordered_map<std::string, std::string> folders_;
};

struct Named {
  const FileSet* set;
  std::string path;
};

class Index {
 public:
  void add(const PathFacts& facts, const FileSet& set, const std::string& path) {
    for (const std::string& id : facts.ids) by_id_.emplace(id, Named{&set, path});
  }
  const Named* find(const PathFacts& facts) const {
    for (const std::string& id : facts.ids) {
      if (auto it = by_id_.find(id); it != by_id_.end()) return &it->second;
    }
    return nullptr;
  }

 private:
  std::unordered_map<std::string, Named> by_id_;
};

void check_one(const FileSet& set, const std::string& path, const PathFacts& facts,
               const Index& inputs, const Index& outputs, const OutputPolicy& policy) {
  if (const Named* in = inputs.find(facts)) {
    throw OutputError(fmt::format("{} '{}' would overwrite the input '{}' ({})", set.option, path,
                                  in->path, in->set->option));
  }
  if (const Named* other = outputs.find(facts); other && other->set != &set) {
    throw OutputError(fmt::format("{} '{}' is also written by {} (each output needs its own file)",
                                  set.option, path, other->set->option));
  }
  if (facts.exists && !facts.regular) {
    throw OutputError(fmt::format("{} '{}' exists and is not a regular file", set.option, path));
  }
  if (policy.no_clobber && facts.exists) {
    throw OutputError(fmt::format("{} '{}' exists and --no-clobber is given", set.option, path));
  }
}

// The --no-clobber claims of this process: open, flock()ed lock files, removed at exit.
class Claims {
 public:
  static Claims& instance() {
    static Claims* claims = [] {
      auto* c = new Claims;  // never destroyed: the atexit handler below uses it
      std::atexit([] { Claims::instance().release_all(); });
      return c;
    }();
    return *claims;
  }

  void claim(const FileSet& set) {
    const std::string lock = no_clobber_lock_path(set.text);
    std::lock_guard<std::mutex> guard(mutex_);
    for (const auto& held : held_) {
      if (held.first == lock) return;
    }
    std::error_code ec;
    const fs::path folder = fs::path(lock).parent_path();
    if (!folder.empty()) fs::create_directories(folder, ec);
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw OutputError(
          fmt::format("{}: cannot claim '{}' for --no-clobber: cannot create '{}': {}", set.option,
                      set.text, lock, std::strerror(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      throw OutputError(fmt::format("{} '{}' is being written by another run (--no-clobber)",
                                    set.option, set.text));
    }
    held_.emplace_back(lock, fd);
  }

 private:
  void release_all() {
    std::lock_guard<std::mutex> guard(mutex_);
    for (const auto& [lock, fd] : held_) {
      ::unlink(lock.c_str());
      ::close(fd);
    }
    held_.clear();
  }

  std::mutex mutex_;
  std::vector<std::pair<std::string, int>> held_;
};

}  // namespace

std::string no_clobber_lock_path(const std::string& text) {
  const fs::path p(text);
  return (p.parent_path() / ("." + p.filename().string() + ".rivulet-lock")).string();
}

FramePattern output_pattern(const std::string& option, const std::string& text,
                            std::size_t frame_count) {
  FramePattern p = with_context(option, [&] { return FramePattern::parse(text); });
  if (!p.has_token() && frame_count > 1) {
    throw OutputError(
        fmt::format("{} '{}' has no frame token (####, %04d or @) but {} frames are written",
                    option, text, frame_count));
  }
  return p;
}

std::vector<std::string> FileSet::paths() const {
  if (!pattern) return {text};
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (int frame : frames) {
    std::string path = pattern->expand(frame);
    if (seen.insert(path).second) out.push_back(std::move(path));
  }
  return out;
}

RunFiles& RunFiles::input(const std::string& option, const std::string& path) {
  return add(inputs_, option, path);
}

RunFiles& RunFiles::input(const std::string& option, const FramePattern& pattern,
                          const std::vector<int>& frames) {
  return add(inputs_, option, pattern, frames);
}

RunFiles& RunFiles::output(const std::string& option, const std::string& path) {
  return add(outputs_, option, path);
}

RunFiles& RunFiles::output(const std::string& option, const FramePattern& pattern,
                           const std::vector<int>& frames) {
  return add(outputs_, option, pattern, frames);
}

RunFiles& RunFiles::add(std::vector<FileSet>& sets, const std::string& option,
                        const std::string& path) {
  if (!path.empty()) sets.push_back(FileSet{option, path, std::nullopt, {}});
  return *this;
}

RunFiles& RunFiles::add(std::vector<FileSet>& sets, const std::string& option,
                        const FramePattern& pattern, const std::vector<int>& frames) {
  FileSet set{option, pattern.text(), std::nullopt, {}};
  if (pattern.has_token()) {
    set.pattern = pattern;
    set.frames = frames;
  }
  sets.push_back(std::move(set));
  return *this;
}

void RunFiles::check(const OutputPolicy& policy) const {
  PathFactCache cache;
  Index inputs, outputs;
  for (const FileSet& set : inputs_) {
    for (const std::string& path : set.paths()) inputs.add(cache.of(path), set, path);
  }
  if (policy.no_clobber) {  // claimed before the files are looked at: no run slips in between
    for (const FileSet& set : outputs_) Claims::instance().claim(set);
  }
  std::vector<std::pair<const FileSet*, std::string>> writes;
  for (const FileSet& set : outputs_) {
    for (const std::string& path : set.paths()) {
      const PathFacts facts = cache.of(path);
      check_one(set, path, facts, inputs, outputs, policy);
      outputs.add(facts, set, path);
      writes.emplace_back(&set, path);
    }
  }
  std::set<std::string> folders;
  for (const auto& [set, path] : writes) {
    if (!folders.insert(fs::path(path).parent_path().string()).second) continue;
    try {
      check_writable(path);
    } catch (const IoError& e) {
      throw OutputError(fmt::format("{}: {}", set->option, e.message()));
    }
  }
}

}  // namespace rivulet::core
