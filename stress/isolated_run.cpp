#include "stress/isolated_run.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::stress {

namespace {

void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void child(int out_fd, int err_fd, const std::function<std::string()>& work) {
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDOUT_FILENO);
  if (err_fd >= 0) ::dup2(err_fd, STDERR_FILENO);
  std::string result;
  try {
    result = work();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uncaught exception: %s\n", e.what());
    std::_Exit(70);
  }
  write_all(out_fd, result);
  std::_Exit(0);  // no atexit handlers, no flushing of buffers inherited from the parent
}

// The last `limit` bytes of the scratch file, on one line.
std::string tail(int fd, std::size_t limit) {
  const off_t size = ::lseek(fd, 0, SEEK_END);
  if (size <= 0) return {};
  const off_t from = size > static_cast<off_t>(limit) ? size - static_cast<off_t>(limit) : 0;
  std::string s(static_cast<std::size_t>(size - from), '\0');
  if (::pread(fd, s.data(), s.size(), from) < 0) return {};
  for (char& ch : s) {
    if (ch == '\n') ch = ' ';
  }
  return s;
}

}  // namespace

IsolatedResult run_isolated(const std::function<std::string()>& work, double seconds) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw Error(ErrorCode::kIo, fmt::format("cannot make a pipe: {}", std::strerror(errno)));
  char scratch[] = "/tmp/brep-stress-stderr-XXXXXX";
  const int err_fd = ::mkstemp(scratch);
  if (err_fd >= 0) ::unlink(scratch);  // gone when both ends close it
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    if (err_fd >= 0) ::close(err_fd);
    throw Error(ErrorCode::kIo, fmt::format("cannot start a process: {}", std::strerror(errno)));
  }
  if (pid == 0) {
    ::close(pipe_fds[0]);
    child(pipe_fds[1], err_fd, work);
  }
  ::close(pipe_fds[1]);
  IsolatedResult result;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  char buffer[65536];
  bool timed_out = false;
  for (;;) {
    const double left = std::chrono::duration<double, std::milli>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{pipe_fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min(left, 1e9)) + 1);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;
    const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child closed its end (finished or died)
    result.output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string err_tail = err_fd >= 0 ? tail(err_fd, 2000) : std::string();
  if (err_fd >= 0) ::close(err_fd);
  if (timed_out) {
    result.end = IsolatedResult::End::kTimedOut;
    result.detail = fmt::format("still running after {:g} s", seconds);
  } else if (WIFSIGNALED(status)) {
    result.end = IsolatedResult::End::kCrashed;
    result.detail = fmt::format("killed by signal {} ({})", WTERMSIG(status), ::strsignal(WTERMSIG(status)));
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    result.end = IsolatedResult::End::kCrashed;
    result.detail = fmt::format("exited with status {}", WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  if (result.end != IsolatedResult::End::kFinished && !err_tail.empty()) result.detail += ": " + err_tail;
  return result;
}

}  // namespace brep::stress
