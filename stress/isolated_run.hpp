#pragma once
// Work run in a child process (fork), so that a crash or a hang ends the child and is
// reported instead of ending the caller. POSIX only. The caller must not have started threads
// (TBB's included) before the first call: a forked child has only the forking thread.

#include <functional>
#include <string>

namespace brep::stress {

struct IsolatedResult {
  enum class End { kFinished, kCrashed, kTimedOut };
  End end = End::kFinished;
  std::string output;  // what the work returned, when it finished
  std::string detail;  // otherwise: the signal or exit status, and the end of its standard error
};

// Runs `work` in a child with standard output closed and standard error kept in a scratch
// file; kills it after `seconds`. An exception out of `work` counts as a crash.
IsolatedResult run_isolated(const std::function<std::string()>& work, double seconds);

}  // namespace brep::stress
