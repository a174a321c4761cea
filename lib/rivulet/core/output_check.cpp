// The one output check of every command: outputs against inputs and each other, --no-clobber,
// non-regular files, writable folders (DESIGN.md "Errors and bad input").
#include "rivulet/core/output_check.h"

#include <sys/stat.h>

#include <filesystem>
#include <set>
#include <system_error>
#include <unordered_map>

#include <fmt/format.h>

#include "rivulet/core/atomic_file.h"

namespace rivulet::core {

namespace fs = std::filesystem;

namespace {

// Names under which a path is known: its canonical form, and for an existing file its device and
// inode (so that a hard link or a second spelling is the same file).
std::vector<std::string> identities(const std::string& path) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
  std::vector<std::string> out{ec ? path : canonical.string()};
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    out.push_back(fmt::format("inode {}:{}", static_cast<unsigned long long>(st.st_dev),
                              static_cast<unsigned long long>(st.st_ino)));
  }
  return out;
}

struct Named {
  const FileSet* set;
  std::string path;
};

class Index {
 public:
  void add(const FileSet& set, const std::string& path) {
    for (std::string& id : identities(path)) by_id_.emplace(std::move(id), Named{&set, path});
  }
  const Named* find(const std::string& path) const {
    for (const std::string& id : identities(path)) {
      if (auto it = by_id_.find(id); it != by_id_.end()) return &it->second;
    }
    return nullptr;
  }

 private:
  std::unordered_map<std::string, Named> by_id_;
};

void check_one(const FileSet& set, const std::string& path, const Index& inputs,
               const Index& outputs, const OutputPolicy& policy) {
  if (const Named* in = inputs.find(path)) {
    throw OutputError(fmt::format("{} '{}' would overwrite the input '{}' ({})", set.option, path,
                                  in->path, in->set->option));
  }
  if (const Named* other = outputs.find(path); other && other->set != &set) {
    throw OutputError(fmt::format("{} '{}' is also written by {} (each output needs its own file)",
                                  set.option, path, other->set->option));
  }
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw OutputError(fmt::format("{} '{}' exists and is not a regular file", set.option, path));
  }
  if (policy.no_clobber && fs::exists(status)) {
    throw OutputError(fmt::format("{} '{}' exists and --no-clobber is given", set.option, path));
  }
}

}  // namespace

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
  Index inputs, outputs;
  for (const FileSet& set : inputs_) {
    for (const std::string& path : set.paths()) inputs.add(set, path);
  }
  std::vector<std::pair<const FileSet*, std::string>> writes;
  for (const FileSet& set : outputs_) {
    for (const std::string& path : set.paths()) {
      check_one(set, path, inputs, outputs, policy);
      outputs.add(set, path);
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
