#pragma once
// Reading STEP (.step, .stp), IGES (.iges, .igs) and OCCT's native BREP (.brep) files into the
// engine's Model. Every face becomes a trimmed NURBS patch (analytic surfaces converted
// exactly by OCCT, restricted to the face's parameter range), wires become trim loops from the
// edges' pcurves with seams and degenerate pole edges kept, and edges shared by two faces
// become shared EdgeIds, so imported solids are closed and linked. No OCCT type crosses this
// header.

#include <string>
#include <vector>

#include "brep/solid.hpp"

namespace brep::io {

struct ImportOptions {
  double tolerance = Tolerance{}.linear;  // at least; the file's own edge tolerances may raise it
  bool skip_bad_faces = false;            // import the rest when a face cannot be converted
  int threads = 0;                        // faces converted in parallel; 0: all cores
  // Seconds OCCT's reader may take on a STEP or IGES file before it is stopped with an error (a
  // malformed file can send it into a loop); 0: 60 s plus 30 s per megabyte of the file, some
  // hundred times what OCCT takes on well-formed files.
  double time_limit = 0.0;
};

struct ImportReport {
  std::vector<std::string> skipped_faces;  // one line per face left out, with its index and why
};

// Throws brep::Error naming the file (and the face where known) on a missing, empty,
// truncated or unreadable file, a file with no shape, or a face that cannot be converted
// (unless options.skip_bad_faces).
Model import_model(const std::string& path, const ImportOptions& options = {}, ImportReport* report = nullptr);

// The extensions import_model reads.
bool is_exchange_format(const std::string& path);

}  // namespace brep::io
