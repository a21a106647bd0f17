#include "base/memory_policy.hpp"

#include <cstdlib>  // defines __GLIBC__ where glibc is the C library

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace brep {

bool keep_freed_memory() {
#if defined(__GLIBC__)
  constexpr int kTrimAbove = 512 << 20;
  constexpr int kMapAbove = 32 << 20;  // glibc's largest allowed on 64-bit systems
  return mallopt(M_TRIM_THRESHOLD, kTrimAbove) == 1 && mallopt(M_MMAP_THRESHOLD, kMapAbove) == 1;
#else
  return false;
#endif
}

}  // namespace brep
