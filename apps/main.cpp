#include <iostream>
#include <string_view>
#include <vector>

#include "apps/cli.hpp"
#include "base/memory_policy.hpp"

int main(int argc, char** argv) {
  brep::keep_freed_memory();
  std::vector<std::string_view> args(argv + 1, argv + argc);
  return brep::cli::run(args, std::cout, std::cerr);
}
