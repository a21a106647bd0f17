#pragma once
// How a host process hands freed memory back to the system. glibc's malloc gives back the top
// of its heap beyond a threshold that follows the largest block freed so far (128 KiB at
// first) and serves large blocks from fresh mappings, so work that builds and drops matrices of
// a few megabytes round after round (the smooth connection's deformations) faults the same
// pages in again each time: on the virtual machines of docs/BENCHMARKS.md that was a quarter
// of the connection's time. The CLI and the benchmarks (whose processes hold OCCT too, which
// allocates through malloc as well) call this once at start; a library leaves it to its host.

namespace brep {

// Freed memory stays with the process (up to 512 MiB at the heap's top) and blocks up to
// 32 MiB come from the heap; false where the C library has no such settings.
bool keep_freed_memory();

}  // namespace brep
