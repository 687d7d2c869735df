#include "pilco/core/allocator.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pilco {

bool keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // Blocks below the mmap threshold come from the heap and stay there after free(); 32 MB is
  // glibc's largest accepted value. Setting it fixes the threshold (no dynamic adjustment).
  constexpr int kMmapThreshold = 32 << 20;
  constexpr int kTrimThreshold = 1 << 30;  // give the heap's top back only beyond 1 GB
  constexpr int kTopPad = 64 << 20;        // grow the heap in steps of 64 MB
  const bool mmapSet = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
  const bool trimSet = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
  const bool padSet = mallopt(M_TOP_PAD, kTopPad) == 1;
  return mmapSet && trimSet && padSet;
#else
  return false;
#endif
}

}  // namespace pilco
