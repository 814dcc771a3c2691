#pragma once
#include <malloc.h>

namespace gcp::core {

/// A SAC update allocates batch-sized temporaries; above glibc's mmap threshold each would be a fresh mapping,
/// page-faulted in and unmapped again on every update. A process-wide setting, so the tools' main calls it.
inline void keepLargeAllocationsOnTheHeap() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

}  // namespace gcp::core
