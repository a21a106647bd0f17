#pragma once
// OCCT's STEP parser crashes on some syntax it should refuse (found by fuzz/step_import_fuzz: a
// parameter list nested three deep with an empty element, `#1=N(((,())));`, is a null entity
// that OCCT's model then dereferences: a segfault no exception handler catches). So the file's
// syntax is checked against the exchange structure of ISO 10303-21 before OCCT parses it: one
// linear pass over tokens, no entity is built.
//
// What is checked: every byte outside strings and comments is printable ASCII or white space;
// strings, binaries, enumerations, comments are closed; each statement is a keyword followed by
// `;` or by a parameter list and `;` (the sections and the header's entities), or an instance
// `#N = ...;` of a simple entity `NAME(...)` or a complex one `(A(...) B(...))`; parameter lists
// hold parameters ($, *, numbers, strings, enumerations, binaries, instance names, lists, typed
// parameters `NAME(...)`) separated by commas, with none missing. Scopes (`&SCOPE`) and the
// other rare constructs of the standard are left to OCCT: a file holding them is not checked.

#include <string>
#include <string_view>

namespace brep::io {

// Throws an Error (kIo) naming `path`, the line and what is wrong when `text` (the file's bytes)
// breaks the syntax above.
void require_step_syntax(const std::string& path, std::string_view text);

}  // namespace brep::io
