#pragma once
// The `brep` command line: subcommands, each a thin layer that parses its arguments, calls the
// library and prints. Exit codes: 0 success, 1 the operation failed (or found its input
// invalid), 2 bad usage.

#include <iosfwd>
#include <span>
#include <string_view>

namespace brep::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

int run(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brep::cli
