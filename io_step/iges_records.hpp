#pragma once
// OCCT's IGES reader trusts the fixed-form layout of the file: 80-column records with a section
// letter in column 73. Bytes that are not such records can crash it (found by
// fuzz/step_import_fuzz: a segfault in IGESFile_Read, which no exception handler catches), so
// the layout is checked before OCCT sees the file.

#include <string>
#include <string_view>

namespace brep::io {

// Throws an Error (kIo) naming `path`, the line and what is wrong unless every line of `text`
// (the file's bytes) is an ASCII IGES record: printable text of at most 80 columns with its section letter (S, G,
// D, P, T) in column 73, the sections in that order, starting with S and ending with the one T
// record. Blank lines after the T record are allowed.
void require_iges_records(const std::string& path, std::string_view text);

}  // namespace brep::io
