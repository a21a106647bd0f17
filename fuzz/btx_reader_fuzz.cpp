// The engine's text format (.btx) from arbitrary bytes: a model or a brep::Error, never a crash,
// a hang or undefined behaviour; a model read is checked for validity (which must not crash
// either, whatever geometry it holds), and a sound solid for where its voids lie (as brep check
// does: mass properties and point classification on whatever shells it has).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "base/error.hpp"
#include "brep/text_format.hpp"
#include "brep/validity.hpp"
#include "pmc/shell_placement.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const brep::Model m = brep::read_text(in, "fuzz input", 1e-7);
    for (const brep::Solid& s : m.solids) (void)brep::pmc::solid_defects(s);
    for (const brep::Solid& s : m.open_shells) (void)brep::check(s);
  } catch (const brep::Error&) {
  }
  return 0;
}
