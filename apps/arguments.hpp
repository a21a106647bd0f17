#pragma once
// Command-line arguments of one subcommand: options (--name VALUE, or a bare --flag) and
// positional arguments. Every error is a UsageError, which the dispatcher turns into one
// line and exit status 2.

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "geom/vec.hpp"

namespace brep::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  // `valued`: options that take a value; `flags`: options that take none. Anything else that
  // starts with '-' is an unknown option.
  Arguments(std::span<const std::string_view> args, const std::set<std::string>& valued,
            const std::set<std::string>& flags);

  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  double number(const std::string& name, double fallback) const;
  long integer(const std::string& name, long fallback) const;
  // A size given in MiB (fractions allowed), in bytes.
  std::size_t mebibytes(const std::string& name, std::size_t fallback) const;
  geom::Vec3 vector(const std::string& name, const geom::Vec3& fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }
  // Exactly `count` positional arguments, named in the error when missing.
  void require_positional(std::size_t count, const char* names) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

// `--fuzzy T` of the Boolean commands: faces and edges closer than T are taken as one, and T
// becomes the operation's linear tolerance when it exceeds the models' own; 0 when absent.
// Throws UsageError unless T is a finite number >= 0.
double fuzzy_tolerance(const Arguments& a);

}  // namespace brep::cli
