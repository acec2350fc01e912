// SPDX-License-Identifier: BSD-3-Clause
// A counting global allocator for physplan-micro: every operator new / delete of the process
// goes through heap_counter.cpp, which keeps the number of allocations and the live heap bytes
// (as malloc_usable_size reports them, so malloc's rounding is included). Benchmarks read it
// before and after a piece of work to report "allocations per step()" and "bytes per node".
// The cost is two relaxed atomic additions per allocation; no timed loop here allocates often.
//
// It also keeps freed memory in the process (no mmap, no trimming), so that a benchmark which
// builds a structure from empty each iteration measures the structure, not the kernel handing
// out fresh zeroed pages (on a virtual machine a first touch of a page can cost microseconds,
// many times a laptop's). PHYSPLAN_BENCH_SYSTEM_MALLOC=1 keeps glibc's defaults; the
// choice is recorded in the output's context ("malloc").
#pragma once

#include <cstdint>

namespace physplan::bench {

struct HeapCounts {
  std::int64_t allocations = 0;  // calls to operator new so far
  std::int64_t live_bytes = 0;   // bytes allocated and not yet freed
};

HeapCounts heap_counts();

}  // namespace physplan::bench
