#include "stress/case_report.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::stress {

namespace {

// One line of free text: the wire format is line based.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::string rest_of_line(std::istringstream& in) {
  std::string s;
  std::getline(in, s);
  if (!s.empty() && s.front() == ' ') s.erase(0, 1);
  return s;
}

}  // namespace

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::kCrashed: return "crashed";
    case Verdict::kTimedOut: return "timed out";
    case Verdict::kWrong: return "wrong";
    case Verdict::kError: return "error";
    case Verdict::kPassed: return "passed";
  }
  return "?";
}

void degrade(CaseReport& report, Verdict v, std::string why) {
  report.verdict = std::min(report.verdict, v);
  report.problems.push_back(one_line(std::move(why)));
}

std::string encode(const CaseReport& r) {
  std::string out = fmt::format("verdict {}\nocct_off {}\nocct_self {}\n", static_cast<int>(r.verdict),
                                r.occt_off_closed_form, r.occt_contradicts_itself);
  for (const std::string& p : r.problems) out += "problem " + one_line(p) + "\n";
  for (const std::string& f : r.files) out += "file " + one_line(f) + "\n";
  for (const OpReport& o : r.ops) {
    out += fmt::format("op {} {} {} {:.17g} {} {:.17g} {} {:.17g} {} {} {} {:.17g} {:.17g}\n", o.step,
                       static_cast<int>(o.op), o.completed ? 1 : 0, o.volume, o.solids, o.milliseconds,
                       o.expected ? 1 : 0, o.expected.value_or(0.0), o.defects,
                       o.occt_valid ? (*o.occt_valid ? 1 : 0) : -1, o.occt_volume ? 1 : 0, o.occt_volume.value_or(0.0),
                       o.occt_milliseconds);
    if (!o.error.empty()) out += "op_error " + one_line(o.error) + "\n";
    if (!o.occt_error.empty()) out += "occt_error " + one_line(o.occt_error) + "\n";
  }
  return out + "end\n";
}

CaseReport decode(std::string_view text) {
  CaseReport r;
  std::istringstream in{std::string(text)};
  std::string tag;
  bool ended = false;
  while (in >> tag) {
    if (tag == "verdict") {
      int v = 0;
      in >> v;
      if (v < 0 || v > static_cast<int>(Verdict::kPassed)) break;
      r.verdict = static_cast<Verdict>(v);
      rest_of_line(in);
    } else if (tag == "occt_off") {
      in >> r.occt_off_closed_form;
      rest_of_line(in);
    } else if (tag == "occt_self") {
      in >> r.occt_contradicts_itself;
      rest_of_line(in);
    } else if (tag == "problem") {
      r.problems.push_back(rest_of_line(in));
    } else if (tag == "file") {
      r.files.push_back(rest_of_line(in));
    } else if (tag == "op") {
      OpReport o;
      int op = 0, completed = 0, has_expected = 0, occt_valid = 0, has_occt = 0;
      double expected = 0.0, occt_volume = 0.0;
      in >> o.step >> op >> completed >> o.volume >> o.solids >> o.milliseconds >> has_expected >> expected >>
          o.defects >> occt_valid >> has_occt >> occt_volume >> o.occt_milliseconds;
      if (!in || op < 0 || op > 2) break;
      o.op = static_cast<boolean::Operation>(op);
      o.completed = completed != 0;
      if (has_expected) o.expected = expected;
      if (occt_valid >= 0) o.occt_valid = occt_valid != 0;
      if (has_occt) o.occt_volume = occt_volume;
      rest_of_line(in);
      r.ops.push_back(std::move(o));
    } else if (tag == "op_error" && !r.ops.empty()) {
      r.ops.back().error = rest_of_line(in);
    } else if (tag == "occt_error" && !r.ops.empty()) {
      r.ops.back().occt_error = rest_of_line(in);
    } else if (tag == "end") {
      ended = true;
      break;
    } else {
      break;
    }
  }
  if (!ended) throw Error(ErrorCode::kInvalidArgument, "a stress case report that is cut short or malformed");
  return r;
}

}  // namespace brep::stress
