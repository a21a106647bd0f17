#include "apps/cli.hpp"

#include <exception>
#include <ostream>
#include <vector>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/commands.hpp"
#include "base/error.hpp"
#include "base/version.hpp"

namespace brep::cli {

namespace {

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(Args args, std::ostream& out, std::ostream& err);
};

// Subcommands arrive with the modules that implement them (DESIGN.md, "The command-line tool").
constexpr Command kCommands[] = {
    {"info", "solids, patches, loops, volume, area, bounding box, validity", info_command},
    {"check", "validity defects; exit 0 valid, 1 invalid", check_command},
    {"make", "primitives: box, sphere, cylinder, cone, torus, blob", make_command},
    {"convert", "any model format to another (.btx, STEP, IGES, BREP; meshes)", convert_command},
    {"classify", "points in, on or out of a solid", classify_command},
    {"intersect", "intersection curves of the faces of two models", intersect_command},
    {"boolean", "union, intersection or difference of two solids", boolean_command},
    {"trim", "a face trimmed by closed curves drawn in its domain (islands, lakes)", trim_command},
    {"connect", "a smooth connection surface between two trimmed faces (tension control)", connect_command},
    {"mesh", "a watertight triangle mesh of a model (.stl .obj .ply .glb)", mesh_command},
    {"render", "a ray-traced PNG of a model from its exact surfaces (shaded or zebra)", render_command},
    {"compare", "a Boolean by the engine and by OCCT: volumes, times, validity", compare_command},
    {"stress", "random Boolean cases that target failure, checked against closed forms and OCCT", stress_command},
    {"version", "print the version", [](Args, std::ostream& out, std::ostream&) {
       out << "brep " << kVersion << "\n";
       return kExitOk;
     }},
};

void print_help(std::ostream& out) {
  out << fmt::format(
      "brep {}: solid modeling on trimmed NURBS surfaces\n"
      "\n"
      "usage: brep [--help] [--version] COMMAND [ARGS...]\n"
      "\n"
      "commands:\n",
      kVersion);
  for (const Command& c : kCommands) out << fmt::format("  {:<12} {}\n", c.name, c.summary);
  out << "\nRun 'brep COMMAND --help' for a command's options.\n";
}

int usage_error(std::ostream& err, const std::string& message) {
  err << "brep: " << message << " (see 'brep --help')\n";
  return kExitUsage;
}

}  // namespace

int run(Args args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    print_help(err);
    return kExitUsage;
  }
  const std::string_view first = args[0];
  if (first == "--help" || first == "-h" || first == "help") {
    print_help(out);
    return kExitOk;
  }
  if (first == "--version") {
    out << "brep " << kVersion << "\n";
    return kExitOk;
  }
  if (first.starts_with("-")) return usage_error(err, fmt::format("unknown option '{}'", first));
  for (const Command& c : kCommands) {
    if (c.name != first) continue;
    try {
      return c.run(args.subspan(1), out, err);
    } catch (const UsageError& e) {
      err << "brep " << c.name << ": " << e.what() << " (see 'brep " << c.name << " --help')\n";
      return kExitUsage;
    } catch (const Error& e) {
      err << "error: " << e.what() << "\n";
      return kExitFailure;
    } catch (const std::exception& e) {
      err << "error: internal: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  return usage_error(err, fmt::format("unknown command '{}'", first));
}

}  // namespace brep::cli
