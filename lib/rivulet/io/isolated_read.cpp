// A read of an untrusted file in a child process. See isolated_read.h.
#include "rivulet/io/isolated_read.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <new>

#include <fmt/format.h>

#include "rivulet/core/error.h"

// Present only in sanitizer builds (weak: null otherwise).
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace rivulet::io {

namespace {

// The child's answer: a status byte ('+' the result, '!' an error message), then the text.
void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// The process's data size (VmData in /proc/self/status), in bytes.
std::size_t data_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmData:", 0) == 0) return std::stoull(line.substr(7)) * 1024;
  }
  return 0;
}

[[noreturn]] void run_child(int fd, std::size_t memory_limit_bytes,
                            const std::function<std::string()>& read) {
  // What the library says about damaged data (an assertion's text) is not the user's message.
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDERR_FILENO);
  // RLIMIT_DATA (private writable mappings, Linux 4.7 on) above what the process already has
  // (a sanitizer build has reserved terabytes of shadow and allocator space before the fork).
  const std::size_t limit_bytes = data_bytes() + memory_limit_bytes;
  const rlimit limit{limit_bytes, limit_bytes};
  setrlimit(RLIMIT_DATA, &limit);
  // A library's fatal signal ends the child as that signal (not through handlers the parent
  // installed, such as a fuzzer's).
  for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGILL, SIGFPE}) std::signal(sig, SIG_DFL);
  // Nor through a sanitizer's death callback (a fuzzer's, which would save the parent's input
  // as a crash of its own).
  if (__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
  std::string answer;
  int code = 0;
  try {
    answer = "+" + read();
  } catch (const Error& e) {
    answer = "!" + e.message();
    code = 1;
  } catch (const std::bad_alloc&) {
    answer = "";
    code = 3;
  } catch (...) {
    code = 4;
  }
  write_all(fd, answer);
  ::close(fd);
  ::_exit(code);  // no destructors, atexit handlers or leak checks of the parent's state
}

}  // namespace

std::string read_isolated(const std::string& path, std::size_t memory_limit_bytes,
                          const std::function<std::string()>& read) {
  int fds[2];
  if (::pipe(fds) != 0) {
    throw IoError(fmt::format("reading '{}': cannot make a pipe: {}", path, std::strerror(errno)));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw IoError(
        fmt::format("reading '{}': cannot start a reader: {}", path, std::strerror(errno)));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], memory_limit_bytes, read);
  }
  ::close(fds[1]);
  std::string answer;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    answer.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !answer.empty() && answer[0] == '+') {
    return answer.substr(1);
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 1 && !answer.empty() && answer[0] == '!') {
    throw IoError(answer.substr(1));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3) {
    throw IoError(fmt::format("'{}' is damaged: reading it asks for more than {} MB of memory",
                              path, memory_limit_bytes >> 20));
  }
  if (WIFSIGNALED(status)) {
    throw IoError(fmt::format("'{}' is damaged: the library reading it stopped with signal {} ({})",
                              path, WTERMSIG(status), strsignal(WTERMSIG(status))));
  }
  throw IoError(fmt::format("'{}' is damaged: its reader failed (status {})", path, status));
}

}  // namespace rivulet::io
