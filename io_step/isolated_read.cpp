// OCCT's readers are trusted with nothing: on some malformed files they crash (a null entity
// dereferenced, unbounded recursion through an oriented edge; found by fuzz/step_import_fuzz)
// where no exception handler can catch it, and the syntax checks before them cannot foresee
// every such file. So a child process reads the file and sends the shape back in OCCT's binary
// BREP form, which keeps every representation, tolerance, location and shared sub-shape; a
// child that dies is an error naming the file and the signal, and the caller lives on.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <BinTools.hxx>
#include <Standard_Failure.hxx>
#include <fmt/format.h>

#include "base/error.hpp"
#include "io_step/occt_shape.hpp"

namespace brep::io {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::kIo, fmt::format("{}: {}", path, what));
}

// What the child sends: a status byte ('+' a shape, '-' an error), then a length-prefixed
// text (the length unit, or the error's message), then the shape's binary BREP.
void append_text(std::string& out, const std::string& text) {
  out += fmt::format("{}\n", text.size());
  out += text;
}

bool write_all(int fd, const std::string& bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void run_child(int fd, const std::string& path) {
  std::string out;
  try {
    std::string unit;
    const TopoDS_Shape shape = read_checked_shape(path, &unit);
    std::ostringstream binary;
    BinTools::Write(shape, binary);
    out = "+";
    append_text(out, unit);
    out += binary.str();
  } catch (const std::exception& e) {
    out = "-";
    append_text(out, e.what());
  } catch (const Standard_Failure& f) {
    out = "-";
    append_text(out, fmt::format("{}: OCCT failed reading it: {}", path, f.GetMessageString()));
  }
  // _exit: the parent's atexit handlers, static destructors and stdio buffers are not the child's.
  ::_exit(write_all(fd, out) ? 0 : 1);
}

// The child's bytes until it closes its end of the pipe; false if the deadline comes first.
bool read_all(int fd, std::chrono::steady_clock::time_point deadline, std::string& bytes) {
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    pollfd ready{fd, POLLIN, 0};
    const int polled = ::poll(&ready, 1, static_cast<int>(std::min<long long>(left, std::numeric_limits<int>::max())));
    if (polled < 0 && errno == EINTR) continue;
    if (polled == 0) return false;
    const ssize_t n = polled < 0 ? 0 : ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
}

// ImportOptions::time_limit's default: generous for any well-formed file (OCCT reads about
// 4 MB of STEP a second here), bounded for a reader sent into a loop.
constexpr double kReadSeconds = 60.0;
constexpr double kReadSecondsPerMegabyte = 30.0;

double read_time_limit(const std::string& path, double time_limit) {
  if (time_limit > 0.0) return time_limit;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return kReadSeconds + kReadSecondsPerMegabyte * (ec ? 0.0 : static_cast<double>(size) / 1e6);
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

// The length-prefixed text at `at`, moving `at` past it; false if the bytes end first.
bool take_text(const std::string& bytes, std::size_t& at, std::string& text) {
  const std::size_t line_end = bytes.find('\n', at);
  if (line_end == std::string::npos) return false;
  std::size_t length = 0;
  for (std::size_t i = at; i < line_end; ++i) {
    if (bytes[i] < '0' || bytes[i] > '9') return false;
    length = length * 10 + static_cast<std::size_t>(bytes[i] - '0');
  }
  if (line_end + 1 + length > bytes.size()) return false;
  text = bytes.substr(line_end + 1, length);
  at = line_end + 1 + length;
  return true;
}

}  // namespace

TopoDS_Shape read_shape_isolated(const std::string& path, std::string* length_unit, double time_limit) {
  // The engine's own checks run here: their errors need no process, and a fault in them is the
  // engine's, for its fuzzers to see.
  check_exchange_file(path);
  if (!(time_limit >= 0.0) || !std::isfinite(time_limit)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: the reader's time limit ({}) must be finite and not negative", path, time_limit));
  }
  const double seconds = read_time_limit(path, time_limit);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  int fds[2];
  if (::pipe(fds) != 0) fail(path, fmt::format("cannot make a pipe for the reader: {}", std::strerror(errno)));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    fail(path, fmt::format("cannot start the reader's process: {}", std::strerror(errno)));
  }
  if (pid == 0) {
    ::close(fds[0]);
    // The host's crash handlers (a crash reporter, a sanitizer, a fuzzer) are not the child's:
    // its crash is the parent's error to report.
    for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(signal, SIG_DFL);
    run_child(fds[1], path);
  }
  ::close(fds[1]);
  std::string bytes;
  const bool ended = read_all(fds[0], deadline, bytes);
  ::close(fds[0]);
  if (!ended) {
    ::kill(pid, SIGKILL);
    wait_for(pid);
    fail(path, fmt::format("OCCT's reader was stopped after {:.3g} s, its time limit (ImportOptions::time_limit): "
                           "a malformed file can send it into a loop",
                           seconds));
  }
  const int status = wait_for(pid);
  if (status >= 0 && WIFSIGNALED(status)) {
    fail(path, fmt::format("OCCT's reader crashed on the file ({}): it is malformed in a way the checks before "
                           "it do not catch",
                           strsignal(WTERMSIG(status))));
  }
  std::size_t at = 1;
  std::string text;
  // A status that cannot be had (a host that ignores SIGCHLD reaps its children itself) leaves
  // the verdict to the bytes: a cut-off shape does not read back.
  const bool failed = status >= 0 && (!WIFEXITED(status) || WEXITSTATUS(status) != 0);
  if (failed || bytes.empty() || (bytes[0] != '+' && bytes[0] != '-') || !take_text(bytes, at, text)) {
    fail(path, "the reader's process ended without a result");
  }
  if (bytes[0] == '-') throw Error(ErrorCode::kIo, text);
  if (length_unit) *length_unit = text;
  TopoDS_Shape shape;
  std::istringstream binary(bytes.substr(at));
  try {
    BinTools::Read(shape, binary);
  } catch (const Standard_Failure& f) {
    fail(path, fmt::format("the shape read could not be passed on: {}", f.GetMessageString()));
  }
  if (shape.IsNull()) fail(path, "the shape read could not be passed on");
  return shape;
}

}  // namespace brep::io
