// The allocator settings of the numerical programs.
#include <catch2/catch.hpp>

#include <vector>

#include "pilco/core/allocator.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// Under AddressSanitizer the allocator is the sanitizer's, which takes no glibc settings.
#if defined(__SANITIZE_ADDRESS__)
#define PILCO_GLIBC_ALLOCATOR 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PILCO_GLIBC_ALLOCATOR 0
#endif
#endif
#if !defined(PILCO_GLIBC_ALLOCATOR) && defined(__GLIBC__)
#define PILCO_GLIBC_ALLOCATOR 1
#elif !defined(PILCO_GLIBC_ALLOCATOR)
#define PILCO_GLIBC_ALLOCATOR 0
#endif

TEST_CASE("freed memory stays in the process for reuse", "[core]") {
#if PILCO_GLIBC_ALLOCATOR
  REQUIRE(pilco::keepFreedMemoryForReuse());
  // A block below the 32 MB threshold comes from the heap, and once freed it stays there:
  // the bytes the allocator holds for reuse grow by about its size instead of going back.
  const struct mallinfo2 before = mallinfo2();
  { std::vector<char> block(8 << 20, 1); }
  const struct mallinfo2 after = mallinfo2();
  CHECK(after.hblkhd <= before.hblkhd);  // not mapped separately
  CHECK(after.fordblks + (1 << 20) >= before.fordblks + (8 << 20));  // kept as free heap
#else
  CHECK_FALSE(pilco::keepFreedMemoryForReuse());
#endif
}
