// reuseFreedMemory(): with the policy a large block comes from the heap (no mmap()ed region, so
// it is reused after free instead of being faulted in again), and the user's own malloc settings
// or GRAINBRIDGE_DEFAULT_MALLOC=1 leave glibc's default alone. Each case runs in its own process
// (gtest death-test style fork), because the policy is process-wide and cannot be undone.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "grainbridge/core/AllocatorPolicy.hpp"

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

#if defined(__GLIBC__)
char* volatile g_escape = nullptr;  // the block escapes, so the compiler cannot elide malloc/free

/// Bytes glibc holds in mmap()ed blocks while a 64 MiB block is allocated (and written).
size_t mappedBytesWithALargeBlock() {
  const size_t before = mallinfo2().hblkhd;
  char* block = static_cast<char*>(std::malloc(64u << 20));
  std::memset(block, 1, 64u << 20);
  g_escape = block;
  const size_t during = mallinfo2().hblkhd;
  std::free(g_escape);
  return during - before;
}
#endif

}  // namespace

TEST(AllocatorPolicy, LargeBlocksComeFromTheReusedHeap) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "not glibc";
#else
  if (kSanitized) GTEST_SKIP() << "the sanitizer's allocator replaces glibc's";
  EXPECT_EXIT(
      {
        unsetenv("GRAINBRIDGE_DEFAULT_MALLOC");
        unsetenv("MALLOC_MMAP_MAX_");
        unsetenv("MALLOC_TRIM_THRESHOLD_");
        unsetenv("MALLOC_MMAP_THRESHOLD_");
        const bool applied = grainbridge::reuseFreedMemory();
        std::exit(applied && mappedBytesWithALargeBlock() == 0 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
  // Without it glibc maps such a block (the test's own premise).
  EXPECT_EXIT({ std::exit(mappedBytesWithALargeBlock() >= (64u << 20) ? 0 : 1); }, ::testing::ExitedWithCode(0),
              "");
#endif
}

TEST(AllocatorPolicy, LeavesTheDefaultWhenTheUserChoseOne) {
  for (const char* name : {"GRAINBRIDGE_DEFAULT_MALLOC", "MALLOC_MMAP_MAX_", "MALLOC_TRIM_THRESHOLD_"}) {
    EXPECT_EXIT(
        {
          setenv(name, "1", 1);
          std::exit(grainbridge::reuseFreedMemory() ? 1 : 0);
        },
        ::testing::ExitedWithCode(0), "")
        << name;
  }
}
