// The brep executable as a user runs it: exit codes and the first lines it prints.
#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>

namespace {

struct CliRun {
  int exit_code;
  std::string output;  // stdout and stderr together
};

CliRun run_cli(const std::string& args) {
  const std::string command = std::string(BREP_CLI_PATH) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  std::string out;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(Cli, VersionAndHelp) {
  const CliRun v = run_cli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.output.rfind("brep ", 0), 0u) << v.output;
  const CliRun h = run_cli("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.output.find("usage: brep"), std::string::npos) << h.output;
  EXPECT_EQ(run_cli("help").exit_code, 0);
}

TEST(Cli, UnknownCommandsAndOptionsAreOneLineUsageErrors) {
  const CliRun c = run_cli("frobnicate");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.output.find("unknown command 'frobnicate'"), std::string::npos) << c.output;
  EXPECT_EQ(std::count(c.output.begin(), c.output.end(), '\n'), 1) << c.output;
  const CliRun o = run_cli("--frobnicate");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("unknown option '--frobnicate'"), std::string::npos) << o.output;
  EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << o.output;
  EXPECT_EQ(run_cli("").exit_code, 2);
}

}  // namespace
