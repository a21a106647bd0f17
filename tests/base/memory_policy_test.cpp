// base/memory_policy: once set, a large block freed stays with the process.
#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

#include "base/memory_policy.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace brep {
namespace {

#if defined(__GLIBC__)
TEST(MemoryPolicy, AFreedBlockOfMegabytesStaysOnTheHeap) {
  ASSERT_TRUE(keep_freed_memory());
  const std::size_t size = std::size_t{8} << 20;
  const std::size_t before = mallinfo2().arena;
  char* block = static_cast<char*>(std::malloc(size));
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, size);
  // From the heap, not a mapping of its own (those are counted in hblkhd).
  EXPECT_GE(mallinfo2().arena, before + size);
  std::free(block);
  // glibc's default would give the heap's top back (trim above 128 KiB).
  EXPECT_GE(mallinfo2().arena, before + size);
}
#endif

}  // namespace
}  // namespace brep
