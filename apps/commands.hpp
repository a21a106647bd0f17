#pragma once
// The subcommands, each in its own file; cli.cpp dispatches to them.

#include <iosfwd>
#include <span>
#include <string_view>

namespace brep::cli {

using Args = std::span<const std::string_view>;

int make_command(Args args, std::ostream& out, std::ostream& err);
int info_command(Args args, std::ostream& out, std::ostream& err);
int check_command(Args args, std::ostream& out, std::ostream& err);
int convert_command(Args args, std::ostream& out, std::ostream& err);
int classify_command(Args args, std::ostream& out, std::ostream& err);
int intersect_command(Args args, std::ostream& out, std::ostream& err);
int boolean_command(Args args, std::ostream& out, std::ostream& err);
int compare_command(Args args, std::ostream& out, std::ostream& err);
int mesh_command(Args args, std::ostream& out, std::ostream& err);
int render_command(Args args, std::ostream& out, std::ostream& err);
int trim_command(Args args, std::ostream& out, std::ostream& err);
int connect_command(Args args, std::ostream& out, std::ostream& err);
int stress_command(Args args, std::ostream& out, std::ostream& err);

}  // namespace brep::cli
