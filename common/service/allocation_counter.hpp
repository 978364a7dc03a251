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

}  // namespace tvmpc::testing
