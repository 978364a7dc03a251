#pragma once
// Counting global operator new for the hw_tests binary (defined in alloc_counter.cpp): an
// AllocationCounter counts the allocations made while it is alive.
#include <cstddef>

namespace tvmpc::hw::test {

std::size_t AllocationsSoFar();

class AllocationCounter {
 public:
  AllocationCounter() : start_(AllocationsSoFar()) {}
  std::size_t count() const { return AllocationsSoFar() - start_; }

 private:
  std::size_t start_;
};

}  // namespace tvmpc::hw::test
