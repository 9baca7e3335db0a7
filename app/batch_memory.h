#pragma once
// Allocator policy for the one-shot file commands (analyze, convert, export): their large
// per-pass buffers (a carrier's spread, a block's rows, 1–30 MiB each) are allocated and freed
// again; by default glibc maps each one afresh and unmaps it on free, so every pass pays the
// page faults of its buffers once more (some µs each on a VM). Raising the mmap and trim
// thresholds keeps freed memory in the heap for the next pass. Peak memory is unchanged.
#include <malloc.h>

namespace romscope::app {

inline void keepFreedMemoryForReuse() {
#ifdef M_MMAP_THRESHOLD
  constexpr int kMiB = 1 << 20;
  mallopt(M_MMAP_THRESHOLD, 32 * kMiB);  // glibc's largest: buffers above it are still mapped
  mallopt(M_TRIM_THRESHOLD, 512 * kMiB);
#endif
}

}  // namespace romscope::app
