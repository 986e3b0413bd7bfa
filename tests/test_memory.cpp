#include "lvdot/core/memory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// gcc defines __SANITIZE_ADDRESS__ under AddressSanitizer; clang answers __has_feature.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LVDOT_CLANG_ASAN 1
#endif
#endif
#ifndef LVDOT_CLANG_ASAN
#define LVDOT_CLANG_ASAN 0
#endif

namespace {

// The setting must take where it can: a depth frame (1.2 MB) then comes from the heap
// (and stays mapped once freed), not from a fresh mmap whose pages fault in again.
TEST(Memory, FramesComeFromTheHeapAfterKeepFreedMemory) {
#if defined(__SANITIZE_ADDRESS__) || LVDOT_CLANG_ASAN
  GTEST_SKIP() << "AddressSanitizer replaces glibc's malloc: mallopt has no effect";
#elif defined(__GLIBC__)
  ASSERT_TRUE(lvdot::keepFreedMemory());
  const std::size_t before = mallinfo2().hblks;
  std::vector<float> frame(640 * 480);
  EXPECT_EQ(mallinfo2().hblks, before) << "a 1.2 MB buffer was mmapped";
#else
  GTEST_SKIP() << "allocator tuning is for glibc";
#endif
}

}  // namespace
