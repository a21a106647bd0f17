#include "apps/arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace brep::cli {

Arguments::Arguments(std::span<const std::string_view> args, const std::set<std::string>& valued,
                     const std::set<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string a(args[i]);
    if (a.size() > 1 && a[0] == '-' && !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.')) {
      if (valued.count(a)) {
        if (i + 1 >= args.size()) throw UsageError(fmt::format("option '{}' needs a value", a));
        values_[a] = std::string(args[++i]);
      } else if (flags.count(a)) {
        flags_.insert(a);
      } else {
        throw UsageError(fmt::format("unknown option '{}'", a));
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

namespace {

double parse_number(const std::string& name, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    throw UsageError(fmt::format("option '{}': '{}' is not a finite number", name, text));
  }
  return v;
}

}  // namespace

double Arguments::number(const std::string& name, double fallback) const {
  const auto v = value(name);
  return v ? parse_number(name, *v) : fallback;
}

long Arguments::integer(const std::string& name, long fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || end != v->c_str() + v->size() || errno == ERANGE) {
    throw UsageError(fmt::format("option '{}': '{}' is not a whole number", name, *v));
  }
  return x;
}

std::size_t Arguments::mebibytes(const std::string& name, std::size_t fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  const double mib = parse_number(name, *v);
  if (mib < 0.0 || mib > 1e12) {
    throw UsageError(fmt::format("option '{}': '{}' is not a size in MiB from 0 to 1e12", name, *v));
  }
  return static_cast<std::size_t>(mib * 1048576.0);
}

geom::Vec3 Arguments::vector(const std::string& name, const geom::Vec3& fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  std::vector<std::string> parts;
  std::string current;
  for (char c : *v) {
    if (c == ',') {
      parts.push_back(current);
      current.clear();
    } else {
      current.push_back(c);
    }
  }
  parts.push_back(current);
  if (parts.size() != 3) throw UsageError(fmt::format("option '{}': expected X,Y,Z, got '{}'", name, *v));
  return {parse_number(name, parts[0]), parse_number(name, parts[1]), parse_number(name, parts[2])};
}

void Arguments::require_positional(std::size_t count, const char* names) const {
  if (positional_.size() < count) throw UsageError(fmt::format("missing {}", names));
  if (positional_.size() > count) throw UsageError(fmt::format("unexpected argument '{}'", positional_[count]));
}

double fuzzy_tolerance(const Arguments& a) {
  const double t = a.number("--fuzzy", 0.0);
  if (!(t >= 0.0) || !std::isfinite(t)) throw UsageError("option '--fuzzy' must be a finite length >= 0");
  return t;
}

}  // namespace brep::cli
