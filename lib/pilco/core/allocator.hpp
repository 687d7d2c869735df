#pragma once
// Process-wide memory-allocator settings for the numerical work.
//
// The GP and moment-matching code allocates and frees matrices of 0.1-2 MB at every evaluation.
// glibc's default returns such blocks to the kernel (mmap above a threshold, trimming of the
// heap's top), so every evaluation pays page faults for memory it just freed; on a virtual
// machine that was half of a FITC evidence evaluation. Keeping freed memory in the process
// costs at most the peak working set, which the process needs anyway.

namespace pilco {

/// Tells the C library's allocator to keep freed memory for reuse (glibc: mmap threshold
/// 32 MB, trim threshold 1 GB, top pad 64 MB). Call once, at the start of main(); a no-op for
/// other C libraries and under AddressSanitizer, whose allocator replaces glibc's. Returns
/// whether the settings were applied.
bool keepFreedMemoryForReuse();

}  // namespace pilco
