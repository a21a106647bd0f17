#include "io_step/iges_records.hpp"

#include <algorithm>
#include <string_view>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::io {

namespace {

constexpr std::size_t kRecordColumns = 80;
constexpr std::size_t kSectionColumn = 73;  // 1-based, as the IGES specification counts
constexpr std::string_view kSections = "SGDPT";

[[noreturn]] void refuse(const std::string& path, std::size_t line, const std::string& what) {
  throw Error(ErrorCode::kIo, fmt::format("{}: line {} is not an IGES record: {}", path, line, what));
}

std::string_view without_line_end(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
  return line;
}

// A control byte other than tab or form feed: IGES's ASCII form is text.
std::size_t first_control_byte(std::string_view line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if ((c < 0x20 && c != '\t' && c != '\f') || c == 0x7f) return i;
  }
  return std::string_view::npos;
}

}  // namespace

void require_iges_records(const std::string& path, std::string_view text) {
  std::size_t section = 0;  // index into kSections of the last record's section
  std::size_t line_number = 0;
  bool terminated = false;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = without_line_end(text.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (const std::size_t at = first_control_byte(line); at != std::string_view::npos) {
      refuse(path, line_number, fmt::format("control byte 0x{:02x} in column {}", static_cast<unsigned char>(line[at]), at + 1));
    }
    if (line.empty()) {
      if (terminated) continue;
      refuse(path, line_number, "a blank line before the Terminate section");
    }
    if (terminated) refuse(path, line_number, "a record after the Terminate section");
    if (line.size() > kRecordColumns) {
      refuse(path, line_number, fmt::format("{} columns, more than {}", line.size(), kRecordColumns));
    }
    const std::size_t letter = line.size() < kSectionColumn ? std::string_view::npos
                                                            : kSections.find(line[kSectionColumn - 1]);
    if (letter == std::string_view::npos) {
      refuse(path, line_number, fmt::format("no section letter (S, G, D, P or T) in column {}", kSectionColumn));
    }
    if (line_number == 1 && letter != 0) refuse(path, line_number, "the file does not start with its Start section (S)");
    if (letter < section) {
      refuse(path, line_number, fmt::format("section {} after section {}", kSections[letter], kSections[section]));
    }
    section = letter;
    terminated = kSections[letter] == 'T';
  }
  if (line_number == 0) throw Error(ErrorCode::kIo, fmt::format("{}: the file is empty", path));
  if (!terminated) {
    throw Error(ErrorCode::kIo, fmt::format("{}: the IGES file ends without its Terminate record (T in column {})",
                                            path, kSectionColumn));
  }
}

}  // namespace brep::io
