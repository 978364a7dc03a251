#pragma once
// Test helper for "no allocation in the loop" checks: linking the library
// tvmpc_allocation_counter into a test binary replaces the global operator new/delete with
// versions that count every C++ heap allocation (of every thread). Allocations made by C
// libraries through malloc (e.g. inside Cyclone) are not seen.
//   const int64_t before = tvmpc::testing::AllocationCount();
//   ... loop ...
//   EXPECT_EQ(tvmpc::testing::AllocationCount() - before, 0);

#include <cstdint>

namespace tvmpc::testing {

// Number of calls to any form of operator new since the program started.
int64_t AllocationCount();

// Number of malloc-family calls (malloc, calloc, realloc, aligned_alloc, memalign, posix_memalign)
// made by the CALLING thread since it started. This also sees Eigen's heap temporaries (Eigen calls
// malloc directly, not operator new) and C libraries; other threads (e.g. Cyclone's) do not count.
// glibc's __libc_* entry points are interposed. Returns -1 where interposition is off
// (AddressSanitizer owns malloc): callers then check AllocationCount() only.
int64_t HeapAllocationCount();

}  // namespace tvmpc::testing
