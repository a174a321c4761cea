// Tests of atomic output files: commit gives the full content, a process that dies before
// commit (a simulated crash in a forked child) leaves no file under the final name and does
// not touch an existing one, and check_writable names a missing folder.
#include "rivulet/core/atomic_file.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::core {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rivulet-atomic-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      out.push_back(entry.path().filename().string());
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  // Forks a child that opens an AtomicFile for `path`, writes half of its data to the temporary
  // and then dies (by `signal`, or _exit when 0) without reaching commit().
  static void crash_while_writing(const std::string& path, int signal) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      AtomicFile file(path);
      std::FILE* f = std::fopen(file.temp_path().c_str(), "wb");
      if (f) {
        std::fputs("half of the ", f);
        std::fflush(f);
      }
      if (signal) ::raise(signal);
      _exit(0);
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    if (signal) {
      ASSERT_TRUE(WIFSIGNALED(status));
      EXPECT_EQ(WTERMSIG(status), signal);
    } else {
      ASSERT_TRUE(WIFEXITED(status));
    }
  }

  fs::path dir_;
};

TEST_F(AtomicFileTest, CommitGivesTheContentAndNoLeftovers) {
  const std::string path = (dir_ / "out.json").string();
  write_file_atomically(path, "{\"frames\": 3}\n");
  EXPECT_EQ(read(path), "{\"frames\": 3}\n");
  EXPECT_EQ(names(), (std::vector<std::string>{"out.json"}));
  write_file_atomically(path, "second");  // overwrites
  EXPECT_EQ(read(path), "second");
  EXPECT_EQ(names(), (std::vector<std::string>{"out.json"}));
}

TEST_F(AtomicFileTest, TemporaryIsHiddenBesideTheFinalFileWithItsExtension) {
  AtomicFile file((dir_ / "beach.0001.exr").string());
  const fs::path temp(file.temp_path());
  EXPECT_EQ(temp.parent_path(), dir_);
  EXPECT_EQ(temp.extension(), ".exr");
  EXPECT_EQ(temp.filename().string().rfind(".beach.0001.rivulet-tmp-", 0), 0u) << temp;
}

TEST_F(AtomicFileTest, CrashBeforeCommitLeavesNoFinalFile) {
  const std::string path = (dir_ / "beach.0001.exr").string();
  crash_while_writing(path, 0);
  crash_while_writing(path, SIGKILL);
  EXPECT_FALSE(fs::exists(path));
  for (const auto& name : names()) {  // at most hidden temporaries are left
    EXPECT_EQ(name.rfind(".beach.0001.rivulet-tmp-", 0), 0u) << name;
  }
}

TEST_F(AtomicFileTest, CrashWhileReplacingKeepsTheOldFile) {
  const std::string path = (dir_ / "frame.exr").string();
  write_file_atomically(path, "complete old frame");
  crash_while_writing(path, SIGKILL);
  EXPECT_EQ(read(path), "complete old frame");
}

TEST_F(AtomicFileTest, UncommittedTemporaryIsRemoved) {
  const std::string path = (dir_ / "out.txt").string();
  {
    AtomicFile file(path);
    std::ofstream(file.temp_path()) << "abandoned";
    EXPECT_TRUE(fs::exists(file.temp_path()));
  }
  EXPECT_TRUE(names().empty());
}

TEST_F(AtomicFileTest, ASymlinkIsWrittenThroughToItsTarget) {
  const fs::path real = dir_ / "real.json", link = dir_ / "link.json";
  write_file_atomically(real.string(), "keep");
  fs::create_symlink("real.json", link);  // relative, read from the link's folder
  write_file_atomically(link.string(), "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read(real), "new");
  EXPECT_EQ(names(), (std::vector<std::string>{"link.json", "real.json"}));
  const fs::path dangling = dir_ / "to-be.json";
  fs::create_symlink(dir_ / "made.json", dangling);
  write_file_atomically(dangling.string(), "made");
  EXPECT_TRUE(fs::is_symlink(dangling));
  EXPECT_EQ(read(dir_ / "made.json"), "made");
}

TEST_F(AtomicFileTest, AFifoOrDeviceIsNeverReplaced) {
  const std::string fifo = (dir_ / "pipe.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    write_file_atomically(fifo, "x");
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write '" + fifo + "': it is a FIFO, not a regular file");
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  const fs::path link = dir_ / "null.json";
  fs::create_symlink("/dev/null", link);
  try {
    write_file_atomically(link.string(), "x");
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '/dev/null' (the target of the link '" +
                                         link.string() + "'): it is a device, not a regular file");
  }
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(names(), (std::vector<std::string>{"null.json", "pipe.json"}));
}

TEST_F(AtomicFileTest, SigtermAndSigintRemoveTheTemporariesOfTheProcess) {
  for (int signal_number : {SIGTERM, SIGINT}) {
    const std::string path = (dir_ / "frame.exr").string();
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      install_signal_cleanup();
      AtomicFile first(path), second((dir_ / "other.exr").string());
      std::ofstream(first.temp_path()) << "half";
      std::ofstream(second.temp_path()) << "half";
      ::raise(signal_number);
      _exit(0);
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child ends by the signal, as without the handler";
    EXPECT_EQ(WTERMSIG(status), signal_number);
    EXPECT_TRUE(names().empty()) << names().front();
  }
}

TEST_F(AtomicFileTest, AtomicFileNamesAMissingFolder) {
  const std::string missing = (dir_ / "no-such-folder").string();
  try {
    AtomicFile file(missing + "/out.exr");
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write '" + missing + "/out.exr': folder '" + missing + "' does not exist");
  }
}

TEST_F(AtomicFileTest, CheckWritableMakesMissingFoldersAndLeavesThemEmpty) {
  const fs::path nested = dir_ / "shot" / "aov";
  check_writable((nested / "out.0001.exr").string());
  EXPECT_TRUE(fs::is_directory(nested));
  EXPECT_TRUE(fs::is_empty(nested));
}

TEST_F(AtomicFileTest, CheckWritableNamesAFolderThatCannotBeMade) {
  const fs::path file = dir_ / "plain-file";
  std::ofstream(file) << "x";
  const std::string out = (file / "sub" / "out.exr").string();
  try {
    check_writable(out);
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot write '" + out + "': cannot create folder '" +
                                              (file / "sub").string() + "': ",
                                          0),
              0u)
        << e.what();
  }
}

TEST_F(AtomicFileTest, CheckWritableLeavesNothingBehind) {
  check_writable((dir_ / "out.exr").string());
  EXPECT_TRUE(names().empty());
}

TEST_F(AtomicFileTest, CheckWritableRefusesAReadOnlyFolder) {
  if (geteuid() == 0) GTEST_SKIP() << "root may write into read-only folders";
  const fs::path locked = dir_ / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(check_writable((locked / "out.exr").string()), IoError);
  fs::permissions(locked, fs::perms::owner_all);
}

}  // namespace
}  // namespace rivulet::core
